# YAML configuration into sim's types (the config -> sim arrow).
add_library(micro3d_loaders STATIC coevolution_spec.cpp controller_writer.cpp experiment_spec.cpp
  config_files.cpp sim_config.cpp)
target_link_libraries(micro3d_loaders PUBLIC micro3d_sim micro3d_base_yaml)
target_compile_definitions(micro3d_loaders PRIVATE MICRO3D_DEFAULT_CONFIG_DIR="${MICRO3D_CONFIG_DIR}")
