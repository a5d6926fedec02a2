#include "scene_urdf.hpp"

#include <pugixml.hpp>

#include <cstdio>
#include <sstream>

#include "vmrd/number.hpp"
#include "vmrd/scene/physics.hpp"
#include "vmrd/xml_io.hpp"

namespace vmrd {

namespace {

// Six decimals (micrometres, microradians) are plenty for a simulator and keep files stable.
std::string format_decimals6(double v) {
  return format_decimals(v, 6);
}

std::string vec(const Eigen::Vector3d& v) {
  return format_decimals6(v.x()) + " " + format_decimals6(v.y()) + " " + format_decimals6(v.z());
}

// URDF's rpy: R = Rz(yaw) * Ry(pitch) * Rx(roll).
Eigen::Vector3d rpy(const Eigen::Matrix3d& r) {
  const Eigen::Vector3d ypr = r.eulerAngles(2, 1, 0);
  return {ypr[2], ypr[1], ypr[0]};
}

void origin(pugi::xml_node parent, const Eigen::Isometry3d& t) {
  pugi::xml_node o = parent.append_child("origin");
  o.append_attribute("xyz") = vec(t.translation()).c_str();
  o.append_attribute("rpy") = vec(rpy(t.linear())).c_str();
}

// A part's shape as URDF <geometry>.
void geometry(pugi::xml_node parent, const Part& part) {
  pugi::xml_node geometry = parent.append_child("geometry");
  if (part.shape == Shape::box) {
    geometry.append_child("box").append_attribute("size") = vec(part.size).c_str();
  } else if (part.shape == Shape::cylinder) {
    pugi::xml_node c = geometry.append_child("cylinder");
    c.append_attribute("radius") = format_decimals6(part.size.x()).c_str();
    c.append_attribute("length") = format_decimals6(part.size.z()).c_str();
  } else {
    geometry.append_child("sphere").append_attribute("radius") =
        format_decimals6(part.size.x()).c_str();
  }
}

}  // namespace

std::string format_scene_urdf(const std::string& id, const SynthImage& image,
                              const std::vector<ObjectModel>& library) {
  pugi::xml_document doc;
  doc.append_child(pugi::node_comment)
      .set_value((" VMRD synthetic scene " + id +
                  ": the table top is z = 0; each object is placed by a fixed joint from world; "
                  "a simulator makes each object link a free body there ")
                     .c_str());
  pugi::xml_node robot = doc.append_child("robot");
  robot.append_attribute("name") = ("scene_" + id).c_str();
  robot.append_child("link").append_attribute("name") = "world";
  pugi::xml_node extra = robot.append_child("vmrd_scene");
  extra.append_attribute("id") = id.c_str();
  for (std::size_t k = 0; k < image.scene.objects.size(); ++k) {
    const PlacedObject& o = image.scene.objects[k];
    const ObjectModel& model = library[o.model];
    const Object& ann = image.annotation.objects[k];
    const std::string link_name = "object_" + std::to_string(ann.index);
    pugi::xml_node link = robot.append_child("link");
    link.append_attribute("name") = link_name.c_str();
    for (std::size_t p = 0; p < model.parts.size(); ++p) {
      const Part& part = model.parts[p];
      pugi::xml_node visual = link.append_child("visual");
      visual.append_attribute("name") = (part.link + "_" + std::to_string(p)).c_str();
      origin(visual, part.pose);
      geometry(visual, part);
      pugi::xml_node material = visual.append_child("material");
      material.append_attribute("name") = (link_name + "_" + std::to_string(p)).c_str();
      material.append_child("color").append_attribute("rgba") = (vec(part.color) + " 1").c_str();
    }
    // The contact geometry: the visuals' shapes (what the scene was simulated with).
    for (std::size_t p = 0; p < model.parts.size(); ++p) {
      const Part& part = model.parts[p];
      pugi::xml_node collision = link.append_child("collision");
      collision.append_attribute("name") = (part.link + "_" + std::to_string(p)).c_str();
      origin(collision, part.pose);
      geometry(collision, part);
    }
    pugi::xml_node inertial = link.append_child("inertial");
    Eigen::Isometry3d com = Eigen::Isometry3d::Identity();
    com.translation() = model.com;
    origin(inertial, com);
    inertial.append_child("mass").append_attribute("value") = format_decimals6(model.mass).c_str();
    // The parts filled uniformly, about the centre of mass (vmrd/scene/physics.hpp).
    const Eigen::Matrix3d i = model_inertia(model);
    pugi::xml_node inertia = inertial.append_child("inertia");
    const char* names[3][3] = {{"ixx", "ixy", "ixz"}, {"", "iyy", "iyz"}, {"", "", "izz"}};
    for (int r = 0; r < 3; ++r) {
      for (int c = r; c < 3; ++c) {
        inertia.append_attribute(names[r][c]) = format_decimals(i(r, c), 9).c_str();
      }
    }
    pugi::xml_node joint = robot.append_child("joint");
    joint.append_attribute("name") = ("world_to_" + link_name).c_str();
    joint.append_attribute("type") = "fixed";
    joint.append_child("parent").append_attribute("link") = "world";
    joint.append_child("child").append_attribute("link") = link_name.c_str();
    origin(joint, o.pose());
    pugi::xml_node obj = extra.append_child("object");
    obj.append_attribute("link") = link_name.c_str();
    obj.append_attribute("index") = ann.index;
    obj.append_attribute("class") = ann.name.c_str();
    obj.append_attribute("difficult") = ann.difficult ? 1 : 0;
    obj.append_attribute("source") = model.source.c_str();
  }
  for (const Object& ann : image.annotation.objects) {
    for (int parent : ann.parents) {
      pugi::xml_node r = extra.append_child("rests_on");
      r.append_attribute("child") = ("object_" + std::to_string(ann.index)).c_str();
      r.append_attribute("parent") = ("object_" + std::to_string(parent)).c_str();
    }
  }
  const Camera& cam = image.camera;
  robot.append_child("link").append_attribute("name") = "camera_optical";
  pugi::xml_node joint = robot.append_child("joint");
  joint.append_attribute("name") = "world_to_camera_optical";
  joint.append_attribute("type") = "fixed";
  joint.append_child("parent").append_attribute("link") = "world";
  joint.append_child("child").append_attribute("link") = "camera_optical";
  origin(joint, cam.world_to_camera.inverse());
  pugi::xml_node c = extra.append_child("camera");
  c.append_attribute("link") = "camera_optical";
  c.append_attribute("width") = cam.width;
  c.append_attribute("height") = cam.height;
  c.append_attribute("fx") = format_decimals6(cam.fx).c_str();
  c.append_attribute("fy") = format_decimals6(cam.fy).c_str();
  c.append_attribute("cx") = format_decimals6(cam.cx).c_str();
  c.append_attribute("cy") = format_decimals6(cam.cy).c_str();
  std::ostringstream out;
  doc.save(out, "  ", pugi::format_default, pugi::encoding_utf8);
  return out.str();
}

std::string format_camera_json(const Camera& cam) {
  std::string s =
      "{\n  \"width\": " + std::to_string(cam.width) +
      ",\n  \"height\": " + std::to_string(cam.height) + ",\n  \"fx\": " + format_number(cam.fx) +
      ",\n  \"fy\": " + format_number(cam.fy) + ",\n  \"cx\": " + format_number(cam.cx) +
      ",\n  \"cy\": " + format_number(cam.cy) +
      ",\n  \"camera_frame\": \"x right, y down, z forward (OpenCV)\",\n"
      "  \"world_to_camera\": [";
  const Eigen::Matrix4d m = cam.world_to_camera.matrix();
  for (int r = 0; r < 4; ++r) {
    s += r ? ",\n    [" : "\n    [";
    for (int c = 0; c < 4; ++c) s += (c ? ", " : "") + format_number(m(r, c));
    s += "]";
  }
  s += "\n  ]\n}\n";
  return s;
}

}  // namespace vmrd
