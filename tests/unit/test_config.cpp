// The scene config (core/config), declared parameters (core/parameters) and the model registry
// (core/registry): every user-facing error names FILE:LINE and the key path, unknown keys and
// names come with the closest valid one.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <random>
#include <stdexcept>
#include <string>
#include <vector>

#include "core/config.hpp"
#include "core/errors.hpp"
#include "core/parameters.hpp"
#include "models/registries.hpp"
#include "core/registry.hpp"
#include "core/suggest.hpp"
#include "input_error.hpp"

using namespace poroheart;
namespace fs = std::filesystem;

namespace {

// A fresh directory per test under the system temp dir, removed afterwards.
class ConfigTest : public ::testing::Test {
 protected:
  void SetUp() override {
    std::random_device rd;
    const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
    dir_ = fs::temp_directory_path() /
           ("poroheart_config_" + std::string(info->name()) + "_" + std::to_string(rd()));
    fs::create_directories(dir_);
  }
  void TearDown() override {
    std::error_code ec;
    fs::remove_all(dir_, ec);
  }
  fs::path write(const std::string& name, const std::string& text) const {
    const fs::path p = dir_ / name;
    fs::create_directories(p.parent_path());
    std::ofstream(p) << text;
    return p;
  }
  fs::path dir_;
};

bool contains(const std::string& text, const std::string& part) { return text.find(part) != std::string::npos; }

#define EXPECT_CONTAINS(text, part) EXPECT_TRUE(contains(text, part)) << "message: " << (text) << "\nmissing: " << (part)

}  // namespace

// ---- Loading ---------------------------------------------------------------------------------

TEST_F(ConfigTest, LoadsNestedValues) {
  const fs::path f = write("scene.yaml",
                           "mesh:\n"
                           "  file: heart.msh\n"
                           "solver:\n"
                           "  tol: 1.0e-8\n"
                           "  max_it: 25\n"
                           "  line_search: yes\n"
                           "  gravity: [0, 0, -9.81]\n");
  const Config cfg = Config::load(f);
  const ConfigNode root = cfg.root();
  EXPECT_EQ(cfg.file(), f.string());
  EXPECT_EQ(root.child("mesh").string("file"), "heart.msh");
  const ConfigNode solver = root.child("solver");
  EXPECT_EQ(solver.path(), "solver");
  EXPECT_EQ(solver.child("tol").path(), "solver.tol");
  EXPECT_EQ(solver.child("tol").line(), 4);
  EXPECT_DOUBLE_EQ(solver.number("tol"), 1e-8);
  EXPECT_EQ(solver.integer("max_it", 3), 25);
  EXPECT_EQ(solver.integer("absent", 3), 3);
  EXPECT_TRUE(solver.flag("line_search", false));
  EXPECT_DOUBLE_EQ(solver.number("absent", 0.5), 0.5);
  const std::vector<double> g = solver.child("gravity").as_numbers(3);
  ASSERT_EQ(g.size(), 3u);
  EXPECT_DOUBLE_EQ(g[2], -9.81);
  EXPECT_NO_THROW(cfg.reject_unknown_keys());
}

TEST_F(ConfigTest, SyntaxErrorNamesFileAndLine) {
  // An unterminated flow map opened on line 3.
  const fs::path f = write("bad.yaml",
                           "mesh:\n"
                           "  file: heart.msh\n"
                           "solver: {tol: 1, max_it: 2\n"
                           "other: 3\n");
  const std::string msg = input_error([&] { Config::load(f); });
  EXPECT_CONTAINS(msg, f.string() + ":");
  EXPECT_CONTAINS(msg, "not valid YAML");
  // yaml-cpp notices the missing '}' where the next key starts.
  EXPECT_CONTAINS(msg, f.string() + ":4: not valid YAML");

  const fs::path g = write("bad2.yaml",
                           "a: 1\n"
                           "b: 2\n"
                           "c: 3\n"
                           "  d: 4\n");
  const std::string msg2 = input_error([&] { Config::load(g); });
  EXPECT_CONTAINS(msg2, g.string() + ":4: not valid YAML");
}

TEST_F(ConfigTest, DuplicateKeyIsAnError) {
  const fs::path f = write("dup.yaml",
                           "solver:\n"
                           "  tol: 1\n"
                           "  tol: 2\n");
  EXPECT_CONTAINS(input_error([&] { Config::load(f); }), f.string() + ":3: solver.tol: key 'tol' appears twice");
}

