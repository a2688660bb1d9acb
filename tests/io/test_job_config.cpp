// The config file: what a good file means (intervals exactly as the decimals say), and
// one test per kind of mistake, each naming the exact file, line and key.
#include <gtest/gtest.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cmath>
#include <filesystem>
#include <fstream>

#include "decimal_oracle.hpp"
#include "io/job_config.hpp"

using namespace thom;
using namespace std::string_literals;
using samples::mpfr_enclosure;

namespace {

const std::string kFile = "jobs/test.cfg";
const std::string kManipulator = "[manipulator]\nd2 = 1\nd3 = 1.5\nd4 = 0.7\nr2 = 0.5\n";

JobConfig parse(const std::string& text) { return parse_config(kFile, text); }

// The error parse_config gives for `text`, checked to be one line in the documented form.
ConfigError error_of(const std::string& text) {
  try {
    parse(text);
  } catch (const ConfigError& e) {
    const std::string msg = e.what();
    EXPECT_EQ(msg.find('\n'), std::string::npos) << msg;
    const std::string head = kFile + ":" + std::to_string(e.line()) + ": key '" + e.key() + "': ";
    EXPECT_EQ(msg.rfind(head, 0), 0u) << msg;
    EXPECT_GT(msg.size(), head.size()) << "no message after the key";
    return e;
  }
  ADD_FAILURE() << "accepted:\n" << text;
  return ConfigError("", -1, "", "");
}

void expect_error(const std::string& text, int line, const std::string& key, const std::string& words) {
  const ConfigError e = error_of(text);
  EXPECT_EQ(e.file(), kFile);
  EXPECT_EQ(e.line(), line) << e.what();
  EXPECT_EQ(e.key(), key) << e.what();
  EXPECT_NE(std::string(e.what()).find(words), std::string::npos) << e.what();
}

void expect_bounds(const Interval& x, double l, double h) {
  EXPECT_EQ(lo(x), l);
  EXPECT_EQ(hi(x), h);
}

// ---- what a good file means

TEST(JobConfig, DecimalsBecomeTheirTightestEnclosures) {
  const JobConfig c = parse(kManipulator + "r3 = [0.1, 0.7]\nbeta2 = -2.5e-3\n");
  // 0.7 is no double: two consecutive doubles; 0.5, 1 and 1.5 are doubles: points.
  const auto [l7, h7] = mpfr_enclosure("0.7");
  ASSERT_LT(l7, h7);
  EXPECT_EQ(std::nextafter(l7, 1.0), h7);
  expect_bounds(c.manipulator.d4, l7, h7);
  expect_bounds(c.manipulator.r2, 0.5, 0.5);
  expect_bounds(c.manipulator.d2, 1.0, 1.0);
  expect_bounds(c.manipulator.d3, 1.5, 1.5);
  // An interval is the hull of its ends' enclosures.
  expect_bounds(c.manipulator.r3, mpfr_enclosure("0.1").first, h7);
  const auto [lb, hb] = mpfr_enclosure("-2.5e-3");
  expect_bounds(c.manipulator.beta2, lb, hb);
  expect_bounds(c.manipulator.beta3, 0.0, 0.0);  // default
  EXPECT_EQ(c.path, kFile);
  EXPECT_FALSE(c.sweep.active());
}

TEST(JobConfig, Defaults) {
  const JobConfig c = parse(kManipulator);
  // The default joint box is the tightest hull of the decimals ±3.1415.
  const double l = mpfr_enclosure("-3.1415").first, h = mpfr_enclosure("3.1415").second;
  expect_bounds(c.search.theta2, l, h);
  expect_bounds(c.search.theta3, l, h);
  EXPECT_LT(mpfr_enclosure("3.1415").first, mpfr_enclosure("3.1415").second);  // no double
  EXPECT_EQ(c.search.cusp_precision, 1e-4);
  EXPECT_EQ(c.search.node_precision, 2.5e-10);
  EXPECT_EQ(c.search.band(), 1e-4);  // band_width defaults to cusp_precision
  EXPECT_EQ(c.search.newton, NewtonOperator::HansenSengupta);
  EXPECT_TRUE(c.search.search_cusps);
  EXPECT_TRUE(c.search.search_nodes);
  EXPECT_EQ(c.singular_set_precision, 0.0);
  EXPECT_EQ(c.output, "");
  EXPECT_EQ(c.flush_seconds, 10.0);
  EXPECT_EQ(c.checkpoint_seconds, 60.0);
}

TEST(JobConfig, EverySetting) {
  const JobConfig c = parse(kManipulator +
                            "[search]\n"
                            "theta2 = [-1, 2]\n"
                            "theta3 = [0, 3.1]\n"
                            "cusp_precision = 1e-3\n"
                            "node_precision = 1e-9\n"
                            "band_width = 0.002\n"
                            "newton = krawczyk\n"
                            "cusps = no\n"
                            "nodes = yes\n"
                            "singular_set_precision = 0.01\n"
                            "[output]\n"
                            "file = out/run.h5\n"
                            "flush_seconds = 2.5\n"
                            "checkpoint_seconds = 30\n");
  expect_bounds(c.search.theta2, -1.0, 2.0);
  expect_bounds(c.search.theta3, 0.0, mpfr_enclosure("3.1").second);
  EXPECT_EQ(c.search.cusp_precision, 1e-3);
  EXPECT_EQ(c.search.node_precision, 1e-9);
  EXPECT_EQ(c.search.band_width, 0.002);
  EXPECT_EQ(c.search.newton, NewtonOperator::Krawczyk);
  EXPECT_FALSE(c.search.search_cusps);
  EXPECT_TRUE(c.search.search_nodes);
  EXPECT_EQ(c.singular_set_precision, 0.01);
  EXPECT_EQ(c.output, "out/run.h5");
  EXPECT_EQ(c.flush_seconds, 2.5);
  EXPECT_EQ(c.checkpoint_seconds, 30.0);
}

TEST(JobConfig, CommentsAndWhitespace) {
  const std::string text =
      "# a manipulator of the paper\r\n"
      "; another comment style\r\n"
      "\r\n"
      "  [ manipulator ]   # comment after a header\r\n"
      "\td2\t=\t1\t# tab separated\r\n"
      "d3=1.5 ;a comment needs white space (or the line start) before it\r\n"
      "   d4   =   [ 0.7 ,0.8 ]   ; spaces inside the interval\r\n"
      "r2 = 0.5\r\n"
      "[output]\n"
      "file = run#1.h5   # '#' inside a value is kept\n";
  const JobConfig c = parse(text);
  EXPECT_EQ(c.text, text);  // the whole text is kept, comments included
  expect_bounds(c.manipulator.d2, 1.0, 1.0);
  expect_bounds(c.manipulator.d3, 1.5, 1.5);
  expect_bounds(c.manipulator.d4, mpfr_enclosure("0.7").first, mpfr_enclosure("0.8").second);
  EXPECT_EQ(c.output, "run#1.h5");
}

TEST(JobConfig, SweepAxes) {
  const JobConfig c = parse(
      "[manipulator]\nd2 = 1\nd4 = 0.7\nr2 = 0.5\nd3 = 9\n"
      "[sweep]\nd3 = [0.5, 1.5] / 4\nr3 = [0, 0.7]/3\nrefine_depth = 2\n");
  ASSERT_TRUE(c.sweep.active());
  ASSERT_EQ(c.sweep.axes.size(), 2u);
  EXPECT_EQ(c.sweep.axes[0].parameter, 1);  // d3, in file order
  EXPECT_EQ(c.sweep.axes[0].cells, 4);
  expect_bounds(c.sweep.axes[0].range, 0.5, 1.5);
  EXPECT_EQ(c.sweep.axes[1].parameter, 4);  // r3
  EXPECT_EQ(c.sweep.axes[1].cells, 3);
  expect_bounds(c.sweep.axes[1].range, 0.0, mpfr_enclosure("0.7").second);
  EXPECT_EQ(c.sweep.refine_depth, 2);
  EXPECT_EQ(c.verify, 0);  // no verification unless asked
  // The sweep wins over [manipulator]: the manipulator box is the swept range.
  expect_bounds(c.manipulator.d3, 0.5, 1.5);
  expect_bounds(c.manipulator.r3, 0.0, mpfr_enclosure("0.7").second);
}

TEST(JobConfig, SweptParameterNeedNotBeInManipulator) {
  const JobConfig c = parse("[manipulator]\nd2 = 1\nd3 = 1\nd4 = 0.7\n[sweep]\nr2 = [0.1, 0.2] / 1\n");
  EXPECT_EQ(c.sweep.axes.size(), 1u);
  expect_bounds(c.manipulator.r2, mpfr_enclosure("0.1").first, mpfr_enclosure("0.2").second);
}

TEST(JobConfig, JointBoxOfWidthTwoPiToManyDigitsIsAccepted) {
  // The decimals are 2π apart less a hair; their enclosure is wider by ulps: accepted.
  const JobConfig c =
      parse(kManipulator + "[search]\ntheta2 = [-3.14159265358979323846, 3.14159265358979323846]\n");
  EXPECT_GT(hi(c.search.theta2), 3.14159265358979);
}

// ---- one test per kind of mistake

TEST(JobConfigError, UnknownSection) {
  expect_error(kManipulator + "[searh]\ncusps = no\n", 6, "[searh]", "unknown section");
}

TEST(JobConfigError, UnknownKey) {
  expect_error(kManipulator + "[search]\nprecision = 1e-3\n", 7, "precision", "unknown key in [search]");
}

TEST(JobConfigError, KeyInTheWrongSection) {
  expect_error(kManipulator + "[search]\nr3 = 0.5\n", 7, "r3", "belongs in [manipulator]");
}

TEST(JobConfigError, UpperCaseKey) {
  expect_error("[manipulator]\nD2 = 1\n", 2, "D2", "lower case");
}

TEST(JobConfigError, DuplicateKey) {
  expect_error(kManipulator + "d3 = 2\n", 6, "d3", "first set on line 3");
}

TEST(JobConfigError, DuplicateKeyInARepeatedSection) {
  expect_error(kManipulator + "[search]\ncusps = no\n[search]\ncusps = yes\n", 9, "cusps", "duplicate key");
}

TEST(JobConfigError, BadNumber) {
  expect_error("[manipulator]\nd2 = 1\nd3 = 1.5x\n", 3, "d3", "bad number '1.5x'");
}

TEST(JobConfigError, CommentMarkInsideAValueIsNotAComment) {
  // "1.5;x" is a mistake, not 1.5 followed by a comment: it must not pass silently.
  expect_error("[manipulator]\nd2 = 1.5;x\n", 2, "d2", "bad number '1.5;x'");
}

TEST(JobConfigError, BadNumberInsideInterval) {
  expect_error("[manipulator]\nd2 = [1, two]\n", 2, "d2", "bad number 'two'");
}

TEST(JobConfigError, NumberTooLarge) { expect_error("[manipulator]\nd2 = 1e999\n", 2, "d2", "bad number"); }

TEST(JobConfigError, EmptyInterval) { expect_error("[manipulator]\nd2 = 1\nd4 = [ ]\n", 3, "d4", "empty interval"); }

TEST(JobConfigError, ReversedInterval) {
  expect_error("[manipulator]\nd4 = [0.8, 0.7]\n", 2, "d4", "reversed interval");
}

TEST(JobConfigError, ReversedByLessThanAnUlp) {
  // Both decimals round into the same pair of doubles; the interval is still reversed.
  expect_error("[manipulator]\nd4 = [0.70000000000000001, 0.7]\n", 2, "d4", "reversed interval");
}

TEST(JobConfigError, MalformedInterval) {
  expect_error("[manipulator]\nd4 = [0.7, 0.8, 0.9]\n", 2, "d4", "expected an interval");
}

TEST(JobConfigError, MissingRequiredKey) {
  expect_error("# header\n[manipulator]\nd2 = 1\nd3 = 1.5\nd4 = 0.7\n", 2, "r2", "missing");
}

TEST(JobConfigError, MissingManipulatorSection) {
  expect_error("[search]\ncusps = no\n", 0, "d2", "missing");
}

TEST(JobConfigError, JointIntervalWiderThanTwoPi) {
  expect_error(kManipulator + "[search]\ntheta3 = [-3.1416, 3.1416]\n", 7, "theta3", "wider than 2*pi");
}

TEST(JobConfigError, JointMustBeAnInterval) {
  expect_error(kManipulator + "[search]\ntheta2 = 1\n", 7, "theta2", "expected an interval");
}

TEST(JobConfigError, ZeroPrecision) {
  expect_error(kManipulator + "[search]\ncusp_precision = 0\n", 7, "cusp_precision", "positive");
}

TEST(JobConfigError, NegativePrecision) {
  expect_error(kManipulator + "[search]\nnode_precision = -1e-9\n", 7, "node_precision", "positive");
}

TEST(JobConfigError, NonPositiveBandAndPeriods) {
  expect_error(kManipulator + "[search]\nband_width = 0\n", 7, "band_width", "positive");
  expect_error(kManipulator + "[search]\nsingular_set_precision = -1\n", 7, "singular_set_precision", "positive");
  expect_error(kManipulator + "[output]\nflush_seconds = 0\n", 7, "flush_seconds", "positive");
  expect_error(kManipulator + "[output]\ncheckpoint_seconds = -5\n", 7, "checkpoint_seconds", "positive");
}

TEST(JobConfigError, BadChoices) {
  expect_error(kManipulator + "[search]\nnewton = bisection\n", 7, "newton", "krawczyk");
  expect_error(kManipulator + "[search]\nnodes = true\n", 7, "nodes", "'yes' or 'no'");
}

TEST(JobConfigError, SweepWithoutCellCount) {
  expect_error(kManipulator + "[sweep]\nd3 = [1, 2]\n", 7, "d3", "expected '[lo, hi] / n'");
}

TEST(JobConfigError, SweepWithBadCellCounts) {
  for (const std::string n : {"0", "-2", "2.5", "x", ""})
    expect_error(kManipulator + "[sweep]\nd3 = [1, 2] / " + n + "\n", 7, "d3", "whole number >= 1");
}

TEST(JobConfigError, SweepWithReversedRange) {
  expect_error(kManipulator + "[sweep]\nd3 = [2, 1] / 2\n", 7, "d3", "reversed interval");
}

TEST(JobConfigError, SweepOfUnknownParameter) {
  expect_error(kManipulator + "[sweep]\nd5 = [1, 2] / 2\n", 7, "d5", "unknown key in [sweep]");
}

TEST(JobConfigError, NegativeRefineDepth) {
  expect_error(kManipulator + "[sweep]\nrefine_depth = -1\n", 7, "refine_depth", "at least 0");
}

TEST(JobConfig, SweepVerify) {
  EXPECT_EQ(parse(kManipulator + "[sweep]\nd3 = [1, 2] / 2\nverify = 3\n").verify, 3);
  EXPECT_EQ(parse(kManipulator + "[sweep]\nverify = 0\nd3 = [1, 2] / 2\n").verify, 0);
}

TEST(JobConfigError, BadVerify) {
  expect_error(kManipulator + "[sweep]\nverify = -1\n", 7, "verify", "at least 0");
  for (const std::string n : {"2.5", "x", "1e3", "3 designs"})
    expect_error(kManipulator + "[sweep]\nverify = " + n + "\n", 7, "verify", "expected a whole number");
  expect_error(kManipulator + "[search]\nverify = 2\n", 7, "verify", "it belongs in [sweep]");
}

TEST(JobConfig, ItemBudget) {
  EXPECT_EQ(parse(kManipulator).item_budget, 20000u);
  EXPECT_EQ(parse(kManipulator + "[search]\nitem_budget = 500\n").item_budget, 500u);
  EXPECT_EQ(parse(kManipulator + "[search]\nitem_budget = 0\n").item_budget, 0u);  // no budget
}

TEST(JobConfigError, BadItemBudget) {
  expect_error(kManipulator + "[search]\nitem_budget = -1\n", 7, "item_budget", "at least 0");
  for (const std::string n : {"2.5", "x", "1e3"})
    expect_error(kManipulator + "[search]\nitem_budget = " + n + "\n", 7, "item_budget", "expected a whole number");
  expect_error(kManipulator + "[sweep]\nitem_budget = 2\n", 7, "item_budget", "it belongs in [search]");
}

TEST(JobConfig, CellBudget) {
  EXPECT_EQ(parse(kManipulator).sweep.cell_budget, 0u);  // no budget
  EXPECT_EQ(parse(kManipulator + "[sweep]\ncell_budget = 150000\n").sweep.cell_budget, 150000u);
}

TEST(JobConfigError, BadCellBudget) {
  expect_error(kManipulator + "[sweep]\ncell_budget = -1\n", 7, "cell_budget", "at least 0");
  for (const std::string n : {"2.5", "x", "1e5"})
    expect_error(kManipulator + "[sweep]\ncell_budget = " + n + "\n", 7, "cell_budget", "expected a whole number");
  expect_error(kManipulator + "[search]\ncell_budget = 2\n", 7, "cell_budget", "it belongs in [sweep]");
}

TEST(JobConfig, LeafPrecision) {
  EXPECT_EQ(parse(kManipulator).sweep.leaf_precision, 0.0);  // the cusp precision at every depth
  EXPECT_EQ(parse(kManipulator + "[search]\ncusp_precision = 1e-3\n[sweep]\nleaf_precision = 2.5e-4\n").sweep.leaf_precision,
            2.5e-4);
}

TEST(JobConfigError, BadLeafPrecision) {
  expect_error(kManipulator + "[sweep]\nleaf_precision = 0\n", 7, "leaf_precision", "must be positive");
  expect_error(kManipulator + "[sweep]\nleaf_precision = x\n", 7, "leaf_precision", "bad number");
  // Coarser than the cusp precision (default 1e-4): the line of the key is named.
  expect_error(kManipulator + "[sweep]\nleaf_precision = 1e-3\n", 7, "leaf_precision", "coarser than search.cusp_precision");
  expect_error(kManipulator + "[search]\nleaf_precision = 1e-5\n", 7, "leaf_precision", "it belongs in [sweep]");
}

TEST(JobConfig, RetryPrecisionAndBudget) {
  const JobConfig plain = parse(kManipulator);
  EXPECT_EQ(plain.sweep.retry_precision, 0.0);  // no second search
  EXPECT_EQ(plain.sweep.retry_budget, 0u);
  const JobConfig c = parse(kManipulator + "[search]\ncusp_precision = 1e-3\n[sweep]\nwitnesses = 4\n"
                            "retry_precision = 2.5e-4\nretry_budget = 1000000\n");
  EXPECT_EQ(c.sweep.retry_precision, 2.5e-4);
  EXPECT_EQ(c.sweep.retry_budget, 1000000u);
}

TEST(JobConfigError, BadRetryPrecisionOrBudget) {
  const std::string w = kManipulator + "[sweep]\nwitnesses = 2\n";  // line 7: witnesses
  expect_error(w + "retry_precision = 0\n", 8, "retry_precision", "must be positive");
  expect_error(w + "retry_precision = x\n", 8, "retry_precision", "bad number");
  // Not finer than the first search of the leaves (cusp precision 1e-4 by default, or
  // leaf_precision): the second search would repeat it.
  expect_error(w + "retry_precision = 1e-3\n", 8, "retry_precision", "not finer than search.cusp_precision (0.0001)");
  expect_error(w + "retry_precision = 1e-4\n", 8, "retry_precision", "not finer than search.cusp_precision");
  expect_error(w + "leaf_precision = 5e-5\nretry_precision = 5e-5\n", 9, "retry_precision",
               "not finer than sweep.leaf_precision (5e-05)");
  // Witnesses decide which leaves are searched again: none, no second search to decide.
  expect_error(kManipulator + "[sweep]\nretry_precision = 1e-5\n", 7, "retry_precision", "needs witnesses >= 1");
  expect_error(kManipulator + "[search]\nretry_precision = 1e-5\n", 7, "retry_precision", "it belongs in [sweep]");
  expect_error(w + "retry_budget = -5\n", 8, "retry_budget", "at least 0");
  expect_error(w + "retry_budget = 1e6\n", 8, "retry_budget", "expected a whole number");
}

TEST(JobConfig, Floor) {
  EXPECT_EQ(parse(kManipulator).search.floor, 1e-12);
  EXPECT_EQ(parse(kManipulator + "[search]\nfloor = 1e-9\n").search.floor, 1e-9);
  EXPECT_EQ(parse(kManipulator + "[search]\nfloor = 1e-15\n").search.floor, 1e-15);
  // No finer than a precision: no attack below that precision.
  const thom::SearchSettings s = parse(kManipulator + "[search]\nfloor = 1e-3\n").search;
  EXPECT_EQ(s.floor_below(s.cusp_precision), s.cusp_precision);
  EXPECT_EQ(s.floor_below(s.node_precision), s.node_precision);
}

TEST(JobConfigError, BadFloor) {
  for (const std::string v : {"0", "-1e-12", "x", "[1e-12, 1e-11]"})
    expect_error(kManipulator + "[search]\nfloor = " + v + "\n", 7, "floor", "");
  expect_error(kManipulator + "[search]\nfloor = 1e-16\n", 7, "floor", "at least 1e-15");
  expect_error(kManipulator + "[search]\nfloor = 1e-400\n", 7, "floor", "");
  expect_error(kManipulator + "[output]\nfloor = 1e-12\n", 7, "floor", "it belongs in [search]");
}

TEST(JobConfigError, LineWithoutEquals) {
  expect_error("[manipulator]\nd2 1\n", 2, "d2 1", "expected 'key = value'");
}

TEST(JobConfigError, KeyBeforeAnySection) {
  expect_error("d2 = 1\n" + kManipulator, 1, "d2", "outside any [section]");
}

TEST(JobConfigError, MissingValue) { expect_error("[manipulator]\nd2 =   # nothing\n", 2, "d2", "missing value"); }

TEST(JobConfigError, MalformedSectionHeader) {
  expect_error("[manipulator\nd2 = 1\n", 1, "[manipulator", "malformed section header");
}

// ---- files

class JobConfigFile : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = std::filesystem::temp_directory_path() / ("thom_cfg_" + std::to_string(::getpid()));
    std::filesystem::create_directories(dir_);
  }
  void TearDown() override { std::filesystem::remove_all(dir_); }
  std::filesystem::path dir_;
};

