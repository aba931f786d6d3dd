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
  hold_seconds: 1.5   # the last frame held this long at the end, with the outcome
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
camera:
  mode: auto          # auto, orbit, top, side, iso, follow
  elevation_degrees: 35
  azimuth_degrees: -60
  fov_degrees: 40
  margin: 1.25        # framing radius = unit spread x margin
  smoothing_seconds: 1.5
  orbit_degrees_per_second: 6
  min_radius: 300     # world units