TEST_F(ConfigTest, MissingFileAndNonMapDocument) {
  EXPECT_CONTAINS(input_error([&] { Config::load(dir_ / "nope.yaml"); }), "nope.yaml: cannot open");
  const fs::path f = write("list.yaml", "- 1\n- 2\n");
  EXPECT_CONTAINS(input_error([&] { Config::load(f); }), "expected a YAML map");
}

TEST_F(ConfigTest, UnknownKeySuggestsTheClosestAndNamesTheLine) {
  const fs::path f = write("scene.yaml",
                           "mesh:\n"
                           "  file: heart.msh\n"
                           "  scael: 0.001\n"
                           "solver:\n"
                           "  tol: 1.0e-8\n");
  const Config cfg = Config::load(f);
  const ConfigNode root = cfg.root();
  const ConfigNode mesh = root.child("mesh");
  mesh.string("file");
  mesh.number("scale", 1.0);
  root.child("solver").number("tol");
  const std::string msg = input_error([&] { cfg.reject_unknown_keys(); });
  EXPECT_CONTAINS(msg, f.string() + ":3: mesh.scael: unknown key");
  EXPECT_CONTAINS(msg, "did you mean 'scale'?");
  EXPECT_CONTAINS(msg, "valid keys here: file, scale");
}

TEST_F(ConfigTest, UnknownTopLevelSectionAndNestedInLists) {
  const fs::path f = write("scene.yaml",
                           "mesh:\n"
                           "  file: heart.msh\n"
                           "materials:\n"
                           "  - region: lv\n"
                           "    density: 1\n"
                           "  - region: rv\n"
                           "    densty: 1\n"
                           "solvr:\n"
                           "  tol: 1\n");
  {
    const Config cfg = Config::load(f);
    const ConfigNode root = cfg.root();
    root.child("mesh").string("file");
    for (const auto& m : root.child("materials").items()) {
      m.string("region");
      m.number("density", 0.0);
    }
    root.has("solver");
    const std::string msg = input_error([&] { cfg.reject_unknown_keys(); });
    // Map keys are checked in document order: the list element comes first.
    EXPECT_CONTAINS(msg, f.string() + ":7: materials[1].densty: unknown key (did you mean 'density'?)");
  }
  {
    const Config cfg = Config::load(f);
    const ConfigNode root = cfg.root();
    root.child("mesh").string("file");
    root.child("materials").items();
    for (const auto& m : root.child("materials").items()) m.keys();
    root.has("solver");
    const std::string msg = input_error([&] { cfg.reject_unknown_keys(); });
    EXPECT_CONTAINS(msg, f.string() + ":8: solvr: unknown key (did you mean 'solver'?)");
  }
}

TEST_F(ConfigTest, MissingRequiredKeyNamesTheMapAndSuggests) {
  const fs::path f = write("scene.yaml", "solver:\n  tolerance: 1\n");
  const Config cfg = Config::load(f);
  const std::string msg = input_error([&] { cfg.root().child("solver").number("tol"); });
  EXPECT_CONTAINS(msg, f.string() + ":2: solver");
  EXPECT_CONTAINS(msg, "missing required key 'tol' (did you mean 'tolerance'?)");
}

// ---- Typed values ----------------------------------------------------------------------------

TEST_F(ConfigTest, WrongTypesAreRejectedWithKeyPath) {
  const fs::path f = write("scene.yaml",
                           "solver:\n"
                           "  tol: abc\n"
                           "  max_it: 2.5\n"
                           "  flag: maybe\n"
                           "  list: [1, x, 3]\n"
                           "  map: {a: 1}\n"
                           "  kind: newtn\n");
  const Config cfg = Config::load(f);
  const ConfigNode s = cfg.root().child("solver");
  std::string msg = input_error([&] { s.number("tol"); });
  EXPECT_CONTAINS(msg, f.string() + ":2: solver.tol: expected a number, got 'abc'");
  msg = input_error([&] { s.integer("max_it", 1); });
  EXPECT_CONTAINS(msg, ":3: solver.max_it: expected an integer");
  msg = input_error([&] { s.flag("flag", false); });
  EXPECT_CONTAINS(msg, ":4: solver.flag: expected true or false, got 'maybe'");
  msg = input_error([&] { s.child("list").as_numbers(); });
  EXPECT_CONTAINS(msg, "solver.list[1]: expected a number, got 'x'");
  msg = input_error([&] { s.child("list").as_numbers(2); });
  EXPECT_CONTAINS(msg, "solver.list: expected a list of 2 numbers, got 3");
  msg = input_error([&] { s.number("map"); });
  EXPECT_CONTAINS(msg, "solver.map: expected a number, got a map");
  msg = input_error([&] { s.choice("kind", "newton", {"newton", "picard"}); });
  EXPECT_CONTAINS(msg, ":7: solver.kind: unknown value 'newtn' (did you mean 'newton'?); expected one of: newton, picard");
}