TEST_F(JobConfigFile, LoadsTheWholeText) {
  const std::string file = (dir_ / "e.cfg").string();
  const std::string text = "# case e\n" + kManipulator + "[search]\nnodes = no\n";
  std::ofstream(file) << text;
  const JobConfig c = load_config(file);
  EXPECT_EQ(c.path, file);
  EXPECT_EQ(c.text, text);
  EXPECT_FALSE(c.search.search_nodes);
}

TEST_F(JobConfigFile, ErrorsNameTheFileAsGiven) {
  const std::string file = (dir_ / "bad.cfg").string();
  std::ofstream(file) << "[manipulator]\nd2 = 1\nd3 = oops\n";
  try {
    load_config(file);
    ADD_FAILURE();
  } catch (const ConfigError& e) {
    EXPECT_EQ(std::string(e.what()).rfind(file + ":3: key 'd3': ", 0), 0u) << e.what();
  }
}

TEST_F(JobConfigFile, UnreadableFile) {
  for (const std::string& file : {(dir_ / "absent.cfg").string(), dir_.string()}) {
    try {
      load_config(file);
      ADD_FAILURE() << file;
    } catch (const ConfigError& e) {
      EXPECT_EQ(e.file(), file);
      EXPECT_EQ(e.line(), 0);
      EXPECT_EQ(e.key(), "");
      EXPECT_EQ(std::string(e.what()).rfind(file + ":0: cannot read", 0), 0u) << e.what();
    }
  }
}

}  // namespace

