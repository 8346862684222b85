#pragma once
// Declared parameters of a scene: each scene declares its keys once (type, default, allowed
// range, meaning) and that one declaration validates scene files, fills defaults and feeds the
// published schema. Keys are dotted paths as written in a scene file ("fluid.viscosity").
#include <map>
#include <optional>
#include <string>
#include <variant>
#include <vector>

namespace fracsph::solver {

// File: a path to an input file (text; "" = none). A campaign resolves a relative path against
// the file that names it and puts the file's content into the job's identity.
enum class ParamType { Real, Integer, Boolean, Choice, File };

struct ParamDecl {
  std::string key;
  ParamType type = ParamType::Real;
  std::string doc;
  // Default for Real/Integer/Boolean (Boolean: 0 or 1); for Choice and File see default_choice.
  double default_number = 0.0;
  std::string default_choice;
  // Allowed closed range for Real and Integer.
  double min = 0.0;
  double max = 0.0;
  // Allowed values for Choice.
  std::vector<std::string> choices;
  bool required = false;

  static ParamDecl real(std::string key, double def, double lo, double hi, std::string doc);
  static ParamDecl integer(std::string key, double def, double lo, double hi, std::string doc);
  static ParamDecl boolean(std::string key, bool def, std::string doc);
  static ParamDecl choice(std::string key, std::string def, std::vector<std::string> allowed,
                          std::string doc);
  static ParamDecl file(std::string key, std::string doc);  // default "": none
  ParamDecl& mark_required();

  // "a number in [0.001, 1000]" / "one of zero, extrapolated" / "true or false"
  [[nodiscard]] std::string allowed() const;
};

using ParamValue = std::variant<double, bool, std::string>;

struct ParamError {
  std::string key;      // dotted key the error is about
  std::string message;  // says what is wrong and what is allowed
};

// A resolved, validated parameter set: every declared key has a value.
class Params {
 public:
  Params() = default;
  [[nodiscard]] double real(const std::string& key) const;
  [[nodiscard]] long long integer(const std::string& key) const;
  [[nodiscard]] bool boolean(const std::string& key) const;
  [[nodiscard]] const std::string& choice(const std::string& key) const;
  [[nodiscard]] const std::string& file(const std::string& key) const { return choice(key); }
  [[nodiscard]] bool has(const std::string& key) const { return values_.count(key) != 0; }
  [[nodiscard]] const std::map<std::string, ParamValue>& values() const { return values_; }
  void set(const std::string& key, ParamValue v) { values_[key] = std::move(v); }
  // Canonical text "key=value;..." with numbers printed round-trip exact (for hashes and
  // refusing a checkpoint that belongs to other parameters).
  [[nodiscard]] std::string canonical() const;

 private:
  std::map<std::string, ParamValue> values_;
};

// Checks the given values against the declarations: unknown keys, wrong types, out-of-range
// values and missing required keys are errors. Returns all errors; on success fills `out`
// with every declared key (given or default).
std::vector<ParamError> resolve_params(const std::vector<ParamDecl>& decls,
                                       const std::map<std::string, ParamValue>& given,
                                       Params& out);

const ParamDecl* find_decl(const std::vector<ParamDecl>& decls, const std::string& key);

std::string format_number(double v);  // shortest text that parses back to the same double

}  // namespace fracsph::solver
