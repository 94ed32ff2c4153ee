#pragma once
// Fixed viewpoints and auto-framing. Projection is orthographic, so sizes read the same across the
// image and a figure frames exactly the content's bounding box.
//
// The frame the points are given in (DESIGN.md, frames):
//  - camera: the optical frame, x right, y down, z forward (the camera sits behind the seated
//    person and looks at the back);
//  - chair:  X to the camera's right, Y up, Z from the back toward the camera.
// Views:
//  - back: looking at the back from behind, as the camera sees it (person's right on the image's
//    right, head up);
//  - side: from the person's right, looking toward their left: head up, the person's front on the
//    image's right, their back (and the camera behind it) on the image's left.
#include <Eigen/Core>
#include <string>
#include <vector>

namespace bathbench::render {

enum class DataFrame { camera, chair };
/// back_and_side renders the two views as panels, each framed on its own: the back view on the
/// left in 60 % of the width, the side view on the right in the rest.
enum class View { back, side, back_and_side };

std::string to_string(View view);
/// "back" | "side" | "back_and_side"; throws std::invalid_argument
View view_from_string(const std::string& name);

/// A view direction in the data frame: the image's right, the image's up, and the direction the
/// viewer looks (all unit, right-handed: right × up = −forward).
struct ViewAxes {
  Eigen::Vector3f right, up, forward;
};
ViewAxes view_axes(View view, DataFrame frame);  ///< back or side only

/// Orthographic window in view coordinates that holds the given points with a margin, widened to
/// the image's aspect ratio.
struct Framing {
  float left = -1, right = 1, bottom = -1, top = 1;  ///< [m] along ViewAxes right / up
  float near_m = -1, far_m = 1;                      ///< [m] along forward, eye at the bbox centre
  Eigen::Vector3f centre = Eigen::Vector3f::Zero();  ///< [m] data frame
};
Framing frame_points(const std::vector<Eigen::Vector3f>& points, const ViewAxes& axes, float aspect,
                     float margin);

}  // namespace bathbench::render
