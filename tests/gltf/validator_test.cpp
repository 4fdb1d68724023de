// The Khronos glTF-Validator's test inputs (validator/base/data/**/X.gltf), each
// judged against the validator's own verdict beside it (X.gltf.report.json):
// - no error in the report: the file loads (and satisfies the scene invariants),
//   except asset/min_version_valid.gltf: valid, but it needs glTF 2.1, and facet
//   refuses a minVersion above 2.0;
// - an error that makes the data unsafe to read (the data-safety set below): the
//   file is refused, and the message names one of the report's error pointers;
// - any other error: either outcome, but no crash and, when refused, a message.
#include <gtest/gtest.h>

#include <cstdio>
#include <fstream>
#include <nlohmann/json.hpp>
#include <set>

#include "runtime/assets/gltf/gltf_loader.h"
#include "tests/gltf/corpus_files.h"
#include "tests/gltf/scene_checks.h"

namespace facet {
namespace {

using test::corpus_dir;

const std::set<std::string>& data_safety_codes() {
  static const std::set<std::string> codes = {
      "UNRESOLVED_REFERENCE",
      "ACCESSOR_TOO_LONG",
      "BUFFER_VIEW_TOO_LONG",
      "ACCESSOR_INDEX_OOB",
      "ACCESSOR_JOINTS_INDEX_OOB",
      "ACCESSOR_SPARSE_COUNT_OUT_OF_RANGE",
      "ACCESSOR_SPARSE_INDEX_OOB",
      "ACCESSOR_INDEX_PRIMITIVE_RESTART",
      "MESH_PRIMITIVE_UNEQUAL_ACCESSOR_COUNT",
      "INVALID_IBM_ACCESSOR_COUNT",
      "ACCESSOR_INVALID_FLOAT",
      "BUFFER_VIEW_INVALID_BYTE_STRIDE",
      "VALUE_NOT_IN_RANGE",
      "MESH_PRIMITIVE_MORPH_TARGET_INVALID_ATTRIBUTE_COUNT",
  };
  return codes;
}

const std::string validator_data = "validator/base/data/";

struct Verdict {
  std::vector<std::string> error_pointers;  // of every error (severity 0) that has one
  std::vector<std::string> safety_errors;   // codes of the errors in the data-safety set
  std::size_t errors = 0;
};

Verdict read_verdict(const std::string& gltf_path) {
  std::ifstream in(gltf_path + ".report.json");
  const nlohmann::json report = nlohmann::json::parse(in);
  Verdict v;
  for (const nlohmann::json& m : report["issues"]["messages"]) {
    if (m["severity"].get<int>() != 0) continue;
    ++v.errors;
    if (m.contains("pointer")) v.error_pointers.push_back(m["pointer"].get<std::string>());
    const std::string code = m["code"].get<std::string>();
    if (data_safety_codes().count(code) != 0) v.safety_errors.push_back(code);
  }
  return v;
}

enum class Expect { load, refuse_naming_pointer, refuse_unsupported, refuse_not_json, either };

// The rule above for one file; `why` says which part of it applies.
Expect expectation(const std::string& relative, const Verdict& v, std::string& why) {
  if (relative == validator_data + "asset/min_version_valid.gltf") {
    why = "minVersion 2.1 is above the 2.0 facet reads";
    return Expect::refuse_unsupported;
  }
  if (relative == validator_data + "camera/infinite_znear.gltf") {
    // 1e309 is past a double: the JSON parser refuses the number itself.
    why = "znear 1e309 does not parse as a JSON number";
    return Expect::refuse_not_json;
  }
  if (v.errors == 0) {
    why = "the validator reports no error";
    return Expect::load;
  }
  if (!v.safety_errors.empty()) {
    why = "the validator reports " + v.safety_errors[0];
    return Expect::refuse_naming_pointer;
  }
  why = "the validator's errors do not make the data unsafe";
  return Expect::either;
}

class ValidatorFile : public ::testing::TestWithParam<std::string> {};

TEST_P(ValidatorFile, FollowsTheValidatorsVerdict) {
  if (GetParam() == test::kCorpusMissing) GTEST_SKIP() << "glTF corpus not found at " << corpus_dir();
  const std::string path = corpus_dir() + "/" + GetParam();
  const Verdict verdict = read_verdict(path);
  std::string why;
  const Expect expect = expectation(GetParam(), verdict, why);
  SCOPED_TRACE(why);
  Result<LoadedScene> loaded = load_gltf(path);
  if (loaded.ok()) {
    EXPECT_TRUE(expect == Expect::load || expect == Expect::either) << "loaded, but should have been refused";
    test::expect_scene_invariants(*loaded);
    return;
  }
  const std::string& message = loaded.error().message;
  EXPECT_NE(expect, Expect::load) << "refused: " << message;
  EXPECT_FALSE(message.empty());
  EXPECT_NE(message.find(path), std::string::npos) << "the message names the file: " << message;
  switch (expect) {
    case Expect::refuse_unsupported:
      EXPECT_EQ(loaded.code(), ErrorCode::unsupported) << message;
      EXPECT_NE(message.find("minVersion"), std::string::npos) << message;
      break;
    case Expect::refuse_not_json:
      EXPECT_EQ(loaded.code(), ErrorCode::bad_format) << message;
      EXPECT_NE(message.find("not valid JSON"), std::string::npos) << message;
      break;
    case Expect::refuse_naming_pointer: {
      EXPECT_EQ(loaded.code(), ErrorCode::bad_format) << message;
      bool named = false;
      for (const std::string& pointer : verdict.error_pointers)
        named = named || message.find(pointer) != std::string::npos;
      EXPECT_TRUE(named) << "the message names none of the report's error pointers: " << message;
      break;
    }
    default: break;
  }
}

std::vector<std::string> validator_files() {
  std::vector<std::string> out;
  for (const std::string& file : test::corpus_files({validator_data}, {".gltf"}))
    if (file == test::kCorpusMissing || std::ifstream(corpus_dir() + "/" + file + ".report.json").good())
      out.push_back(file);
  return out;
}

INSTANTIATE_TEST_SUITE_P(Validator, ValidatorFile, ::testing::ValuesIn(validator_files()),
                         [](const ::testing::TestParamInfo<std::string>& info) {
                           return test::test_name_for(
                               info.param.substr(info.param.rfind(validator_data, 0) == 0 ? validator_data.size() : 0));
                         });

// ctest runs each file's case on its own, so the totals come from one more pass.
TEST(ValidatorSummary, LoadedAndRefusedCounts) {
  if (!test::corpus_available()) GTEST_SKIP() << "glTF corpus not found at " << corpus_dir();
  int loaded = 0, refused = 0, refused_unsafe = 0, unsafe = 0, clean = 0;
  for (const std::string& file : validator_files()) {
    const std::string path = corpus_dir() + "/" + file;
    const Verdict verdict = read_verdict(path);
    clean += verdict.errors == 0 ? 1 : 0;
    unsafe += verdict.safety_errors.empty() ? 0 : 1;
    if (load_gltf(path).ok()) {
      ++loaded;
    } else {
      ++refused;
      refused_unsafe += verdict.safety_errors.empty() ? 0 : 1;
    }
  }
  std::printf(
      "validator corpus: %d files, %d loaded, %d refused (%d without errors, %d with data-safety errors, "
      "%d of those refused)\n",
      loaded + refused, loaded, refused, clean, unsafe, refused_unsafe);
  EXPECT_EQ(refused_unsafe, unsafe);
  EXPECT_GT(loaded + refused, 0);
}

}  // namespace
}  // namespace facet
