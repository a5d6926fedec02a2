# What converts, and what draws, each its own library:
# - conversions/ (vmrd::conversions): COCO, LabelImg VOC, scene graphs, REGRAD and the dataset
#   writer they share; vmrd::core and nlohmann_json only.
# - tensors/ (vmrd::tensors): the HDF5 training tensors; vmrd::core, HDF5 and OpenCV.
# - pictures/ (vmrd::pictures): the one PNG writer, the palette, text, plots, the picture of an
#   annotated image and the relation-tree layout; vmrd::core and OpenCV.
# - scene/ (vmrd::scene): the synthetic scene engine (object models from URDF, scene
#   composition, the rasterizer, URDF scene export, `vmrd synth`); vmrd::core, Eigen, urdfdom
#   and OpenCV.
add_subdirectory(conversions)
add_subdirectory(tensors)
add_subdirectory(pictures)
add_subdirectory(scene)
