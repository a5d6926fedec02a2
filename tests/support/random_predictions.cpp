#include "support/random_predictions.hpp"

#include <algorithm>
#include <cmath>

#include "vmrd/relation_graph.hpp"

namespace vmrd::testing {

namespace {

double round_to(double v, double step) {
  return std::round(v / step) * step;
}

vmrn::RelationScores scores_for(std::mt19937_64& rng, Relation r, bool decimals) {
  std::uniform_real_distribution<double> u(0.0, 1.0);
  vmrn::RelationScores s{u(rng), u(rng), u(rng)};
  s[static_cast<int>(r) - 1] += 1.0;
  const double sum = s[0] + s[1] + s[2];
  for (double& v : s) v = decimals ? v / sum : round_to(v / sum, 0.0001);
  return s;
}

Relation other_than(std::mt19937_64& rng, Relation r) {
  const int k = static_cast<int>(r) - 1;
  const int shift = std::uniform_int_distribution<int>(1, 2)(rng);
  return static_cast<Relation>((k + shift) % 3 + 1);
}

Relation swapped(Relation r) {
  if (r == Relation::parent) return Relation::child;
  if (r == Relation::child) return Relation::parent;
  return r;
}

// Entries for the pair (a, b) whose true label (a -> b) is `truth`.
void add_pair(std::mt19937_64& rng, std::vector<vmrn::PairPrediction>& out, int a, int b,
              Relation truth, const RandomPredictionOptions& o) {
  std::bernoulli_distribution coin(0.5);
  if (std::bernoulli_distribution(o.omit)(rng)) return;
  const int entries = std::bernoulli_distribution(o.twice)(rng) ? 2 : 1;
  for (int e = 0; e < entries; ++e) {
    Relation r = std::bernoulli_distribution(o.right)(rng) ? truth : other_than(rng, truth);
    vmrn::PairPrediction p;
    p.subject = a;
    p.object = b;
    if (coin(rng)) {
      std::swap(p.subject, p.object);
      r = swapped(r);
    }
    if (coin(rng)) {
      p.value = r;
    } else {
      p.value = scores_for(rng, r, o.decimals);
    }
    out.push_back(p);
  }
}

}  // namespace

vmrn::ImagePredictions random_image_predictions(std::mt19937_64& rng, const std::string& id,
                                                const Annotation& annotation,
                                                const std::vector<std::string>& classes,
                                                const RandomPredictionOptions& o) {
  std::uniform_real_distribution<double> u(0.0, 1.0);
  std::normal_distribution<double> n(0.0, 1.0);
  vmrn::ImagePredictions image;
  image.id = id;
  const RelationGraph graph = build_relation_graph(annotation);
  std::vector<int> source;  // ground-truth position of each detection, or -1
  auto score = [&](double lo, double hi) {
    const double s = lo + (hi - lo) * u(rng);
    return o.decimals ? s : round_to(s, 0.0001);
  };
  auto coord = [&](double v) { return o.decimals ? v : std::round(v); };
  const double w = annotation.size.width > 0 ? annotation.size.width : 640;
  const double h = annotation.size.height > 0 ? annotation.size.height : 480;
  for (std::size_t g = 0; g < annotation.objects.size(); ++g) {
    if (!std::bernoulli_distribution(o.detect)(rng)) continue;
    const Object& obj = annotation.objects[g];
    vmrn::Detection d;
    d.label = obj.name;
    if (!classes.empty() && std::bernoulli_distribution(o.mislabel)(rng)) {
      d.label = classes[std::uniform_int_distribution<std::size_t>(0, classes.size() - 1)(rng)];
    }
    d.score = score(0.2, 1.0);
    const double bw = obj.box.width(), bh = obj.box.height();
    d.box.xmin = coord(obj.box.xmin + o.jitter * bw * n(rng));
    d.box.ymin = coord(obj.box.ymin + o.jitter * bh * n(rng));
    d.box.xmax = coord(obj.box.xmax + o.jitter * bw * n(rng));
    d.box.ymax = coord(obj.box.ymax + o.jitter * bh * n(rng));
    if (d.box.xmin > d.box.xmax) std::swap(d.box.xmin, d.box.xmax);
    if (d.box.ymin > d.box.ymax) std::swap(d.box.ymin, d.box.ymax);
    image.detections.push_back(d);
    source.push_back(static_cast<int>(g));
  }
  const int spurious = std::poisson_distribution<int>(o.spurious)(rng);
  for (int k = 0; k < spurious && !classes.empty(); ++k) {
    vmrn::Detection d;
    d.label = classes[std::uniform_int_distribution<std::size_t>(0, classes.size() - 1)(rng)];
    d.score = score(0.0, 0.8);
    const double x = coord(1 + u(rng) * (w - 40)), y = coord(1 + u(rng) * (h - 40));
    d.box = {x, y, coord(x + 10 + u(rng) * 100), coord(y + 10 + u(rng) * 100)};
    image.detections.push_back(d);
    source.push_back(-1);
  }
  // Shuffle the detections (a model lists them in its own order) and keep `source` in step.
  std::vector<std::size_t> perm(image.detections.size());
  for (std::size_t k = 0; k < perm.size(); ++k) perm[k] = k;
  std::shuffle(perm.begin(), perm.end(), rng);
  std::vector<vmrn::Detection> dets;
  std::vector<int> src;
  for (std::size_t k : perm) {
    dets.push_back(image.detections[k]);
    src.push_back(source[k]);
  }
  image.detections = std::move(dets);
  source = std::move(src);

  const auto nd = static_cast<int>(image.detections.size());
  for (int a = 0; a < nd; ++a) {
    for (int b = a + 1; b < nd; ++b) {
      const Relation truth =
          source[a] >= 0 && source[b] >= 0 ? graph.at(source[a], source[b]) : Relation::none;
      add_pair(rng, image.relations, a, b, truth, o);
    }
  }
  std::shuffle(image.relations.begin(), image.relations.end(), rng);
  if (o.gt_relations) {
    // Only objects whose index is their own (gt_relations names objects by <index>).
    std::vector<std::size_t> unique;
    for (std::size_t g = 0; g < annotation.objects.size(); ++g) {
      const int index = annotation.objects[g].index;
      if (std::count_if(annotation.objects.begin(), annotation.objects.end(),
                        [&](const Object& x) { return x.index == index; }) == 1) {
        unique.push_back(g);
      }
    }
    image.gt_relations.emplace();
    for (std::size_t a = 0; a < unique.size(); ++a) {
      for (std::size_t b = a + 1; b < unique.size(); ++b) {
        std::vector<vmrn::PairPrediction> pairs;
        add_pair(rng, pairs, 0, 1, graph.at(unique[a], unique[b]), o);
        for (vmrn::PairPrediction& p : pairs) {
          p.subject = annotation.objects[unique[p.subject == 0 ? a : b]].index;
          p.object = annotation.objects[unique[p.object == 0 ? a : b]].index;
          image.gt_relations->push_back(p);
        }
      }
    }
  }
  return image;
}

vmrn::Predictions random_predictions(const std::vector<std::string>& ids,
                                     const std::vector<Annotation>& annotations,
                                     const std::vector<std::string>& classes, std::uint64_t seed,
                                     const RandomPredictionOptions& options) {
  std::mt19937_64 rng(seed);
  vmrn::Predictions p;
  p.relation_score_threshold = 0.5;
  p.images.reserve(ids.size());
  for (std::size_t k = 0; k < ids.size(); ++k) {
    p.images.push_back(random_image_predictions(rng, ids[k], annotations[k], classes, options));
  }
  return p;
}

}  // namespace vmrd::testing
