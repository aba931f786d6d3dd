# The base every module stands on: the standard library only (the error
# type for bad input, the seeded generator, atomic output files, small text
# formats, the CSV table reader).
add_library(micro3d_base STATIC atomic_file.cpp csv_table.cpp text_formats.cpp)
target_include_directories(micro3d_base PUBLIC ${PROJECT_SOURCE_DIR})

# The one strict YAML reader (file, line, column and key in every error;
# unknown keys are errors), for loaders and render alike: base and yaml-cpp.
add_library(micro3d_base_yaml STATIC yaml_reader.cpp)
target_link_libraries(micro3d_base_yaml PUBLIC micro3d_base yaml-cpp Eigen3::Eigen)
