# The arena and the clock (docs/MODEL.md, "World").
world:
  min: [0, 0, 0]            # x, y, altitude; the paper's minimum altitude is 0
  max: [10000, 10000, 1000] # the paper's maximum altitude is 1000
  dt: 0.1                   # seconds per tick (10 Hz)
  tick_limit: 3000          # 300 s, then the skirmish ends as it stands
influence_map:
  cell_size: 100            # world units per cell edge (100 x 100 x 10 cells)
  rebuild_interval: 10      # ticks between rebuilds (once a second)
weapons:
  cooldown_clock: always    # always (StarCraft) | engaged (counts only while the nearest enemy is in range)
  start: ready              # ready (may fire at tick 0) | loaded (a full cooldown to wait first)
