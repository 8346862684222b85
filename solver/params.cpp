#include "solver/params.hpp"

#include <charconv>
#include <cmath>
#include <stdexcept>

namespace fracsph::solver {

ParamDecl ParamDecl::real(std::string key, double def, double lo, double hi, std::string doc) {
  ParamDecl d;
  d.key = std::move(key);
  d.type = ParamType::Real;
  d.default_number = def;
  d.min = lo;
  d.max = hi;
  d.doc = std::move(doc);
  return d;
}

ParamDecl ParamDecl::integer(std::string key, double def, double lo, double hi, std::string doc) {
  ParamDecl d = real(std::move(key), def, lo, hi, std::move(doc));
  d.type = ParamType::Integer;
  return d;
}

ParamDecl ParamDecl::boolean(std::string key, bool def, std::string doc) {
  ParamDecl d;
  d.key = std::move(key);
  d.type = ParamType::Boolean;
  d.default_number = def ? 1.0 : 0.0;
  d.doc = std::move(doc);
  return d;
}

ParamDecl ParamDecl::choice(std::string key, std::string def, std::vector<std::string> allowed,
                            std::string doc) {
  ParamDecl d;
  d.key = std::move(key);
  d.type = ParamType::Choice;
  d.default_choice = std::move(def);
  d.choices = std::move(allowed);
  d.doc = std::move(doc);
  return d;
}

ParamDecl ParamDecl::file(std::string key, std::string doc) {
  ParamDecl d;
  d.key = std::move(key);
  d.type = ParamType::File;
  d.doc = std::move(doc);
  return d;
}

ParamDecl& ParamDecl::mark_required() {
  required = true;
  return *this;
}

std::string format_number(double v) {
  char buf[64];
  auto res = std::to_chars(buf, buf + sizeof buf, v);
  return std::string(buf, res.ptr);
}

std::string ParamDecl::allowed() const {
  switch (type) {
    case ParamType::Real:
      return "a number in [" + format_number(min) + ", " + format_number(max) + "]";
    case ParamType::Integer:
      return "a whole number in [" + format_number(min) + ", " + format_number(max) + "]";
    case ParamType::Boolean:
      return "true or false";
    case ParamType::File:
      return "a file path (text)";
    case ParamType::Choice: {
      std::string s = "one of ";
      for (std::size_t i = 0; i < choices.size(); ++i) s += (i ? ", " : "") + choices[i];
      return s;
    }
  }
  return {};
}

const ParamDecl* find_decl(const std::vector<ParamDecl>& decls, const std::string& key) {
  for (const auto& d : decls)
    if (d.key == key) return &d;
  return nullptr;
}

namespace {
std::string describe(const ParamValue& v) {
  if (std::holds_alternative<double>(v)) return "the number " + format_number(std::get<double>(v));
  if (std::holds_alternative<bool>(v)) return std::get<bool>(v) ? "true" : "false";
  return "the text '" + std::get<std::string>(v) + "'";
}

std::optional<std::string> check(const ParamDecl& d, const ParamValue& v) {
  const std::string expected = "expected " + d.allowed() + ", got " + describe(v);
  switch (d.type) {
    case ParamType::Real:
    case ParamType::Integer: {
      if (!std::holds_alternative<double>(v)) return expected;
      const double x = std::get<double>(v);
      if (!std::isfinite(x)) return expected;
      if (d.type == ParamType::Integer && std::floor(x) != x) return expected;
      if (x < d.min || x > d.max) return expected;
      return std::nullopt;
    }
    case ParamType::Boolean:
      if (!std::holds_alternative<bool>(v)) return expected;
      return std::nullopt;
    case ParamType::File:
      if (!std::holds_alternative<std::string>(v)) return expected;
      return std::nullopt;
    case ParamType::Choice: {
      if (!std::holds_alternative<std::string>(v)) return expected;
      for (const auto& c : d.choices)
        if (c == std::get<std::string>(v)) return std::nullopt;
      return expected;
    }
  }
  return expected;
}
}  // namespace

std::vector<ParamError> resolve_params(const std::vector<ParamDecl>& decls,
                                       const std::map<std::string, ParamValue>& given,
                                       Params& out) {
  std::vector<ParamError> errors;
  for (const auto& [key, value] : given) {
    const ParamDecl* d = find_decl(decls, key);
    if (!d) {
      errors.push_back({key, "unknown key '" + key + "' for this scene"});
      continue;
    }
    if (auto msg = check(*d, value)) errors.push_back({key, *msg});
  }
  Params resolved;
  for (const auto& d : decls) {
    auto it = given.find(d.key);
    if (it != given.end()) {
      resolved.set(d.key, it->second);
    } else if (d.required) {
      errors.push_back({d.key, "missing required key '" + d.key + "' (" + d.allowed() + ")"});
    } else if (d.type == ParamType::Choice || d.type == ParamType::File) {
      resolved.set(d.key, d.default_choice);
    } else if (d.type == ParamType::Boolean) {
      resolved.set(d.key, d.default_number != 0.0);
    } else {
      resolved.set(d.key, d.default_number);
    }
  }
  if (errors.empty()) out = std::move(resolved);
  return errors;
}

namespace {
const ParamValue& lookup(const std::map<std::string, ParamValue>& m, const std::string& key) {
  auto it = m.find(key);
  if (it == m.end()) throw std::logic_error("parameter '" + key + "' was not declared by the scene");
  return it->second;
}
}  // namespace

double Params::real(const std::string& key) const { return std::get<double>(lookup(values_, key)); }
long long Params::integer(const std::string& key) const {
  return static_cast<long long>(std::get<double>(lookup(values_, key)));
}
bool Params::boolean(const std::string& key) const { return std::get<bool>(lookup(values_, key)); }
const std::string& Params::choice(const std::string& key) const {
  return std::get<std::string>(lookup(values_, key));
}

std::string Params::canonical() const {
  std::string s;
  for (const auto& [k, v] : values_) {
    s += k + "=";
    if (std::holds_alternative<double>(v)) s += format_number(std::get<double>(v));
    else if (std::holds_alternative<bool>(v)) s += std::get<bool>(v) ? "true" : "false";
    else s += std::get<std::string>(v);
    s += ";";
  }
  return s;
}

}  // namespace fracsph::solver
