// The configuration of a VMRN network: which backbone, the SSD default boxes and matching, the
// Object Pairing Pooling Layer (OP2L) and relation head, and the weights of the training loss.
// Plain values, no libtorch, so that programs can parse and print it cheaply.
//
// Two configs share every interface (vmrn::Vmrn takes either):
// - "vgg16": VGG-16 convolutions up to conv4_3 (stride 8, 512 channels: the shared map), then
//   pool4, conv5_1..conv5_3, pool5 (3x3, stride 1), conv6 (3x3, dilation 6, 1024) and conv7 (1x1,
//   1024), then the SSD300 extra layers conv8..conv11. At 300 x 300 the six source maps are
//   38, 19, 10, 5, 3 and 1 cells wide: 8732 default boxes. Relation branches of 128 channels, two
//   fully connected layers of 2048.
// - "compact": convolutions to the stride-8 shared map: a stem to stride 4 and 32 channels (3x3
//   convolutions of stride 2 to 16 and then 32 channels; or, patch_stem, one 4x4 convolution of
//   stride 4), stride4_convs 3x3 convolutions of 32 channels (0), 64 channels at stride 8
//   (stride8_channels: the 3x3 downsampling convolution, then stride8_convs more: 3), then five
//   3x3 extra layers of 128 channels
//   (stride 2, or stride 1 without padding where the map is 3 cells wide; the first, at stride
//   16, followed by stride16_convs more: 2), so at 300 x 300 the source maps are also 38, 19,
//   10, 5, 3, 1. Relation branches of 32 channels and two fully connected layers of 256: at 2
//   CPU cores the paper's 2048 would cost more than the rest of the network. A top-down path
//   (top_down) adds the 19 x 19 map, through a 1x1 convolution and nearest upsampling, to the
//   shared map.
// No pretrained weights exist here, so both train from scratch and normalise (with batch_norm
// on): batch normalisation after every convolution up to the shared map (and vgg16's conv5 to
// conv7), group normalisation (32 groups) in the SSD extra layers, whose maps are too small for
// batch statistics (a 1 x 1 map at batch 1 has none), and in the relation branches, whose batch is
// a varying number of pairs.
#pragma once

#include <string>
#include <string_view>
#include <vector>

namespace vmrn {

struct NetConfig {
  std::string name;        // "compact" or "vgg16"
  int num_classes = 0;     // object classes (the tensor file's class list); background excluded
  int image_size = 300;    // square input, pixels
  bool batch_norm = true;  // the normalisation layers above; off: none (convolutions get biases)
  // The shared map, before its heads and OP2L, plus the second source map through a 1x1
  // convolution (to the shared map's channels) and nearest upsampling: the context of the
  // larger cells for the small objects and the objects that overlap. On in compact (off:
  // --no-top-down); off in vgg16, as in the paper. Missing from a config text (older
  // checkpoints): off.
  bool top_down = false;
  // compact's backbone: the 3x3 convolutions after the downsampling one at stride 4 (32
  // channels) and at stride 8 (stride8_channels; the last gives the shared map): 0 and 3. Missing
  // from a compact config text (checkpoints from before them): 1 and 1, the earlier compact.
  // vgg16 has VGG-16's layers: 0 and 0, and the backbone refuses others.
  int stride4_convs = 0, stride8_convs = 0;
  // compact's stem: one 4x4 convolution of stride 4 to 32 channels (a 75 x 75 map from 300
  // pixels, each cell from its own 4 x 4 patch), instead of 3x3 convolutions of stride 2 to 16
  // and then 32 channels (a 150 x 150 map between them): off (on: 6 to 20% less time a training
  // step, which a wider stride-8 stage can take; docs/results.md). Missing from a config text
  // (checkpoints from before it): off. vgg16: off, and the backbone refuses on.
  bool patch_stem = false;
  // compact's channels at stride 8: the downsampling convolution, the stride8_convs after it
  // and so the shared map: 64. Missing from a compact config text (checkpoints from before it):
  // 64. vgg16: 0 (conv4_3 has its 512), and the backbone refuses others.
  int stride8_channels = 0;
  // compact's 3x3 convolutions of 128 channels after the stride-16 downsampling one (the last
  // gives the second source map, and the top-down path's input): 2. Missing from a config text
  // (checkpoints from before it): 0. vgg16: 0, and the backbone refuses others.
  int stride16_convs = 0;

