// The URDF of a synthetic scene (Scenes/<id>.urdf) and its camera (Scenes/<id>.camera.json):
// what a simulator needs to load the same scene (docs/synthetic-data.md).
#pragma once

#include <string>
#include <vector>

#include "vmrd/scene/synth.hpp"

namespace vmrd {

// A robot "scene_<id>": a link `world`; a link `object_<index>` per object with its parts as
// visuals and as collisions (the shapes it was simulated with) and its inertial (mass, centre of
// mass, the inertia of model_inertia), placed by a fixed joint from `world` (a simulator makes
// each object link a free body there); a link `camera_optical` (z
// forward, x right, y down, as OpenCV) placed by a fixed joint. What URDF has no element for
// (classes, the relations, the intrinsics) is in a <vmrd_scene> element, which URDF parsers
// ignore.
std::string format_scene_urdf(const std::string& id, const SynthImage& image,
                              const std::vector<ObjectModel>& library);

// {"width", "height", "fx", "fy", "cx", "cy", "world_to_camera": 4x4 row-major}.
std::string format_camera_json(const Camera& camera);

}  // namespace vmrd
