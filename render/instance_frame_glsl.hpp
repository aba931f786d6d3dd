#pragma once
// The GLSL that places an instanced unit mesh in the world, shared by the
// two vertex shaders that draw units (the solid mesh in scene_renderer.cpp,
// its antialiased edge fringe in wide_lines.cpp), so the fringe lies exactly
// on the silhouette. The model's x is forward along the heading, y left, z
// up; a unit heading straight up or down keeps a fixed right.
namespace micro3d::render {

inline constexpr const char* kInstanceFrameGlsl = R"(
struct InstanceFrame {
  vec3 forward, right, up;
};
InstanceFrame instance_frame(vec3 heading) {
  InstanceFrame f;
  f.forward = normalize(heading);
  vec3 right = cross(f.forward, vec3(0.0, 0.0, 1.0));
  f.right = length(right) < 1e-4 ? vec3(0.0, -1.0, 0.0) : normalize(right);
  f.up = cross(f.right, f.forward);
  return f;
}
// `origin` plus the model-space vector `v` turned into the frame.
vec3 in_frame(InstanceFrame f, vec3 origin, vec3 v) {
  return origin + f.forward * v.x - f.right * v.y + f.up * v.z;
}
)";

}  // namespace micro3d::render
