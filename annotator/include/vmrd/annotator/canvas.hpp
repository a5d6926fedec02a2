// The annotator's canvas: the image scaled to fit the window, every box with its class and node
// index, arrows for "rests on", pick-order numbers, the status line and the help overlay; and
// the geometry the window needs to turn mouse positions into image pixels, boxes and arrows.
// Drawing uses OpenCV's imgproc only (no window), so tests and benchmarks draw without a display.
//
// Coordinates:
// - Image pixels are VMRD's: 1-based, a box [xmin, xmax] covers the pixels xmin..xmax. Continuous
//   image positions (arrow ends, hit tests) put pixel x's centre at x, so the image spans
//   [0.5, width + 0.5).
// - Canvas pixels are 0-based, the image's top-left pixel at (0, 0). The image is shown at
//   `Viewport::width` x `Viewport::height` canvas pixels; canvas column c shows the image's
//   0-based continuous range [c * W / w, (c + 1) * W / w) (W image width, w shown width), so
//   it shows the 1-based image pixel floor(c * W / w) + 1. Rows likewise.
// - Arrows point from the object on top (the child) to its support (the parent), as in
//   `vmrd render`.
#pragma once

#include <opencv2/core.hpp>

#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "vmrd/types.hpp"

namespace vmrd::annotator {

// Where the image sits on the canvas and how its pixels map to the canvas's.
struct Viewport {
  int image_width = 0, image_height = 0;  // image pixels
  int width = 0, height = 0;              // canvas pixels covered by the image

  // The largest size of at most max_width x max_height with the image's aspect ratio, never
  // larger than the image itself (scale <= 1). Both sizes at least 1.
  static Viewport fit(int image_width, int image_height, int max_width, int max_height);