// ---- issue 13: messages, non-regular files, values that run but mean nothing

namespace {

// One short printable line, whatever the input held.
void expect_clean_line(const std::string& msg) {
  EXPECT_EQ(msg.find('\n'), std::string::npos) << msg.substr(0, 200);
  for (const char c : msg) EXPECT_TRUE(c >= 32 && c < 127) << "byte " << int(static_cast<unsigned char>(c));
  EXPECT_LT(msg.size(), 700u) << msg.substr(0, 200);
}

std::string message_of(const std::string& text) {
  try {
    parse(text);
  } catch (const ConfigError& e) {
    expect_clean_line(e.what());
    return e.what();
  }
  ADD_FAILURE() << "accepted";
  return "";
}

}  // namespace

TEST(JobConfigMessage, NulBytesAreRefusedWithTheirLine) {
  // Before: printf stopped at the NUL ("FILE:3: key '").
  const std::string msg = message_of(std::string("[manipulator]\nd2 = 1\n\0\0\n", 24));
  EXPECT_EQ(msg.rfind(kFile + ":3: a NUL byte", 0), 0u) << msg;
}

TEST(JobConfigMessage, Utf16AndInvalidUtf8AreRefused) {
  EXPECT_NE(message_of("\xFF\xFE[\0m\0"s).find("UTF-16"), std::string::npos);
  EXPECT_NE(message_of(kManipulator + "# caf\xE9\n").find(":6: not UTF-8 text (byte \\xe9 at column 6)"),
            std::string::npos);
  EXPECT_NO_THROW(parse(kManipulator + "# caf\xC3\xA9, \xCE\xB8\n"));  // UTF-8 comments are fine
}

