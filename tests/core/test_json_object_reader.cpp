// The JSON object reader of core's public API (json_object_reader.h): each refusal is one std::invalid_argument
// "field "<path>": expected <what>, got <value>", with the full path of nested objects and array items; the values
// the readers of outside files rely on (the largest seed, null for "none") are read exactly.
#include "infosearch/core/json_object_reader.h"

#include <QtTest>

#include <cstdint>
#include <limits>
#include <stdexcept>
#include <string>

using infosearch::core::JsonObjectReader;
using infosearch::core::NumberRule;
using nlohmann::json;

namespace {

// The message `read` throws, or "read" if it throws nothing.
template <class F>
std::string refusal(F&& read) {
  try {
    read();
  } catch (const std::invalid_argument& e) {
    return e.what();
  }
  return "read";
}

}  // namespace

class TestJsonObjectReader : public QObject {
  Q_OBJECT

private slots:
  void refusalsNameFieldExpectationAndValue() {
    const json doc = json::parse(R"({"trials": "ten", "cov": -1, "seed": 1.5, "runs": [{"id": 7}], "name": ""})");
    QCOMPARE(refusal([&] { JsonObjectReader(doc, "").requiredUnsigned("trials", 0); }),
             std::string(R"(field "trials": expected an integer >= 0, got "ten")"));
    QCOMPARE(refusal([&] { JsonObjectReader(doc, "").requiredUnsigned("missing", 1); }),
             std::string(R"(field "missing": expected an integer >= 1, got nothing (the field is missing))"));
    QCOMPARE(refusal([&] { JsonObjectReader(doc, "").requiredUnsigned("seed", 0); }),
             std::string(R"(field "seed": expected an integer >= 0, got 1.5)"));
    QCOMPARE(refusal([&] { JsonObjectReader(doc, "").requiredNumber("cov", NumberRule::NonNegative); }),
             std::string(R"(field "cov": expected a number >= 0, got -1)"));
    QCOMPARE(refusal([&] { JsonObjectReader(doc, "").requiredString("name", false); }),
             std::string(R"(field "name": expected a non-empty string, got "")"));
    QCOMPARE(refusal([&] { JsonObjectReader(doc, "").nullableString("cov", true); }),
             std::string(R"(field "cov": expected a string or null, got -1)"));
    QCOMPARE(refusal([&] { JsonObjectReader(doc["runs"][0], "runs[0]").requiredString("id", true); }),
             std::string(R"(field "runs[0].id": expected a string, got 7)"));
    QCOMPARE(refusal([&] { JsonObjectReader(doc["runs"], "runs"); }),
             std::string(R"(field "runs": expected a JSON object, got [{"id":7}])"));
    QCOMPARE(refusal([&] { JsonObjectReader(json::array(), ""); }),
             std::string("document: expected a JSON object, got []"));
    QCOMPARE(refusal([&] {
               JsonObjectReader reader(doc, "");
               reader.requiredNumber("cov", NumberRule::Finite);
               reader.rejectUnknownKeys();
             }),
             std::string(R"(field "name": unknown field (misspelt, or from a newer version?))"));
  }

  void readsTheValuesOutsideFilesHold() {
    const json doc = json::parse(R"({"seed": 18446744073709551615, "whole": 5.0, "preset": null, "table": "t.jsonl",
                                     "learner": {"kernel": {"lengthscale_sq": 0.25}}})");
    JsonObjectReader reader(doc, "");
    QCOMPARE(reader.requiredUnsigned("seed", 0), std::numeric_limits<std::uint64_t>::max());
    QCOMPARE(reader.requiredUnsigned("whole", 1), std::uint64_t(5));
    QVERIFY(!reader.nullableString("preset", true).has_value());
    QVERIFY(!reader.nullableString("absent", true).has_value());
    QCOMPARE(reader.nullableString("table", false).value(), std::string("t.jsonl"));
    QCOMPARE(reader.unsignedInteger("absent", 0, 42), std::uint64_t(42));
    JsonObjectReader learner = reader.object("learner");
    JsonObjectReader kernel = learner.object("kernel");
    QCOMPARE(kernel.requiredNumber("lengthscale_sq", NumberRule::Positive), 0.25);
    QCOMPARE(
        refusal([&] { kernel.requiredNumber("noise", NumberRule::Positive); }),
        std::string(R"(field "learner.kernel.noise": expected a positive number, got nothing (the field is missing))"));
    reader.rejectUnknownKeys();  // every key was read
  }

  void refusesDocumentsNestedTooDeep() {
    const std::string deep = std::string(100, '[') + std::string(100, ']');
    QCOMPARE(refusal([&] { infosearch::core::parseJsonDocument(deep); }),
             "nested deeper than " + std::to_string(infosearch::core::kMaxJsonDepth) + " levels");
    QVERIFY(refusal([&] { infosearch::core::parseJsonDocument("{\"a\": }"); }).starts_with("parse error at line 1"));
  }
};

QTEST_APPLESS_MAIN(TestJsonObjectReader)
#include "test_json_object_reader.moc"
