# The model: depends on base, Eigen and the standard library only.
add_library(micro3d_sim STATIC
  chromosome.cpp
  influence_map.cpp
  movement.cpp
  potential_fields.cpp
  scenario.cpp
  control_groups.cpp
  skirmish.cpp
  unit_type.cpp
  weapons.cpp)
target_include_directories(micro3d_sim PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(micro3d_sim PUBLIC micro3d_base Eigen3::Eigen)
