// Scene files: loading YAML/JSON into a Document, and validating it into a solver::SceneSpec.
// The corpus of bad files lives in tests/data/bad_scenes/, one problem per file.
#include <gtest/gtest.h>

#include <unistd.h>

#include <algorithm>
#include <cctype>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <random>
#include <string>
#include <vector>

#include "campaign/document.hpp"
#include "campaign/scene_file.hpp"

#ifndef FRACSPH_TEST_DATA_DIR
#define FRACSPH_TEST_DATA_DIR "tests/data"
#endif

namespace fs = std::filesystem;
using fracsph::campaign::Document;
using fracsph::campaign::InputError;
using fracsph::campaign::json_pointer_of_key;
using fracsph::campaign::load_document;
using fracsph::campaign::load_scene_file;
using fracsph::campaign::scene_spec_from_document;
using fracsph::solver::ParamValue;
using fracsph::solver::SceneSpec;

namespace {

std::string bad_scene(const std::string& name) {
  return std::string(FRACSPH_TEST_DATA_DIR) + "/bad_scenes/" + name;
}

// A private scratch directory for files a test generates (valid files, oversized files,
// mutations), removed afterwards.
class ScratchDir {
 public:
  ScratchDir() {
    static int counter = 0;
    dir_ = fs::temp_directory_path() /
           ("fracsph_test_scene_file_" + std::to_string(::getpid()) + "_" + std::to_string(counter++));
    fs::create_directories(dir_);
  }
  ~ScratchDir() {
    std::error_code ec;
    fs::remove_all(dir_, ec);
  }
  ScratchDir(const ScratchDir&) = delete;
  ScratchDir& operator=(const ScratchDir&) = delete;

  std::string write(const std::string& name, const std::string& content) const {
    const fs::path p = dir_ / name;
    std::ofstream(p, std::ios::binary) << content;
    return p.string();
  }
  [[nodiscard]] std::string path() const { return dir_.string(); }

 private:
  fs::path dir_;
};

// The problems an InputError reports, or a test failure if none is thrown.
std::vector<std::string> messages_of_load(const std::string& path) {
  try {
    load_scene_file(path);
  } catch (const InputError& e) {
    return e.messages();
  }
  ADD_FAILURE() << path << " was accepted";
  return {};
}

std::string joined(const std::vector<std::string>& lines) {
  std::string s;
  for (const auto& l : lines) s += l + "\n";
  return s;
}

const char* const kValidYaml = R"(# a small zero-gravity droplet
scene: zero_gravity_droplet
droplet_radius_h: 6
threads: 2
fluid:
  s_ff: 0.05
  viscosity: 0.01
stop:
  end_time: 0.5
)";

const char* const kValidJson = R"({
  "scene": "zero_gravity_droplet",
  "droplet_radius_h": 6,
  "threads": 2,
  "fluid": {"s_ff": 0.05, "viscosity": 0.01},
  "stop": {"end_time": 0.5}
})";

const std::map<std::string, ParamValue> kValidValues = {
    {"droplet_radius_h", 6.0}, {"threads", 2.0},        {"fluid.s_ff", 0.05},
    {"fluid.viscosity", 0.01}, {"stop.end_time", 0.5},
};

}  // namespace

// ---------------------------------------------------------------------------------------------
// Valid files

TEST(SceneFile, YamlAndJsonGiveTheSameSpec) {
  ScratchDir dir;
  const SceneSpec from_yaml = load_scene_file(dir.write("scene.yaml", kValidYaml));
  const SceneSpec from_json = load_scene_file(dir.write("scene.json", kValidJson));
  EXPECT_EQ(from_yaml.scene, "zero_gravity_droplet");
  EXPECT_EQ(from_json.scene, "zero_gravity_droplet");
  EXPECT_EQ(from_yaml.values, from_json.values);
  // Only what the file gives: defaults stay with the solver.
  EXPECT_EQ(from_yaml.values, kValidValues);
}

TEST(SceneFile, YmlExtensionIsYaml) {
  ScratchDir dir;
  const std::string path = dir.write("scene.yml", kValidYaml);
  EXPECT_TRUE(load_document(path).is_yaml);
  EXPECT_EQ(load_scene_file(path).values, kValidValues);
}

