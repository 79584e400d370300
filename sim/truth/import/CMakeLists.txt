# Other scene formats (map_server, SDF with its model folders and meshes)
# turned into worlds. Assimp reads the meshes.
add_library(hphs_import STATIC
  map_server.cc
  model_path.cc
  mesh.cc
  sdf.cc
  scene.cc)
target_link_libraries(hphs_import PUBLIC hphs_sim PRIVATE tinyxml2::tinyxml2 Eigen3::Eigen assimp::assimp opencv_core
  opencv_imgproc stb)
target_include_directories(hphs_import SYSTEM PRIVATE ${OpenCV_INCLUDE_DIRS})
