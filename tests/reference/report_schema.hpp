// A validator for the subset of JSON Schema (2020-12) that reference/check-report.schema.json
// uses: type, const, enum, required, properties, additionalProperties, items, minimum, oneOf and
// $ref to "#/$defs/NAME". A keyword it does not know fails the validation, so the schema cannot
// grow past what is checked here. Debian 12 has no python3-jsonschema installed by default.
#pragma once
#include <gtest/gtest.h>

#include <fstream>
#include <nlohmann/json.hpp>
#include <set>
#include <string>
#include <vector>

namespace nhmd::test {

class ReportSchema {
 public:
  explicit ReportSchema(nlohmann::json schema) : root_(std::move(schema)) {}
  /// The repository's schema of `nhmd check --json`.
  static const ReportSchema& check_report() {
    static const ReportSchema s(
        nlohmann::json::parse(std::ifstream(std::string(NHMD_SOURCE_DIR) + "/reference/check-report.schema.json")));
    return s;
  }
  /// Every place where `doc` breaks the schema ("/oracles/0/tallies/x: expected integer"); empty: valid.
  [[nodiscard]] std::vector<std::string> errors(const nlohmann::json& doc) const {
    std::vector<std::string> out;
    check(root_, doc, "", out);
    return out;
  }

 private:
  static bool has_type(const nlohmann::json& v, const std::string& t) {
    if (t == "object") return v.is_object();
    if (t == "array") return v.is_array();
    if (t == "string") return v.is_string();
    if (t == "integer") return v.is_number_integer();
    if (t == "number") return v.is_number();
    if (t == "boolean") return v.is_boolean();
    if (t == "null") return v.is_null();
    return false;
  }
  void check(const nlohmann::json& s, const nlohmann::json& v, const std::string& at, std::vector<std::string>& out) const {
    static const std::set<std::string> known = {"$schema", "$id",  "title", "description", "$defs", "type",  "const",
                                                "enum",    "required", "properties", "additionalProperties",
                                                "items",   "minimum", "oneOf", "$ref"};
    for (const auto& [k, _] : s.items())
      if (!known.count(k)) out.push_back(at + ": schema keyword '" + k + "' is not supported by the validator");
    if (s.contains("$ref")) {
      const std::string ref = s["$ref"];
      const std::string prefix = "#/$defs/";
      if (ref.rfind(prefix, 0) != 0 || !root_["$defs"].contains(ref.substr(prefix.size()))) {
        out.push_back(at + ": unresolved $ref " + ref);
        return;
      }
      check(root_["$defs"][ref.substr(prefix.size())], v, at, out);
    }
    if (s.contains("type")) {
      bool ok = false;
      if (s["type"].is_string()) ok = has_type(v, s["type"]);
      else
        for (const auto& t : s["type"]) ok = ok || has_type(v, t);
      if (!ok) {
        out.push_back(at + ": expected " + s["type"].dump() + ", found " + v.dump());
        return;
      }
    }
    if (s.contains("const") && v != s["const"]) out.push_back(at + ": expected " + s["const"].dump() + ", found " + v.dump());
    if (s.contains("enum")) {
      bool ok = false;
      for (const auto& e : s["enum"]) ok = ok || e == v;
      if (!ok) out.push_back(at + ": " + v.dump() + " is not one of " + s["enum"].dump());
    }
    if (s.contains("minimum") && v.is_number() && v.get<double>() < s["minimum"].get<double>())
      out.push_back(at + ": " + v.dump() + " is below " + s["minimum"].dump());
    if (s.contains("oneOf")) {
      int matches = 0;
      for (const auto& alt : s["oneOf"]) {
        std::vector<std::string> e;
        check(alt, v, at, e);
        matches += e.empty() ? 1 : 0;
      }
      if (matches != 1) out.push_back(at + ": " + v.dump() + " matches " + std::to_string(matches) + " of oneOf");
    }
    if (v.is_object()) {
      if (s.contains("required"))
        for (const auto& k : s["required"])
          if (!v.contains(k.get<std::string>())) out.push_back(at + ": missing '" + k.get<std::string>() + "'");
      for (const auto& [k, x] : v.items()) {
        if (s.contains("properties") && s["properties"].contains(k)) {
          check(s["properties"][k], x, at + "/" + k, out);
        } else if (s.contains("additionalProperties")) {
          const auto& ap = s["additionalProperties"];
          if (ap.is_boolean()) {
            if (!ap.get<bool>()) out.push_back(at + ": unexpected '" + k + "'");
          } else {
            check(ap, x, at + "/" + k, out);
          }
        }
      }
    }
    if (v.is_array() && s.contains("items"))
      for (std::size_t i = 0; i < v.size(); ++i) check(s["items"], v[i], at + "/" + std::to_string(i), out);
  }
  nlohmann::json root_;
};

/// EXPECTs that `report` validates against reference/check-report.schema.json, naming each error.
inline void expect_valid_check_report(const nlohmann::json& report, const std::string& where = "") {
  const auto e = ReportSchema::check_report().errors(report);
  std::string all;
  for (const auto& x : e) all += "  " + x + "\n";
  EXPECT_TRUE(e.empty()) << where << ": the report breaks reference/check-report.schema.json:\n" << all;
}

}  // namespace nhmd::test