TEST(SceneFile, DottedKeysEqualNestedMappings) {
  ScratchDir dir;
  const SceneSpec spec = load_scene_file(dir.write("dotted.yaml", R"(scene: zero_gravity_droplet
droplet_radius_h: 6
threads: 2
fluid.s_ff: 0.05
fluid.viscosity: 0.01
stop: {end_time: 0.5}
)"));
  EXPECT_EQ(spec.values, kValidValues);
}

TEST(SceneFile, IgnoredTopLevelKeysAreSkipped) {
  ScratchDir dir;
  const std::string path = dir.write("study.yaml", std::string(kValidYaml) + R"(study: {name: sweep}
grid:
  - {droplet_radius_h: [4, 6, 8]}
)");
  const Document doc = load_document(path);
  const SceneSpec spec = scene_spec_from_document(doc, {"study", "grid"});
  EXPECT_EQ(spec.values, kValidValues);

  // Without the ignore list, the same keys are errors of the scene file.
  try {
    scene_spec_from_document(doc);
    ADD_FAILURE() << "study keys were accepted as scene keys";
  } catch (const InputError& e) {
    const std::string all = e.what();
    EXPECT_NE(all.find("study.name"), std::string::npos) << all;
    EXPECT_NE(all.find("key 'grid'"), std::string::npos) << all;
    EXPECT_NE(all.find("expected a single value"), std::string::npos) << all;
  }
}

TEST(SceneFile, ValidatesADocumentBuiltInMemory) {
  Document doc;
  doc.path = "inline.json";
  doc.root = {{"scene", "zero_gravity_droplet"}, {"fluid", {{"viscosity", -1}}}};
  try {
    scene_spec_from_document(doc);
    ADD_FAILURE() << "negative viscosity accepted";
  } catch (const InputError& e) {
    ASSERT_EQ(e.messages().size(), 1u);
    EXPECT_EQ(e.messages()[0].rfind("inline.json at JSON Pointer /fluid/viscosity: key 'fluid.viscosity': ", 0), 0u)
        << e.messages()[0];
  }
  doc.root = {{"scene", "zero_gravity_droplet"}, {"threads", 3}};
  const SceneSpec spec = scene_spec_from_document(doc);
  EXPECT_EQ(spec.values, (std::map<std::string, ParamValue>{{"threads", 3.0}}));
}

// ---------------------------------------------------------------------------------------------
// YAML scalar typing

TEST(InputDocument, YamlScalarTyping) {
  ScratchDir dir;
  const Document doc = load_document(dir.write("types.yaml", R"(t1: true
t2: True
t3: TRUE
f1: false
f2: False
f3: FALSE
n1: null
n2: ~
n3:
d1: 1
d2: -2.5e3
d3: .5
d4: +7
d5: 6.
inf1: .inf
inf2: -.Inf
not_a_number: .nan
big: 1e999
tiny: -1e-999
s1: "true"
s2: '12'
s3: yes
s4: 0x10
s5: 1_000
s6: !!str 3
s7: hello world
s8: ""
)"));
  const auto& r = doc.root;
  for (const char* k : {"t1", "t2", "t3"}) EXPECT_EQ(r.at(k), true) << k;
  for (const char* k : {"f1", "f2", "f3"}) EXPECT_EQ(r.at(k), false) << k;
  for (const char* k : {"n1", "n2", "n3"}) EXPECT_TRUE(r.at(k).is_null()) << k;
  EXPECT_EQ(r.at("d1").get<double>(), 1.0);
  EXPECT_EQ(r.at("d2").get<double>(), -2500.0);
  EXPECT_EQ(r.at("d3").get<double>(), 0.5);
  EXPECT_EQ(r.at("d4").get<double>(), 7.0);
  EXPECT_EQ(r.at("d5").get<double>(), 6.0);
  EXPECT_EQ(r.at("inf1").get<double>(), INFINITY);
  EXPECT_EQ(r.at("inf2").get<double>(), -INFINITY);
  EXPECT_TRUE(std::isnan(r.at("not_a_number").get<double>()));
  EXPECT_EQ(r.at("big").get<double>(), INFINITY);
  EXPECT_EQ(r.at("tiny").get<double>(), 0.0);
  EXPECT_EQ(r.at("s1"), "true");
  EXPECT_EQ(r.at("s2"), "12");
  EXPECT_EQ(r.at("s3"), "yes");
  EXPECT_EQ(r.at("s4"), "0x10");
  EXPECT_EQ(r.at("s5"), "1_000");
  EXPECT_EQ(r.at("s6"), "3");
  EXPECT_EQ(r.at("s7"), "hello world");
  EXPECT_EQ(r.at("s8"), "");
}

TEST(InputDocument, YamlSequencesAndMaps) {
  ScratchDir dir;
  const Document doc = load_document(dir.write("tree.yaml", "a: [1, x, {b: true}]\nc: {d: {e: 2}}\n"));
  EXPECT_EQ(doc.root, nlohmann::json::parse(R"({"a": [1.0, "x", {"b": true}], "c": {"d": {"e": 2.0}}})"));
}

// ---------------------------------------------------------------------------------------------
// Locations

TEST(InputDocument, YamlLinesOfEveryNode) {
  ScratchDir dir;
  const std::string path = dir.write("lines.yaml", kValidYaml);
  const Document doc = load_document(path);
  EXPECT_EQ(doc.line_of.at(""), 2);  // the comment line holds no node
  EXPECT_EQ(doc.line_of.at("/scene"), 2);
  EXPECT_EQ(doc.line_of.at("/fluid"), 5);
  EXPECT_EQ(doc.line_of.at("/fluid/viscosity"), 7);
  EXPECT_EQ(doc.line_of.at("/stop/end_time"), 9);
  EXPECT_EQ(doc.where("/fluid/s_ff"), path + ":6");
  // Not in the file: the nearest ancestor that is.
  EXPECT_EQ(doc.where("/fluid/surface_tension"), path + ":5");
  EXPECT_EQ(doc.where("/output/every"), path + ":2");
  EXPECT_EQ(doc.line("/stop"), 8);
}

TEST(InputDocument, WhereFormats) {
  Document yaml;
  yaml.path = "a.yaml";
  yaml.is_yaml = true;
  yaml.line_of = {{"/fluid", 3}, {"/fluid/s_ff", 4}};
  EXPECT_EQ(yaml.where("/fluid/s_ff"), "a.yaml:4");
  EXPECT_EQ(yaml.where("/fluid/x/y"), "a.yaml:3");
  EXPECT_EQ(yaml.where("/other"), "a.yaml");  // no line known at all: the file
  EXPECT_EQ(yaml.where("not-a-pointer"), "a.yaml");

  Document json;
  json.path = "a.json";
  json.is_yaml = false;
  EXPECT_EQ(json.where(""), "a.json");
  EXPECT_EQ(json.where("/a/b"), "a.json at JSON Pointer /a/b");
  EXPECT_EQ(json.line("/a/b"), 0);
}

TEST(SceneFile, DottedKeyToJsonPointer) {
  EXPECT_EQ(json_pointer_of_key("fluid.s_ff"), "/fluid/s_ff");
  EXPECT_EQ(json_pointer_of_key("threads"), "/threads");
  EXPECT_EQ(json_pointer_of_key("a/b.c~d"), "/a~1b/c~0d");  // RFC 6901 escapes
}

TEST(InputErrorType, JoinsMessagesOnePerLine) {
  const InputError e(std::vector<std::string>{"a.yaml:1: first.", "a.yaml:2: second."});
  EXPECT_EQ(e.messages().size(), 2u);
  EXPECT_STREQ(e.what(), "a.yaml:1: first.\na.yaml:2: second.");
}

// ---------------------------------------------------------------------------------------------
// The corpus of bad files

namespace {

struct BadFile {
  std::string file;
  std::vector<std::string> expected;  // substrings of the error
};

// gtest prints the parameter of a failing case: show the file name, not the bytes.
void PrintTo(const BadFile& b, std::ostream* os) { *os << b.file; }

class BadScene : public ::testing::TestWithParam<BadFile> {};

}  // namespace

TEST_P(BadScene, IsRejectedWithLocationAndKey) {
  const BadFile& bad = GetParam();
  const std::string path = bad_scene(bad.file);
  ASSERT_TRUE(fs::exists(path)) << path;
  const std::vector<std::string> messages = messages_of_load(path);
  ASSERT_FALSE(messages.empty());
  const std::string all = joined(messages);
  for (const auto& s : bad.expected) EXPECT_NE(all.find(s), std::string::npos) << "'" << s << "' not in:\n" << all;
  // Every message is a sentence that starts with the location in the file.
  for (const auto& m : messages) {
    EXPECT_EQ(m.rfind(path, 0), 0u) << m;
    EXPECT_TRUE(m.back() == '.' || m.back() == '?') << m;
  }
}

namespace {

const BadFile kBadFiles[] = {
    // Not a scene file at all
    {"empty.yaml", {"empty.yaml", "empty"}},
    {"comments_only.yaml", {"comments_only.yaml", "empty"}},
    {"binary.yaml", {"binary.yaml:1", "not a text file", "NUL"}},
    {"latin1.yaml", {"latin1.yaml:2", "not a text file", "UTF-8"}},
    {"top_level_list.yaml", {"top_level_list.yaml:1", "top level must be a mapping", "a list"}},
    {"top_level_scalar.yaml", {"top_level_scalar.yaml:1", "top level must be a mapping"}},
    {"top_level_list.json", {"top_level_list.json", "top level must be a mapping", "a list"}},
    // yaml-cpp's LoadAll would loop forever on these
    {"only_comma.yaml", {"only_comma.yaml:1", "top level must be a mapping", "nothing"}},
    {"stray_comma.yaml", {"stray_comma.yaml:2", "invalid YAML"}},
    {"two_documents.yaml", {"two_documents.yaml", "more than one YAML document"}},
    // Syntax
    {"malformed.json", {"malformed.json:6", "invalid JSON", "byte 93", "line 6", "unexpected end of input"}},
    {"bad_indentation.yaml", {"bad_indentation.yaml:4", "invalid YAML"}},
    {"unclosed_quote.yaml", {"unclosed_quote.yaml:3", "fluid.s_ff"}},
    {"list_key.yaml", {"list_key.yaml:2", "a key must be a plain name"}},
    {"custom_tag.yaml", {"custom_tag.yaml:2", "'!metres'", "not supported"}},
    {"merge_key.yaml", {"merge_key.yaml:5", "merge keys"}},
    // Hostile structure
    {"alias_bomb.yaml", {"alias_bomb.yaml:", "100000 values", "aliases"}},
    {"recursive_alias.yaml", {"recursive_alias.yaml:", "deeper than 64", "aliases"}},
    {"deep_nesting.yaml", {"deep_nesting.yaml:67", "deeper than 64", "aliases"}},
    {"deep_nesting.json", {"deep_nesting.json at JSON Pointer /x/0/0", "deeper than 64"}},
    // Keys
    {"duplicate_key.yaml", {"duplicate_key.yaml:4", "duplicate key 'threads'", "line 2"}},
    {"duplicate_key.json", {"duplicate_key.json at JSON Pointer /threads", "duplicate key 'threads'"}},
    {"given_twice.yaml", {"given_twice.yaml:2", "'fluid.s_ff'", "given twice", "given_twice.yaml:4"}},
    {"unknown_key.yaml", {"unknown_key.yaml:5", "'fluid.viscosty'", "unknown key", "did you mean 'fluid.viscosity'?"}},
    {"missing_scene.yaml", {"missing_scene.yaml:1", "missing required key 'scene'", "zero_gravity_droplet"}},
    {"unknown_scene.yaml", {"unknown_scene.yaml:2", "'scene'", "unknown scene 'zero_gravity_droplett'", "known scenes", "zero_gravity_droplet"}},
    {"scene_not_text.yaml", {"scene_not_text.yaml:1", "'scene'", "expected the name of a scene"}},
    // Values
    {"wrong_type.yaml", {"wrong_type.yaml:3", "'droplet_radius_h'", "the text 'big'"}},
    {"wrong_type.json", {"wrong_type.json at JSON Pointer /fluid/viscosity", "'fluid.viscosity'", "the text 'thick'"}},
    {"quoted_number.yaml", {"quoted_number.yaml:2", "'droplet_radius_h'", "the text '6'"}},
    {"nan.yaml", {"nan.yaml:2", "'droplet_radius_h'", "nan"}},
    {"infinite_end_time.yaml", {"infinite_end_time.yaml:3", "'stop.end_time'", "inf"}},
    {"negative_viscosity.yaml", {"negative_viscosity.yaml:4", "'fluid.viscosity'", "-0.001"}},
    {"absurd_radius.yaml", {"absurd_radius.yaml:2", "'droplet_radius_h'", "1e+09"}},
    {"fractional_threads.yaml", {"fractional_threads.yaml:2", "'threads'", "2.5"}},
    {"nested_list.yaml", {"nested_list.yaml:3", "'fluid.s_ff'", "expected a single value", "a list"}},
    {"null_value.yaml", {"null_value.yaml:2", "'threads'", "expected a single value", "null"}},
    {"several_errors.yaml", {"several_errors.yaml:2", "several_errors.yaml:3", "several_errors.yaml:5", "several_errors.yaml:7"}},
};

}  // namespace

namespace {

std::string case_name(const ::testing::TestParamInfo<BadFile>& info) {
  std::string name;
  for (char c : info.param.file) name += std::isalnum(static_cast<unsigned char>(c)) ? c : '_';
  return name;
}

}  // namespace

INSTANTIATE_TEST_SUITE_P(Corpus, BadScene, ::testing::ValuesIn(kBadFiles), case_name);

TEST(BadSceneCorpus, EveryFileIsInTheTable) {
  // A file added to the corpus without an expectation would silently test nothing.
  for (const auto& entry : fs::directory_iterator(std::string(FRACSPH_TEST_DATA_DIR) + "/bad_scenes")) {
    const std::string name = entry.path().filename().string();
    const bool listed = std::any_of(std::begin(kBadFiles), std::end(kBadFiles),
                                    [&](const BadFile& b) { return b.file == name; });
    EXPECT_TRUE(listed) << name << " is not in kBadFiles";
  }
}

TEST(BadSceneCorpus, AllErrorsOfAFileAreReportedInFileOrder) {
  const std::string path = bad_scene("several_errors.yaml");
  const std::vector<std::string> m = messages_of_load(path);
  ASSERT_EQ(m.size(), 4u) << joined(m);
  EXPECT_EQ(m[0].rfind(path + ":2: key 'droplet_radius_h': ", 0), 0u) << m[0];
  EXPECT_EQ(m[1].rfind(path + ":3: key 'threads': ", 0), 0u) << m[1];
  EXPECT_EQ(m[2].rfind(path + ":5: key 'fluid.viscosity': ", 0), 0u) << m[2];
  EXPECT_EQ(m[3].rfind(path + ":7: key 'stop.end_tme': ", 0), 0u) << m[3];
}

// ---------------------------------------------------------------------------------------------
// Files that are not there or too big

TEST(InputDocument, MissingFileAndDirectory) {
  const std::string missing = bad_scene("no_such_file.yaml");
  const auto m = messages_of_load(missing);
  ASSERT_EQ(m.size(), 1u);
  EXPECT_EQ(m[0], missing + ": no such file.");

  const std::string dir = std::string(FRACSPH_TEST_DATA_DIR) + "/bad_scenes";
  const auto d = messages_of_load(dir);
  ASSERT_EQ(d.size(), 1u);
  EXPECT_NE(d[0].find("is a directory"), std::string::npos) << d[0];
}

TEST(InputDocument, SizeLimit) {
  ScratchDir dir;
  const std::string head = "scene: zero_gravity_droplet\n";
  std::string at_limit = head;
  while (at_limit.size() < fracsph::campaign::kMaxInputBytes) at_limit += "# padding padding padding\n";
  at_limit.resize(fracsph::campaign::kMaxInputBytes - 1);
  at_limit += '\n';
  ASSERT_EQ(at_limit.size(), fracsph::campaign::kMaxInputBytes);
  EXPECT_EQ(load_scene_file(dir.write("at_limit.yaml", at_limit)).scene, "zero_gravity_droplet");

  const std::string big = dir.write("too_big.yaml", at_limit + "\n");
  const auto m = messages_of_load(big);
  ASSERT_EQ(m.size(), 1u);
  EXPECT_EQ(m[0], big + ": is larger than the limit of 4 MiB for an input file.");
}

// ---------------------------------------------------------------------------------------------
// Robustness: damaged files fail with InputError and nothing else

TEST(InputDocument, DamagedFilesOnlyEverThrowInputError) {
  ScratchDir dir;
  std::mt19937 rng(12345);  // fixed: a failure must reproduce
  const std::vector<std::pair<std::string, std::string>> seeds = {
      {"seed.yaml", kValidYaml},
      {"seed.json", kValidJson},
      {"anchors.yaml", "scene: zero_gravity_droplet\nfluid: &f {s_ff: 0.05}\nstop: {end_time: [*f, *f]}\n"},
  };
  int accepted = 0, rejected = 0;
  const auto try_load = [&](const std::string& name, const std::string& text) {
    const std::string path = dir.write(name, text);
    try {
      load_scene_file(path);
      ++accepted;
    } catch (const InputError& e) {
      EXPECT_GT(e.messages().size(), 0u);
      EXPECT_NE(std::string(e.what()).find(path), std::string::npos) << e.what();
      ++rejected;
    }
    // Anything else escapes and fails the test.
  };
  const std::string specials = "{}[]:,&*!|>'\"#%@`-?\n\t \x01\xff\xc3";
  for (const auto& [name, text] : seeds) {
    for (std::size_t n = 0; n <= text.size(); ++n) try_load(name, text.substr(0, n));  // truncations
    for (int i = 0; i < 300; ++i) {
      std::string t = text;
      const int edits = 1 + static_cast<int>(rng() % 4);
      for (int k = 0; k < edits; ++k) {
        const std::size_t pos = rng() % t.size();
        switch (rng() % 3) {
          case 0: t[pos] = specials[rng() % specials.size()]; break;
          case 1: t.insert(pos, 1, specials[rng() % specials.size()]); break;
          default: t.erase(pos, 1 + rng() % 8); break;
        }
        if (t.empty()) t = "x";
      }
      try_load(name, t);
    }
  }
  EXPECT_GT(accepted, 0);
  EXPECT_GT(rejected, 0);
}
