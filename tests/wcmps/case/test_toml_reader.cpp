// TableReader on its own: each typed read accepts what it should and refuses the rest
// with "file:line:column: key 'prefix.key': reason"; finish() refuses keys never read;
// applyOverride writes dotted keys in TOML syntax.
#include "wcmps/case/toml_reader.hpp"

#include <gtest/gtest.h>

#include <string>

using namespace wcmps;

namespace {

toml::table parse(std::string_view text) { return toml::parse(text, std::string_view("case.toml")); }

// The message of the CaseError that `read` throws ("" when it throws none).
template <class F>
std::string failure(F read) {
  try {
    read();
  } catch (const CaseError& e) {
    return e.what();
  }
  return "";
}

}  // namespace

TEST(TomlReader, NumbersWithinTheirRanges) {
  const toml::table t = parse("a = 2.5\nb = 3\nc = -1.0\nd = 0.5\n");
  TableReader r(t, "case.toml", "eos");
  EXPECT_EQ(r.number("a"), 2.5);
  EXPECT_EQ(r.positive("b"), 3.0) << "an integer is a number";
  EXPECT_EQ(r.number("c"), -1.0);
  EXPECT_EQ(r.openInterval("d", 0.0, 1.0), 0.5);
  EXPECT_EQ(r.positive("absent", 7.0), 7.0) << "a fallback makes the key optional";
  EXPECT_FALSE(r.optionalPositive("also_absent").has_value());
  r.finish();
}

TEST(TomlReader, RefusalsNameFileKeyAndLine) {
  const toml::table t = parse("x = 1.0\nneg = -2.0\nbig = 1.5\ntext = \"no\"\nn = 11\n");
  TableReader r(t, "case.toml", "mps");
  EXPECT_NE(failure([&] { (void)r.positive("neg"); }).find("case.toml:2:"), std::string::npos);
  EXPECT_NE(failure([&] { (void)r.positive("neg"); }).find("key 'mps.neg'"), std::string::npos);
  EXPECT_NE(failure([&] { (void)r.openInterval("big", 0.0, 1.0); }).find("case.toml:3:"), std::string::npos);
  EXPECT_NE(failure([&] { (void)r.number("text"); }).find("key 'mps.text'"), std::string::npos);
  EXPECT_NE(failure([&] { (void)r.integer("n", 1, 10); }).find("case.toml:5:"), std::string::npos);
  EXPECT_NE(failure([&] { (void)r.number("missing"); }).find("mps.missing"), std::string::npos)
      << "a required key that is absent is named";
}

TEST(TomlReader, FinishRefusesKeysNeverRead) {
  const toml::table t = parse("spacing = 0.01\nspacnig = 0.02\n");
  TableReader r(t, "case.toml", "particles");
  (void)r.positive("spacing");
  const std::string why = failure([&] { r.finish(); });
  EXPECT_NE(why.find("particles.spacnig"), std::string::npos) << why;
  EXPECT_NE(why.find("case.toml:2:"), std::string::npos) << why;
}

TEST(TomlReader, ChoicesVectorsAndIntegers) {
  const toml::table t = parse("kind = \"wendland\"\np = [1.0, 2]\nlist = [[0.0, 0.0], [1.0, 0.0]]\nk = 3\nflag = true\n");
  TableReader r(t, "case.toml", "");
  EXPECT_EQ(r.string("kind", std::nullopt, {"mps", "wendland"}), "wendland");
  EXPECT_EQ(r.vec2("p"), Vec2(1.0, 2.0));
  EXPECT_EQ(r.vec2List("list", 2).size(), 2u);
  EXPECT_EQ(r.integer("k", 0, 5), 3);
  EXPECT_TRUE(r.boolean("flag"));
  r.finish();
  TableReader again(t, "case.toml", "");
  EXPECT_NE(failure([&] { (void)again.string("kind", std::nullopt, {"mps"}); }).find("kind"), std::string::npos);
  EXPECT_NE(failure([&] { (void)again.vec2List("list", 3); }).find("list"), std::string::npos);
}

TEST(TomlReader, OverridesWriteDottedKeys) {
  toml::table t = parse("[particles]\nspacing = 0.01\n");
  applyOverride(t, "particles.spacing=0.02");
  applyOverride(t, "mps.scheme=\"generalized\"");
  EXPECT_EQ(t["particles"]["spacing"].value<double>(), 0.02);
  EXPECT_EQ(t["mps"]["scheme"].value<std::string>(), "generalized") << "tables are made on the way";
  EXPECT_THROW(applyOverride(t, "no_equals_sign"), CaseError);
  EXPECT_THROW(applyOverride(t, "particles.spacing=[unclosed"), CaseError);
}