TEST_F(ConfigTest, OutOfRangeNanAndInfAreRejected) {
  const fs::path f = write("scene.yaml",
                           "m:\n"
                           "  mu: -2\n"
                           "  nu: 0.5\n"
                           "  a: .nan\n"
                           "  b: .inf\n"
                           "  c: -.inf\n"
                           "  d: 1e999\n"
                           "  e: .NaN\n");
  const Config cfg = Config::load(f);
  const ConfigNode m = cfg.root().child("m");
  std::string msg = input_error([&] { m.number("mu", Range::positive()); });
  EXPECT_CONTAINS(msg, f.string() + ":2: m.mu: value -2 is out of range: expected > 0");
  msg = input_error([&] { m.number("nu", 0.3, Range{0.0, 0.5, false, true}); });
  EXPECT_CONTAINS(msg, ":3: m.nu: value 0.5 is out of range: expected in [0, 0.5)");
  EXPECT_DOUBLE_EQ(m.number("nu", Range::closed(0.0, 0.5)), 0.5);
  int line = 4;
  for (const char* key : {"a", "b", "c", "d", "e"}) {
    SCOPED_TRACE(key);
    msg = input_error([&] { m.number(key); });
    EXPECT_CONTAINS(msg, f.string() + ":" + std::to_string(line) + ": m." + key + ":");
    EXPECT_TRUE(contains(msg, "expected a finite number") || contains(msg, "expected a number")) << msg;
    ++line;
  }
  // NaN and inf fail the finiteness check itself (not only a range check).
  EXPECT_CONTAINS(input_error([&] { m.number("a"); }), "expected a finite number, got '.nan'");
  EXPECT_CONTAINS(input_error([&] { m.number("b"); }), "expected a finite number, got '.inf'");
}

TEST_F(ConfigTest, StringsAndFiles) {
  write("sub/mesh.msh", "dummy\n");
  const fs::path f = write("sub/scene.yaml",
                           "mesh:\n"
                           "  file: mesh.msh\n"
                           "  other: missing.msh\n"
                           "  empty: ''\n"
                           "  names: [a, b]\n");
  // Loaded through a relative path: files resolve against the config's directory, not the
  // process's working directory.
  struct Cwd {
    fs::path saved = fs::current_path();
    ~Cwd() { fs::current_path(saved); }
  } restore;
  fs::current_path(dir_);
  const Config cfg = Config::load("sub/scene.yaml");
  const fs::path p = cfg.root().child("mesh").existing_file("file");
  EXPECT_TRUE(fs::is_regular_file(p)) << p;
  EXPECT_TRUE(fs::equivalent(p, dir_ / "sub" / "mesh.msh")) << p;
  fs::current_path(restore.saved);
  const Config abs_cfg = Config::load(f);
  const fs::path q = abs_cfg.root().child("mesh").existing_file("file");
  EXPECT_TRUE(fs::equivalent(q, dir_ / "sub" / "mesh.msh")) << q;
  const std::string msg = input_error([&] { abs_cfg.root().child("mesh").existing_file("other"); });
  EXPECT_CONTAINS(msg, f.string() + ":3: mesh.other: file not found: ");
  EXPECT_CONTAINS(msg, (dir_ / "sub" / "missing.msh").string());
  EXPECT_CONTAINS(input_error([&] { abs_cfg.root().child("mesh").string("empty"); }), "mesh.empty: expected a text value");
  const auto names = abs_cfg.root().child("mesh").child("names").as_strings();
  EXPECT_EQ(names, (std::vector<std::string>{"a", "b"}));
}

// ---- Overrides -------------------------------------------------------------------------------

