# How micro3d-render draws and encodes (docs/RENDER.md). Command-line options
# override these; every key is optional, unknown keys are errors.
video:
  width: 1280
  height: 720
  fps: 30
  speed: 4            # game seconds per video second
  crf: 20             # libx264 quality: lower is better and larger (0..51)
  preset: veryfast    # libx264 preset (ultrafast .. veryslow); medium: files a third larger
                      # for 0.55 dB more PSNR, twice the encoding time (docs/PERFORMANCE.md)
  samples: 1          # multisample anti-aliasing; 1: none (lines and unit edges are
                      # antialiased by their shaders; 4 doubles the cost of a frame)
  gif_dither: none    # .gif: libavfilter paletteuse's dither (none, bayer, heckbert, floyd_steinberg,
                      # sierra2, sierra2_4a); none: the highest PSNR and the smallest of them
                      # here, and a still background stays still (docs/PERFORMANCE.md, "GIF")
  encoder_threads: 1  # .mp4, .webm: the encoder's threads, fixed: libx264's bytes depend on the
                      # count, and its automatic one on the machine's cores
  hold_seconds: 1.5   # the last frame held this long at the end, with the outcome
  slowmo: 1           # --slowmo F: game time F times slower round each death and the first
                      # shot (1: off; a comparison keeps its tiles in step and takes none)
  slowmo_seconds: 1.5 # game seconds before and after each of them
colours:              # [r, g, b] in 0..1
  player: [0.25, 0.65, 1.0]
  opponent: [1.0, 0.45, 0.25]
  sky_top: [0.10, 0.16, 0.28]
  sky_bottom: [0.55, 0.66, 0.78]
  ground: [0.16, 0.20, 0.18]
  grid: [0.75, 0.82, 0.80]
  hud_text: [0.95, 0.95, 0.95]
  hud_panel: [0.05, 0.07, 0.10]
  hud_panel_alpha: 0.55
unit_types:           # mesh per unit type: dart (the flyer) or diamond
  FVulture: {mesh: dart, size: 60}
  FZealot: {mesh: diamond, size: 45}
scene:
  grid_step: 500      # world units between ground grid lines
  trail_seconds: 6    # game seconds of trail behind each unit
  tracer_seconds: 0.4
  death_flash_seconds: 0.8
  influence_map_targets: false
  hud: true
  hud_font_scale: 1.0
  hud_font: DejaVu Sans
  min_unit_pixels: 20 # a unit is drawn at least this long, however far the camera
  inset: top          # overview inset with the director: none, top, side (--inset: any camera)
  inset_fraction: 0.24  # its width, of the frame's
  timeline: true      # the event timeline under the HUD: deaths and the playhead
  rings: false        # --rings: each player unit's weapon reach and cooldown
  ring_alpha: 0.35
  ghost_alpha: 0.4    # compare --overlay: the second member's units, this opaque (0.05..1)
paths:                # micro3d-render paths: trajectories, top and side views, time as colour
  width: 1200
  height: 900
  line_width: 1.8     # a player unit's line; an opponent's is 0.6 of it
  side_fraction: 0.3  # of the panels' height, the side view's
camera:
  mode: director      # director, auto, orbit, top, side, iso, follow
  elevation_degrees: 35
  azimuth_degrees: -60
  fov_degrees: 40
  margin: 1.25        # framing radius = unit spread x margin
  smoothing_seconds: 1.5
  orbit_degrees_per_second: 6
  min_radius: 300     # world units
  director:           # --camera director (docs/RENDER.md, "The director")
    # A living unit's interest: its side's weight, times combat_multiplier when
    # within reach_factor x the larger weapon range of an enemy, plus
    # shot_weight per shot it fired and hit_weight per hit it took in the last
    # event_seconds (game seconds); a unit that died in them scores
    # death_weight at its last position. Units scoring frame_threshold or more
    # are framed (the player side's always).
    player_weight: 10
    opponent_weight: 1
    combat_multiplier: 10   # StarCraft observers weight units in combat x10
    reach_factor: 1.0       # within weapon reach, as the issue says; 1.5 framed the whole approaching front (docs/RENDER.md)
    shot_weight: 5
    hit_weight: 5
    death_weight: 20
    event_seconds: 2
    frame_threshold: 5
    # Shots (video seconds): held at least min, at most max; after the
    # minimum a shot changes when another frames the interest-weighted units
    # reframe_gain times as close (event_gain after a death or the first
    # shot fired since it began). Candidates: `azimuths` directions evenly
    # around from azimuth_degrees, one view or a split screen (up to
    # max_views side by side, one per group of the player's units), each
    # view past the first needing split_penalty times closer framing.
    min_shot_seconds: 3
    max_shot_seconds: 10
    azimuths: 8
    split_penalty: 1.2  # docs/RENDER.md, "The experiment's front members": at 2, far-apart vultures shared one view
    foreshortening_floor: 0.3  # a direction's cost is divided by how much of the player units'
                        # length it shows (mean sine of heading to line of sight, at least this);
                        # 1: distance alone (then, at the floor, vultures were often seen nose on)
    max_views: 3        # a split screen's views at most; 1: never split (nor a comparison's tiles)
    reframe_gain: 0.75
    event_gain: 0.95
    # Framing: the framed units' centres span at most `fill` of a view's
    # window, seen from its middle (the view less bottom_clearance of its
    # height at the bottom, the HUD's footer, and less the corners the HUD's
    # panel and the inset cover, taken from their layout; none without HUD
    # and inset), and each unit, nose to tail, lies inside the window; a
    # view is never less than min_view_height world units tall (250: a
    # 60-unit vulture at most about 150 px long at 720p); pans are smoothed
    # exponentially over pan_seconds of video (the same at any fps); the next
    # shot cuts instead when its target is cut_distance view heights away or
    # it looks cut_degrees or more another way.
    fill: 0.8
    bottom_clearance: 0.08
    min_view_height: 250
    pan_seconds: 0.6
    cut_distance: 1
    cut_degrees: 60
