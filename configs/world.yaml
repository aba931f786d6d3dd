# The arena and the clock (docs/MODEL.md, "World").
world:
  # x, y, altitude. The paper bounds only the altitude (0 to 1000); x and y
  # reach farther than a unit can fly in the tick limit from any scenario's
  # units (within [3600, 6400]: 300 s at 64 units/s is 19 200), so no wall is
  # ever met, as in FastEcslent, which has none.
  min: [-16000, -16000, 0]
  max: [26000, 26000, 1000]
  dt: 0.1                   # seconds per tick (10 Hz)
  tick_limit: 3000          # 300 s, then the skirmish ends as it stands
influence_map:
  cell_size: 100            # world units per cell edge (420 x 420 x 10 cells)
  rebuild_interval: 10      # ticks between rebuilds (once a second)
weapons:
  cooldown_clock: engaged   # always (StarCraft) | engaged (counts only while the nearest enemy is in range)
  start: loaded             # ready (may fire at tick 0) | loaded (a full cooldown to wait first)
  on_fire: stop             # keep-moving | stop (the shooter's speed drops to 0)