TEST_F(ConfigTest, OverrideSetsCreatesAndIsTyped) {
  const fs::path f = write("scene.yaml",
                           "solver:\n"
                           "  tol: 1.0e-8\n"
                           "materials:\n"
                           "  - region: lv\n"
                           "    x: 0\n"
                           "  - region: rv\n");
  Config cfg = Config::load(f);
  cfg.apply_override("solver.tol=3");            // replaces
  cfg.apply_override("a.b=3");                   // creates a and a.b
  cfg.apply_override("a.c=[1, 0, 0]");           // a list
  cfg.apply_override("a.name=heart");            // text
  cfg.apply_override("materials.0.x=1");         // a list element's key
  cfg.apply_override("materials.1.density=2.5"); // a new key in a list element
  const ConfigNode root = cfg.root();
  EXPECT_DOUBLE_EQ(root.child("solver").number("tol"), 3.0);
  const ConfigNode a = root.child("a");
  EXPECT_TRUE(a.is_map());
  EXPECT_DOUBLE_EQ(a.number("b"), 3.0);
  EXPECT_EQ(a.integer("b", 0), 3);
  EXPECT_EQ(a.child("c").as_numbers(3), (std::vector<double>{1, 0, 0}));
  EXPECT_EQ(a.string("name"), "heart");
  EXPECT_CONTAINS(input_error([&] { a.number("name"); }), "a.name (set on the command line): expected a number");
  // A value from the command line has no line in the file (line() is 0, the message has no
  // FILE:LINE but FILE: only).
  EXPECT_EQ(a.child("b").line(), 0);
  EXPECT_EQ(root.child("solver").child("tol").line(), 0);
  EXPECT_CONTAINS(input_error([&] { a.number("name"); }), f.string() + ": a.name (set on the command line)");
  EXPECT_EQ(root.child("materials").items()[0].child("region").line(), 4);  // untouched keys keep theirs
  EXPECT_EQ(root.child("solver").line(), 2);
  EXPECT_EQ(a.line(), 0);  // created by the override
  EXPECT_EQ(a.child("c").items()[1].line(), 0);
  const auto mats = root.child("materials").items();
  ASSERT_EQ(mats.size(), 2u);
  EXPECT_DOUBLE_EQ(mats[0].number("x"), 1.0);
  EXPECT_EQ(mats[0].string("region"), "lv");
  EXPECT_DOUBLE_EQ(mats[1].number("density"), 2.5);
  // Errors at an overridden value say so.
  const std::string msg = input_error([&] { mats[0].number("x", Range{2.0, 3.0}); });
  EXPECT_CONTAINS(msg, "materials[0].x (set on the command line): value 1 is out of range");
}

TEST_F(ConfigTest, UnknownKeyFromTheCommandLineHasNoFileLine) {
  const fs::path f = write("scene.yaml", "solver:\n  tol: 1\n");
  Config cfg = Config::load(f);
  cfg.apply_override("solver.tole=2");
  cfg.apply_override("extra={tol: 1}");
  cfg.root().child("solver").number("tol");
  const std::string msg = input_error([&] { cfg.reject_unknown_keys(); });
  // "FILE: key ...", no line: the key is not in the file.
  EXPECT_CONTAINS(msg, f.string() + ": solver.tole");
  EXPECT_CONTAINS(msg, "unknown key (did you mean 'tol'?)");
  EXPECT_FALSE(contains(msg, f.string() + ":1:")) << msg;
  cfg.root().child("solver").number("tole");
  const std::string msg2 = input_error([&] { cfg.reject_unknown_keys(); });
  EXPECT_CONTAINS(msg2, f.string() + ": extra");
  EXPECT_CONTAINS(msg2, "unknown key");
  EXPECT_FALSE(contains(msg2, f.string() + ":1:")) << msg2;
  cfg.root().child("extra").keys();
  cfg.apply_override("extra.inner={x: 1}");
  cfg.root().child("extra").child("inner").has("y");
  const std::string msg3 = input_error([&] { cfg.reject_unknown_keys(); });
  EXPECT_CONTAINS(msg3, f.string() + ": extra.inner.x");
  EXPECT_CONTAINS(msg3, "unknown key (did you mean 'y'?)");
  EXPECT_FALSE(contains(msg3, f.string() + ":1:")) << msg3;
}