  double scale() const;  // shown width / image width
  bool contains(int col, int row) const;
  // The 1-based image pixel shown at canvas pixel (col, row), clamped to the image (so that a
  // drag that leaves the image ends on its border).
  Point to_image(int col, int row) const;
  // The canvas pixels showing a box, as an inclusive rectangle clamped to the image's part of
  // the canvas (at least 1 x 1).
  cv::Rect to_canvas(const Box& box) const;
  // A continuous image position to continuous canvas coordinates (canvas pixel c's centre at c).
  cv::Point2d to_canvas(const Point& p) const;
};

// The centre of a box, in continuous image coordinates.
Point box_centre(const Box& box);

// The box spanned by two image pixels (in any order), inclusive.
Box span_box(const Point& a, const Point& b);

// One "rests on" arrow, in continuous image coordinates: from the child's centre to a point of
// the parent. The point is the parent's centre, unless that lies inside the child's box (an
// object lying on a larger one); then it is the middle of the widest band of the parent's box
// outside the child's box, so the arrow leaves the child.
struct Arrow {
  int child = 0, parent = 0;  // node indices: child rests on parent
  Point from, to;
  bool operator==(const Arrow&) const = default;
};

// The arrows of every support relation (vmrd::support_edges: either side's lists), ascending by
// (parent, child).
std::vector<Arrow> arrows(const Annotation& annotation);

// What a click at an image position hits.
struct Hit {
  enum class Kind { none, box, link };
  Kind kind = Kind::none;
  int index = 0;              // Kind::box: the node index
  int child = 0, parent = 0;  // Kind::link: child rests on parent
  bool operator==(const Hit&) const = default;
};

// The thing under image position (x, y) (continuous image coordinates). An arrow is hit when the
// point is within `tolerance` image pixels of its segment, except within 2 x tolerance of its ends
// (the boxes' centres, where a click means the box); the nearest such arrow wins, and it wins
// over boxes. Otherwise the smallest box containing the point (ties: the later in the file, drawn
// on top); otherwise none.
Hit hit_test(const Annotation& annotation, double x, double y, double tolerance);

// The smallest box containing (x, y), ignoring arrows (to pick A and B of "rests on").
Hit hit_box(const Annotation& annotation, double x, double y);

// The eight handles of a selected box, drawn on its border.
enum class Handle {
  none,
  top_left,
  top,
  top_right,
  right,
  bottom_right,
  bottom,
  bottom_left,
  left
};

// The handle of `box` within `tolerance` canvas pixels (Chebyshev distance) of canvas pixel
// (col, row), or Handle::none. Corners win over edge midpoints.
Handle handle_at(const Viewport& viewport, const Box& box, int col, int row, int tolerance);

// The box after dragging `handle` to image pixel `to`: the sides the handle moves go to `to`,
// kept inside the image and never past the opposite side (a box is at least one pixel).
Box drag_handle(const Box& box, Handle handle, const Point& to, int image_width, int image_height);

// The move (dx, dy) shortened so that the box stays inside the image.
Point clamp_move(const Box& box, double dx, double dy, int image_width, int image_height);

// Colours (BGR).
cv::Scalar class_colour(const std::vector<std::string>& classes, const std::string& name);
inline const cv::Scalar kSelectedColour(0, 230, 255);  // the selected box, arrow and handles
inline const cv::Scalar kCycleColour(40, 40, 230);  // relations on a cycle, objects with no order
inline const cv::Scalar kArrowColour(255, 255, 255);
inline const cv::Scalar kFlaggedColour(0, 0, 255);     // a dashed frame around a flagged object
inline const cv::Scalar kProposalColour(255, 255, 0);  // a model's proposal: dashed, cyan

// The pick-order label of each object (by node index): "1" for layer 0 of vmrd::pick_layers
// (free to pick now), "2" for layer 1, ...; when the relations have a cycle, objects on it or
// under it (with no pick order) get "!" and the others their layer counted without them.
std::vector<std::pair<int, std::string>> pick_labels(const Annotation& annotation);

// Everything the canvas shows besides the annotation.
struct CanvasState {
  std::optional<int> selected;                       // node index of the selected box
  std::optional<std::pair<int, int>> selected_link;  // (child, parent) of the selected arrow
  std::optional<int> link_from;                      // "rests on": A, chosen, waiting for B
  std::optional<Box> rubber_band;                    // a box being drawn, image pixels
  // Objects a finding names (the review queue): a dashed red frame 3 pixels outside the box.
  std::vector<int> flagged;
  // A model's box proposals (proposals.hpp): dashed boxes on the box's border pixels, 2 pixels
  // wide, dashes of 8 pixels and gaps of 4 from each corner, with their label ("3? cup 0.97")
  // above; the selected one (a position in `proposals`) in kSelectedColour, the others in
  // kProposalColour. `proposal_link`: a relation proposal, a dashed line from the child's centre
  // to the parent's (continuous image coordinates).
  struct ProposalBox {
    Box box;
    std::string label;
  };
  std::vector<ProposalBox> proposals;
  std::optional<std::size_t> selected_proposal;
  std::optional<std::pair<Point, Point>> proposal_link;
  // The status line: "image 3 of 8  00003  unsaved  verified  [review]  mode: select", then
  // `message`.
  std::size_t position = 0;  // 0-based; shown 1-based
  std::size_t count = 0;
  std::string id;
  bool modified = false;
  bool verified = false;
  std::string review;  // after "verified", in red: "2 open findings" (empty: not shown)
  std::string mode;
  std::string message;
  bool message_is_error = false;
  bool show_help = false;
};

// Draws canvases for one image at a time. set_image scales the image once; draw() copies the
// scaled image and draws the overlays, reusing `out`'s memory when it has the canvas's size.
class Canvas {
 public:
  static constexpr int kMinWidth = 720;  // room for the status line under a small image

  // The image to show (8-bit, 1, 3 or 4 channels; shown as BGR), fitted into max_width x
  // max_height canvas pixels (never enlarged).
  void set_image(const cv::Mat& image, int max_width = 1280, int max_height = 960);
  // A grey image of this size, for an image file that is missing or unreadable.
  void set_blank(int width, int height, int max_width = 1280, int max_height = 960);

  const Viewport& viewport() const { return viewport_; }
  const cv::Mat& scaled_image() const { return scaled_; }
  int status_height() const;
  // The whole canvas: the image (at least kMinWidth wide) with the status line below it.
  cv::Size size() const;

  // Draws the annotation over the image. Objects whose class is not in `classes` are drawn grey.
  void draw(const Annotation& annotation, const std::vector<std::string>& classes,
            const CanvasState& state, cv::Mat& out) const;

  // Where draw() puts an object's pick-order circle (canvas pixels), and its radius.
  cv::Point pick_centre(const Box& box) const;
  static constexpr int kPickRadius = 10;

 private:
  Viewport viewport_;
  cv::Mat scaled_;
};

}  // namespace vmrd::annotator