TEST(JobConfigMessage, EscapeBytesAreEscapedAndLongExcerptsCut) {
  const std::string esc = message_of("[manipulator]\nd2 = \x1b[31mred\x07\n");
  EXPECT_NE(esc.find("'\\x1b[31mred\\x07'"), std::string::npos) << esc;
  const std::string key(1'000'000, 'k');
  const std::string msg = message_of("[manipulator]\n" + key + " = 1\n");
  EXPECT_NE(msg.find("...(1000000 bytes)"), std::string::npos) << msg;
  const std::string value = message_of("[manipulator]\nd2 = " + std::string(1'000'000, '9') + "x\n");
  EXPECT_NE(value.find("...(1000001 bytes)"), std::string::npos) << value;
  const std::string line = message_of("[manipulator]\n" + std::string(100'000, '\x1b') + "\n");
  EXPECT_EQ(line.rfind(kFile + ":2: key '\\x1b\\x1b", 0), 0u) << line;
}

TEST(JobConfigValue, LengthsBetweenAxesArePositive) {
  expect_error("[manipulator]\nd2 = -0.5\nd3 = 1\nd4 = 1\nr2 = 0\n", 2, "d2", "beta2 -> pi - beta2");
  expect_error("[manipulator]\nd2 = 1\nd3 = [-1, 2]\nd4 = 1\nr2 = 0\n", 3, "d3", "must be > 0");
  expect_error("[manipulator]\nd2 = 1\nd3 = 1\nd4 = -0.7\nr2 = 0\n", 4, "d4", "|d4| and theta3 + pi");
  expect_error("[manipulator]\nd2 = 0\nd3 = 1\nd4 = 1\nr2 = 0\n", 2, "d2", "axes 1 and 2 intersect");
  expect_error("[manipulator]\nd2 = 1\nd3 = 0\nd4 = 1\nr2 = 0\n", 3, "d3", "axes 2 and 3 intersect");
  expect_error("[manipulator]\nd2 = 1\nd3 = 1\nd4 = [0, 1]\nr2 = 0\n", 4, "d4", "on joint axis 3");
  expect_error(kManipulator + "[sweep]\nd4 = [0, 1] / 4\n", 7, "d4", "on joint axis 3");
  // Offsets along the axes keep their sign.
  EXPECT_NO_THROW(parse("[manipulator]\nd2 = 1\nd3 = 1\nd4 = 1\nr2 = -0.5\nr3 = [-1, 1]\n"));
}

TEST(JobConfigValue, MagnitudesAndTinyNumbers) {
  expect_error("[manipulator]\nd2 = 1e-400\n", 2, "d2", "smallest normal double");
  expect_error("[manipulator]\nd2 = 1e-310\n", 2, "d2", "smallest normal double");
  expect_error("[manipulator]\nd2 = 1e300\n", 2, "d2", "[-1e6, 1e6]");
  expect_error(kManipulator + "beta3 = 7\n", 6, "beta3", "[-2*pi, 2*pi]");
  EXPECT_NO_THROW(parse(kManipulator + "r3 = 0\nbeta2 = -0\n"));
}

TEST(JobConfigValue, JointBoxInsidePiAndPrecisionsBelowIt) {
  expect_error(kManipulator + "[search]\ntheta2 = [-10, -9]\n", 7, "theta2", "not inside [-pi, pi]");
  expect_error(kManipulator + "[search]\ntheta3 = [1, 1]\n", 7, "theta3", "no width");
  expect_error(kManipulator + "[search]\ncusp_precision = 7\n", 7, "cusp_precision", "not smaller than the joint box");
  // The precision may come before the box that makes it too coarse: named where it is.
  expect_error(kManipulator + "[search]\nnode_precision = 0.5\ntheta3 = [0, 0.25]\n", 7, "node_precision",
               "node_precision 0.5 is not smaller than the joint box (0.25)");
  expect_error(kManipulator + "[search]\ntheta3 = [0, 1e-5]\n", 7, "theta3",
               "cusp_precision 0.0001 is not smaller than the joint box (1e-05)");
  expect_error(kManipulator + "[search]\nband_width = 6.5\n", 7, "band_width", "theta3 range");
  expect_error(kManipulator + "[search]\nsingular_set_precision = 7\n", 7, "singular_set_precision", "2*pi");
  // The whole torus, written to 20 digits, stays allowed.
  EXPECT_NO_THROW(parse(kManipulator + "[search]\ntheta2 = [-3.14159265358979324, 3.14159265358979324]\n"));
}

TEST(JobConfigValue, SomethingToSearch) {
  expect_error(kManipulator + "[search]\nnodes = no\ncusps = no\n", 8, "cusps", "nothing to search");
}

TEST(JobConfigValue, SweepLimits) {
  expect_error(kManipulator + "[sweep]\nd3 = [1, 2] / 2\nrefine_depth = 1000\n", 8, "refine_depth", "at most 20");
  expect_error(kManipulator + "[sweep]\nd3 = [1, 2] / 2\nverify = 5000\n", 8, "verify", "at most 1000");
  expect_error(kManipulator + "[sweep]\nd3 = [1, 2] / 100000\nd4 = [1, 2] / 100000\n", 8, "d4",
               "more than 2147483647");
  EXPECT_NO_THROW(parse(kManipulator + "[sweep]\nd3 = [1, 2] / 40000\nd4 = [1, 2] / 40000\nrefine_depth = 20\n"));
}

TEST_F(JobConfigFile, NonRegularFilesAreRefusedAtOnce) {
  const std::string fifo = (dir_ / "fifo.cfg").string();
  ASSERT_EQ(::mkfifo(fifo.c_str(), 0600), 0);
  for (const std::string& file : {fifo, std::string("/dev/zero")}) {
    try {
      load_config(file);  // before: blocked for ever on the FIFO
      ADD_FAILURE() << file;
    } catch (const ConfigError& e) {
      EXPECT_EQ(std::string(e.what()), file + ":0: cannot read: not a regular file (a FIFO or a device?)");
    }
  }
  const std::string big = (dir_ / "big.cfg").string();
  std::ofstream(big) << kManipulator << std::string(2'000'000, '#') << "\n";
  EXPECT_THROW(load_config(big), ConfigError);
}