TEST_F(ConfigTest, OverrideErrors) {
  const fs::path f = write("scene.yaml", "solver:\n  tol: 1\nmaterials:\n  - x: 0\n");
  Config cfg = Config::load(f);
  EXPECT_CONTAINS(input_error([&] { cfg.apply_override("solver.tol"); }), "expected KEY.PATH=VALUE");
  EXPECT_CONTAINS(input_error([&] { cfg.apply_override("=3"); }), "expected KEY.PATH=VALUE");
  EXPECT_CONTAINS(input_error([&] { cfg.apply_override("solver.tol=[1, 2"); }), "not valid YAML");
  EXPECT_CONTAINS(input_error([&] { cfg.apply_override("materials.3.x=1"); }), "'3' is not an index of a list here");
  EXPECT_CONTAINS(input_error([&] { cfg.apply_override("solver.tol.x=1"); }), "is not below a map");
  EXPECT_CONTAINS(input_error([&] { cfg.apply_override("materials.1=1"); }), "index 1 is past the end of the list");
  // The failed overrides changed nothing.
  EXPECT_DOUBLE_EQ(cfg.root().child("solver").number("tol"), 1.0);
}

// ---- Range -----------------------------------------------------------------------------------

TEST(Range, DescribeAndContains) {
  const double inf = std::numeric_limits<double>::infinity();
  EXPECT_EQ(Range::positive().describe(), "> 0");
  EXPECT_EQ(Range::non_negative().describe(), ">= 0");
  EXPECT_EQ(Range::closed(0.0, 1.0).describe(), "in [0, 1]");
  EXPECT_EQ((Range{0.0, 1.0, true, false}).describe(), "in (0, 1]");
  EXPECT_EQ((Range{-1.5, 2.5, false, true}).describe(), "in [-1.5, 2.5)");
  EXPECT_EQ((Range{-inf, 5.0, false, true}).describe(), "< 5");
  EXPECT_EQ((Range{-inf, 5.0, false, false}).describe(), "<= 5");
  EXPECT_EQ(Range{}.describe(), "finite");
  EXPECT_EQ(Range::closed(1e-6, 1e6).describe(), "in [1e-06, 1e+06]");

  EXPECT_FALSE(Range::positive().contains(0.0));
  EXPECT_TRUE(Range::positive().contains(1e-300));
  EXPECT_TRUE(Range::non_negative().contains(0.0));
  EXPECT_FALSE(Range::non_negative().contains(-1e-300));
  EXPECT_TRUE(Range::closed(0.0, 1.0).contains(1.0));
  EXPECT_FALSE((Range{0.0, 1.0, false, true}).contains(1.0));
  EXPECT_FALSE(Range::closed(0.0, 1.0).contains(std::nan("")));
  EXPECT_FALSE(Range{}.contains(std::nan("")));
}

// ---- Suggestions -----------------------------------------------------------------------------

TEST(Suggest, EditDistanceAndClosestMatch) {
  EXPECT_EQ(edit_distance("kitten", "sitting"), 3);
  EXPECT_EQ(edit_distance("", "abc"), 3);
  EXPECT_EQ(edit_distance("Solver", "solver"), 0);  // case-insensitive
  EXPECT_EQ(closest_match("solvr", {"mesh", "solver", "output"}), "solver");
  EXPECT_EQ(closest_match("zzzzzz", {"mesh", "solver"}), "");
  EXPECT_EQ(did_you_mean("mesj", {"mesh"}), " (did you mean 'mesh'?)");
  EXPECT_EQ(did_you_mean("qqqq", {"mesh"}), "");
  EXPECT_EQ(join({"a", "b", "c"}), "a, b, c");
}

// ---- Registry and parameters -----------------------------------------------------------------

namespace {

struct Dummy {
  virtual ~Dummy() = default;
  virtual double value() const = 0;
};
struct DummyA : Dummy {
  explicit DummyA(const Params& p) : k(p["k"]), m(p["m"]) {}
  double value() const override { return k + 10 * m; }
  double k, m;
};

const std::vector<ParamSpec> kDummyParams = {
    {"k", "kPa", 2.0, Range::positive(), "stiffness"},
    {"m", "-", 0.5, Range::closed(0.0, 1.0), "fraction"},
};

}  // namespace

TEST(Registry, UnknownNameListsKnownOnesAndSuggests) {
  Registries reg;
  register_builtin(reg);
  const auto names = reg.tissue.names();
  ASSERT_FALSE(names.empty());
  const std::string msg = input_error([&] { reg.tissue.find("guccione_isochorc"); });
  EXPECT_CONTAINS(msg, "unknown tissue model 'guccione_isochorc'");
  EXPECT_CONTAINS(msg, "(did you mean 'guccione_isochoric'?)");
  EXPECT_CONTAINS(msg, "known tissue models: " + join(names));
  EXPECT_CONTAINS(input_error([&] { reg.tissue.create_default("neohooke"); }), "did you mean 'neo_hooke'?");
  EXPECT_FALSE(contains(input_error([&] { reg.tissue.find("qqqqqqqqqqqqq"); }), "did you mean"));
  EXPECT_TRUE(reg.tissue.contains("neo_hooke"));
  EXPECT_FALSE(reg.tissue.contains("neohooke"));
}

