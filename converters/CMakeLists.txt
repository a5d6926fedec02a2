# vmrd::converters (COCO, scene graphs, LabelImg, REGRAD, URDF and synthetic scenes, training
# tensors) lands here.