  // SSD default boxes, one entry per source map. Sizes are fractions of the image side (SSD300:
  // 30, 60, 111, 162, 213, 264 and 315 pixels of 300).
  std::vector<double> min_sizes{0.1, 0.2, 0.37, 0.54, 0.71, 0.88};
  std::vector<double> max_sizes{0.2, 0.37, 0.54, 0.71, 0.88, 1.05};
  std::vector<std::vector<int>> aspect_ratios{{2}, {2, 3}, {2, 3}, {2, 3}, {2}, {2}};
  double variance_center = 0.1, variance_size = 0.2;
  // A default box is positive from match_iou with a ground truth (SSD's 0.5 in both configs).
  // Below negative_iou it is a background candidate for the hard negative mining; in
  // [negative_iou, match_iou) it is neither (a neutral zone, as RetinaNet's 0.4-0.5).
  // negative_iou == match_iou: none, as in SSD and both configs. A config text without
  // negative_iou (older checkpoints) has none.
  double match_iou = 0.5;
  double negative_iou = 0.5;
  int negatives_per_positive = 3;
  // How default boxes become positive: "iou" (SSD: from match_iou, and each ground truth's best
  // box) or "atss" (Zhang et al., CVPR 2020, per object: on each source map the default boxes of
  // the atss_top_k cells nearest the object's centre are candidates, and those whose IoU is at
  // least the mean plus the standard deviation of the candidates' IoUs, centre inside the box,
  // are positive; an object left without one takes its best box if no other holds it). ATSS gives a
  // thin object (a pen's best IoU with any default box is near 0.3) positives of its own shape,
  // where SSD's fixed threshold gives it only the forced one. Both configs: "iou". Missing from a
  // config text (older checkpoints): "iou".
  std::string assignment = "iou";
  int atss_top_k = 9;

  // Inference: per class, scores >= score_threshold, the top_k_per_class best, greedy NMS at
  // nms_iou; then at most max_detections per image, best first.
  double score_threshold = 0.01, nms_iou = 0.45;
  int top_k_per_class = 200, max_detections = 100;
  // How a detection is scored: "class" (SSD: per class its probability, NMS per class; with the
  // class head, the geometric mean of the two classifiers' probabilities) or "objectness" (the
  // default box's objectness 1 - p(background), NMS among all classes' boxes at once, then each
  // kept box scored objectness x P(class | object), from the class head where there is one, else
  // from the SSD head (its class probabilities over the objectness), its best classes_per_box
  // classes kept). Both configs: "class"; missing from a config text (older checkpoints):
  // "class". `vmrn predict --scores` overrides it for a trained run.
  std::string detection_scores = "class";
  int classes_per_box = 3;