TEST(Registry, DuplicateRegistrationThrowsLogicError) {
  Registry<Dummy> r("dummy");
  r.add<DummyA>("a", "doc", kDummyParams);
  EXPECT_THROW(r.add<DummyA>("a", "again", {}), std::logic_error);
  EXPECT_EQ(r.names(), std::vector<std::string>{"a"});
  EXPECT_EQ(r.find("a").doc, "doc");  // the first registration stays

  Registries reg;
  register_builtin(reg);
  EXPECT_THROW(register_builtin(reg), std::logic_error);
}

TEST_F(ConfigTest, ReadParamsDefaultsAndRanges) {
  const fs::path f = write("scene.yaml",
                           "parts:\n"
                           "  - type: a\n"
                           "    k: 5\n"
                           "  - type: a\n"
                           "    m: 1.5\n"
                           "  - type: b\n"
                           "  - type: a\n"
                           "    kk: 1\n");
  Registry<Dummy> r("dummy");
  r.add<DummyA>("a", "doc", kDummyParams);
  const Config cfg = Config::load(f);
  const auto parts = cfg.root().child("parts").items();
  ASSERT_EQ(parts.size(), 4u);

  const Params p = read_params(parts[0], kDummyParams);
  EXPECT_DOUBLE_EQ(p["k"], 5.0);
  EXPECT_DOUBLE_EQ(p["m"], 0.5);  // default
  EXPECT_THROW(p["nope"], std::out_of_range);
  EXPECT_DOUBLE_EQ(r.create(parts[0])->value(), 5.0 + 10 * 0.5);

  const std::string msg = input_error([&] { r.create(parts[1]); });
  EXPECT_CONTAINS(msg, f.string() + ":5: parts[1].m: value 1.5 is out of range: expected in [0, 1]");

  const std::string unknown = input_error([&] { r.create(parts[2]); });
  EXPECT_CONTAINS(unknown, f.string() + ":6: parts[2].type:");
  EXPECT_CONTAINS(unknown, "unknown dummy model 'b'");
  EXPECT_CONTAINS(unknown, "known dummy models: a");

  // A misspelled parameter is left unread and reported after the scene is built.
  r.create(parts[3]);
  const std::string typo = input_error([&] { cfg.reject_unknown_keys(); });
  EXPECT_CONTAINS(typo, f.string() + ":8: parts[3].kk: unknown key (did you mean 'k'?)");

  // Required parameters have no default.
  std::vector<ParamSpec> required = kDummyParams;
  required[0].required = true;
  EXPECT_CONTAINS(input_error([&] { read_params(parts[1], required); }), "missing required key 'k'");
  const Params d = default_params(kDummyParams);
  EXPECT_DOUBLE_EQ(d["k"], 2.0);
  EXPECT_DOUBLE_EQ(d["m"], 0.5);
}

TEST_F(ConfigTest, TissueModelFromConfig) {
  const fs::path f = write("scene.yaml",
                           "parts:\n"
                           "  - type: neo_hooke\n"
                           "    mu: 4\n"
                           "  - type: neo_hooke\n"
                           "    mu: -1\n"
                           "  - type: guccione\n"
                           "    bf: .nan\n");
  Registries reg;
  register_builtin(reg);
  const Config cfg = Config::load(f);
  const auto parts = cfg.root().child("parts").items();
  const auto m = reg.tissue.create(parts[0]);
  ASSERT_TRUE(m);
  // mu = 4, lambda = 1 (default): uniaxial S11 = mu (1 - 1/l^2) + lambda ln J / l^2.
  TissuePoint pt;
  pt.F = Mat3::Identity();
  pt.F(0, 0) = 1.2;
  TissueResponse r;
  m->evaluate(pt, r);
  EXPECT_NEAR(r.S(0, 0), 4.0 * (1.0 - 1.0 / 1.44) + std::log(1.2) / 1.44, 1e-12);
  EXPECT_CONTAINS(input_error([&] { reg.tissue.create(parts[1]); }),
                  f.string() + ":5: parts[1].mu: value -1 is out of range: expected > 0");
  EXPECT_CONTAINS(input_error([&] { reg.tissue.create(parts[2]); }),
                  f.string() + ":7: parts[2].bf: expected a finite number");
}
