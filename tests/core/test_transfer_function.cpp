#include <gtest/gtest.h>

#include "pvr/core/transfer_function.hpp"
#include "pvr/core/transfer_table.hpp"
#include "test_support.hpp"

namespace pvr {
namespace {

using test::expect_input_error;

const char* kText =
    "# comment line\n"
    "10  0 0 1  0.0   # trailing comment\n"
    "\n"
    "100 0 1 0  0.5\n"
    "200 1 0 0  0.0\n";

TEST(TransferFunction, ParsesTextWithComments) {
  const TransferFunction tf = TransferFunction::parse_text(kText, "t.tf");
  ASSERT_EQ(tf.points().size(), 3u);
  EXPECT_DOUBLE_EQ(tf.evaluate(55).opacity, 0.25);
  EXPECT_DOUBLE_EQ(tf.evaluate(55).colour.b, 0.5);
  EXPECT_DOUBLE_EQ(tf.evaluate(0).opacity, 0.0);     // clamped below
  EXPECT_DOUBLE_EQ(tf.evaluate(300).colour.r, 1.0);  // clamped above
}

TEST(TransferFunction, ListFormRoundTrips) {
  const TransferFunction tf = TransferFunction::parse_text(kText, "t.tf");
  const TransferFunction again = TransferFunction::parse_list(tf.to_list());
  ASSERT_EQ(again.points().size(), 3u);
  EXPECT_DOUBLE_EQ(again.evaluate(150).opacity, tf.evaluate(150).opacity);
  const TransferFunction flat = TransferFunction::parse_list("10 0 0 1 0  100 0 1 0 0.5");
  EXPECT_DOUBLE_EQ(flat.evaluate(100).opacity, 0.5);
  const TransferFunction text_again = TransferFunction::parse_text(tf.to_text(), "round trip");
  EXPECT_EQ(text_again.points().size(), 3u);
}

TEST(TransferFunction, StepAtOneScalar) {
  const TransferFunction tf = TransferFunction::parse_list("{0 1 1 1 0} {50 1 1 1 0.5} {50 1 1 1 0} {100 1 1 1 0}");
  EXPECT_DOUBLE_EQ(tf.evaluate(49.999).opacity > 0.49 ? 1 : 0, 1);
  EXPECT_DOUBLE_EQ(tf.evaluate(50.001).opacity, 0.0);
}

TEST(TransferFunction, NonzeroOpacityRange) {
  const TransferFunction tf = TransferFunction::parse_text(kText, "t.tf");
  EXPECT_FALSE(tf.opacity_nonzero_in(0, 10));
  EXPECT_TRUE(tf.opacity_nonzero_in(0, 10.5));
  EXPECT_TRUE(tf.opacity_nonzero_in(150, 160));
  EXPECT_FALSE(tf.opacity_nonzero_in(200, 255));
  EXPECT_TRUE(tf.opacity_nonzero_in(5, 250));  // spans the whole window
}

TEST(TransferTable, ClassificationAgreesWithItsOwnLookups) {
  const TransferFunction tf = TransferFunction::parse_text(kText, "t.tf");
  const TransferTable table(tf, 0.5, ExponentialModel::Exact);
  EXPECT_FALSE(table.opacity_nonzero_in(0, 10));
  EXPECT_FALSE(table.opacity_nonzero_in(-100, 9));
  EXPECT_FALSE(table.opacity_nonzero_in(200, 1000));
  EXPECT_TRUE(table.opacity_nonzero_in(0, 300));
  // Wherever the table says "zero", every lookup in the range is zero.
  for (float lo = -5; lo < 260; lo += 3.7f) {
    for (float hi = lo; hi < lo + 20; hi += 1.3f) {
      if (table.opacity_nonzero_in(lo, hi)) continue;
      for (float s = lo; s <= hi; s += 0.01f) ASSERT_EQ(table.lookup(s).alpha, 0.0f) << s;
    }
  }
}

TEST(TransferTable, StoresStepCorrectedOpacity) {
  const TransferFunction tf = TransferFunction::parse_list("{0 1 1 1 0.5} {1 1 1 1 0.5}");
  const TransferTable exact(tf, 0.25, ExponentialModel::Exact), taylor(tf, 0.25, ExponentialModel::Taylor);
  EXPECT_NEAR(exact.lookup(0.5f).alpha, 1.0 - std::pow(0.5, 0.25), 1e-6);
  EXPECT_NEAR(taylor.lookup(0.5f).alpha, std::log(2.0) * 0.25, 1e-6);
}

TEST(TransferFunction, RejectsBadInput) {
  expect_input_error([] { TransferFunction::parse_text("10 0 0 1\n", "a.tf"); },
                     {"a.tf", "line 1", "expected 5 numbers"});
  expect_input_error([] { TransferFunction::parse_text("# x\n10 0 0 1 0\n5 0 0 1 0\n", "b.tf"); },
                     {"b.tf", "line 3", "smaller"});
  expect_input_error([] { TransferFunction::parse_text("10 0 0 1 1.5\n", "c.tf"); }, {"c.tf", "line 1", "[0,1]"});
  expect_input_error([] { TransferFunction::parse_text("10 0 nan 1 0.5\n", "d.tf"); }, {"d.tf", "line 1", "nan"});
  expect_input_error([] { TransferFunction::parse_text("# only comments\n", "e.tf"); }, {"e.tf", "no control points"});
  expect_input_error([] { TransferFunction::parse_list("{1 2 3}"); }, {"groups of 5"});
  expect_input_error([] { TransferFunction::read_file("/nonexistent/x.tf"); }, {"/nonexistent/x.tf", "cannot open"});
}

}  // namespace
}  // namespace pvr
