// vmrd::pictures alone: the picture of an annotation over a blank image.
#include <iostream>

#include <opencv2/core.hpp>

#include "vmrd/pictures/render.hpp"

int main() {
  vmrd::Annotation annotation;
  vmrd::Object cup;
  cup.name = "cup";
  cup.index = 1;
  cup.box = {11, 11, 60, 60};
  annotation.objects.push_back(cup);
  const cv::Mat image(120, 160, CV_8UC3, cv::Scalar(128, 128, 128));
  const vmrd::Rendering r = vmrd::render_annotation(image, annotation, {});
  std::cout << "pictures: the image at " << r.image_area.x << "," << r.image_area.y
            << ", the panel at " << r.panel_area.x << "\n";
  return 0;
}
