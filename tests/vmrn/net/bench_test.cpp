// vmrn bench's measurement: one row per object count, every part timed, and its refusals.
#include "vmrn/net/bench.hpp"

#include <gtest/gtest.h>
#include <torch/torch.h>

#include <stdexcept>

#include "vmrn/net/net_config.hpp"

namespace vmrn {
namespace {

TEST(Bench, TimesEveryPartForEachObjectCount) {
  torch::manual_seed(0);
  NetConfig config = make_config("compact", 5, 64);
  Vmrn net(config);
  BenchOptions options;
  options.objects = {2, 4};
  options.runs = 3;
  options.warmup = 1;
  const BenchResult r = bench(*net, options);
  ASSERT_EQ(r.rows.size(), 2u);
  EXPECT_EQ(r.rows[0].objects, 2);
  EXPECT_EQ(r.rows[1].objects, 4);
  for (const BenchRow& row : r.rows) {
    EXPECT_GT(row.features_ms, 0);
    EXPECT_GT(row.detector_ms, 0);
    EXPECT_GT(row.relations_ms, 0);
    EXPECT_DOUBLE_EQ(row.total_ms(), row.features_ms + row.detector_ms + row.relations_ms);
    EXPECT_GT(row.relation_share(), 0);
    EXPECT_LT(row.relation_share(), 1);
  }
  // The backbone and the detector are measured once, whatever the object count.
  EXPECT_EQ(r.rows[0].features_ms, r.rows[1].features_ms);
  EXPECT_EQ(r.rows[0].detector_ms, r.rows[1].detector_ms);
  EXPECT_GT(r.peak_rss_mb, 1);
  EXPECT_GT(r.parameters, 1000);
  EXPECT_EQ(r.device, "cpu");
  EXPECT_EQ(r.image, "pseudo-random");
  EXPECT_LE(r.detections, static_cast<std::size_t>(config.max_detections));
  EXPECT_TRUE(net->is_training());  // the mode is given back

  const std::string table = format_bench(r);
  EXPECT_NE(
      table.find("objects  features ms  detector ms  OP2L+head ms  total ms  OP2L+head share\n"),
      std::string::npos)
      << table;
  EXPECT_NE(table.find("\n      4  "), std::string::npos) << table;
}

// --flip: the same rows, said in the header; the plain table does not say it.
TEST(Bench, FlipTimesBothPassesAndSaysSo) {
  torch::manual_seed(0);
  NetConfig config = make_config("compact", 5, 64);
  Vmrn net(config);
  BenchOptions options;
  options.objects = {3};
  options.runs = 2;
  options.warmup = 0;
  const BenchResult plain = bench(*net, options);
  options.flip = true;
  const BenchResult flipped = bench(*net, options);
  EXPECT_FALSE(plain.flip);
  EXPECT_TRUE(flipped.flip);
  ASSERT_EQ(flipped.rows.size(), 1u);
  EXPECT_EQ(flipped.rows[0].objects, 3);
  EXPECT_GT(flipped.rows[0].features_ms, 0);
  EXPECT_GT(flipped.rows[0].detector_ms, 0);
  EXPECT_GT(flipped.rows[0].relations_ms, 0);
  EXPECT_LE(flipped.detections, static_cast<std::size_t>(config.max_detections));
  EXPECT_NE(format_bench(flipped).find("M parameters, flipped pass too (--flip)\n"),
            std::string::npos)
      << format_bench(flipped);
  EXPECT_EQ(format_bench(plain).find("flipped"), std::string::npos);
}

TEST(Bench, RefusesWhatCannotBeMeasured) {
  Vmrn net(make_config("compact", 5, 64));
  BenchOptions options;
  options.objects = {1};
  try {
    bench(*net, options);
    ADD_FAILURE() << "no error";
  } catch (const std::invalid_argument& e) {
    EXPECT_STREQ(e.what(), "bench: object counts are 2 to 100, not 1");
  }
  options.objects = {2};
  options.runs = 0;
  EXPECT_THROW(bench(*net, options), std::invalid_argument);
}

}  // namespace
}  // namespace vmrn