  // OP2L and the relation head.
  int roi_size = 7;      // ROI-aligned features are roi_size x roi_size
  int roi_sampling = 2;  // bilinear samples per bin and axis, averaged
  int relation_branch_channels = 128;
  int relation_fc = 2048;
  // The union branch also takes the pair's two spatial masks (pair_masks, op2l.hpp). On in both
  // configs; off (--no-masks) is the paper's head. A config text without the key (checkpoints
  // from before the masks) reads as off.
  bool relation_masks = true;
  // The head also takes the pair's boxes as numbers (pair_geometry, op2l.hpp). On in both
  // configs; off: --no-geometry. Missing from a config text (older checkpoints): off.
  bool relation_geometry = true;
  // Relations judged per image: relation_context layers of self-attention (a transformer
  // encoder, RelationContextImpl in relation_head.hpp) over the image's boxes (each its ROI
  // features and its box) before the pair classifier, which then also sees the subject's and the
  // object's encoding. 0 in both configs (the pairs judged one at a time); missing from a config
  // text (older checkpoints): 0.
  int relation_context = 0;
  // A second look at each detection's class (class_head.hpp), trained on the ground-truth boxes
  // and the detector's current detections; at inference a detection's score becomes the
  // geometric mean of the SSD head's probability and this head's for its class
  // (VmrnImpl::rescore). Off in both configs (on: --class-head). Missing from a config text
  // (older checkpoints): off.
  bool class_head = false;
  // The class head's detections in training: score >= class_score, at most class_max_detections
  // an image, best first, each labelled by the ground truth it overlaps most at IoU >=
  // online_min_iou, else the background. Low enough to hold the boxes on part of an object that
  // it rescores at inference. Missing from a config text (the first class head's checkpoints):
  // the online data's, online_score and online_max_detections.
  double class_score = 0.05;
  int class_max_detections = 24;
  // The class head as a second stage: its box features pooled from the first class_head_maps
  // source maps (1: the shared stride-8 map; 2: also the stride-16 map, whose cells see four
  // times the area, the features of each map ROI-aligned to roi_size x roi_size and stacked),
  // then class_head_convs 3x3 convolutions of ClassHeadImpl::kChannels with group normalisation
  // and ReLU before its fully connected layers. 1 and 0 (the first class head) in both configs;
  // missing from a config text (older checkpoints): 1 and 0.
  int class_head_maps = 1;
  int class_head_convs = 0;

  // Training loss: mu * L_det + (1 - mu) * (lambda * L_online + (1 - lambda) * L_offline).
  double mu = 0.5, lambda = 0.5;
  // lambda_by_pairs: each batch's lambda is its online pairs over all its relation pairs (online
  // and offline), so that the relation term is the mean cross entropy over every pair of the
  // batch, whichever data it comes from; a batch without online pairs (early in training) gives
  // the offline pairs the whole relation weight. `lambda` is then unused. Off in both configs
  // (on: --lambda pairs). Missing from a config text (older checkpoints): off.
  bool lambda_by_pairs = false;
  bool relation_grad = true;  // false: --no-rel-grad, the shared map is detached before OP2L
  bool online = true, offline = true;  // which relation data (--rel-data)
  // Online data: detections with score >= online_score (at most online_max_detections per
  // image, best first), each labelled by the ground truth it overlaps most if that IoU is at
  // least online_min_iou (else dropped).
  double online_score = 0.5, online_min_iou = 0.5;
  int online_max_detections = 10;

  bool operator==(const NetConfig&) const = default;

  // Default boxes per cell of source map k: 2 + 2 * aspect_ratios[k].size().
  int boxes_per_cell(std::size_t k) const {
    return 2 + 2 * static_cast<int>(aspect_ratios[k].size());
  }
};

// The config named `name` ("compact" or "vgg16") for `num_classes` classes and square images of
// `image_size` pixels. Throws std::invalid_argument for another name, num_classes < 1, or an
// image size the backbone cannot take (vgg16 needs at least 268 pixels, compact 16).
NetConfig make_config(std::string_view name, int num_classes, int image_size = 300);

// The names make_config accepts.
std::vector<std::string> config_names();

// Every field as "key value" lines (lists space-separated, numbers exact: %.17g), and back:
// config_from_text(to_text(c)) == c. config_from_text starts from make_config(name, classes,
// image size) of the text and then sets each key given; it throws std::invalid_argument naming
// the line for an unknown key or a value that does not parse.
std::string to_text(const NetConfig& config);
NetConfig config_from_text(std::string_view text);

}  // namespace vmrn
