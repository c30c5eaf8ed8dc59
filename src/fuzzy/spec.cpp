#include "quadfuzz/fuzzy/spec.hpp"

#include <cmath>
#include <set>
#include <sstream>

namespace quadfuzz::fuzzy {

int FlcSpec::rule_count() const {
  if (inputs.empty()) return 0;
  long long n = 1;
  for (const auto& in : inputs) {
    n *= static_cast<long long>(in.sets.size());
    if (n > 1'000'000) return -1;  // absurd; validate() reports it
  }
  return static_cast<int>(n);
}

int FlcSpec::rule_index(const std::vector<int>& set_per_input) const {
  int index = 0;
  for (size_t i = 0; i < inputs.size(); ++i)
    index = index * static_cast<int>(inputs[i].sets.size()) + set_per_input[i];
  return index;
}

std::vector<int> FlcSpec::rule_cell(int rule) const {
  std::vector<int> cell(inputs.size());
  for (size_t i = inputs.size(); i-- > 0;) {
    const int k = static_cast<int>(inputs[i].sets.size());
    cell[i] = rule % k;
    rule /= k;
  }
  return cell;
}

namespace {
std::string num(double v) {
  std::ostringstream os;
  os.precision(17);
  os << v;
  return os.str();
}
}  // namespace

std::vector<SpecError> validate(const FlcSpec& spec) {
  std::vector<SpecError> errors;
  int at_input = -1, at_set = -1, at_output = -1, at_rule = -1;
  auto err = [&](std::string s) {
    errors.push_back({std::move(s), at_input, at_set, at_output, at_rule});
  };
  if (spec.inputs.empty()) err("FLC '" + spec.name + "': no input variables");
  std::set<std::string> input_names;
  for (const auto& in : spec.inputs) {
    ++at_input;
    at_set = -1;
    const std::string where = "input '" + in.name + "'";
    if (in.name.empty()) err("an input variable has no name");
    if (!input_names.insert(in.name).second) err(where + ": name used twice");
    if (!std::isfinite(in.min) || !std::isfinite(in.max))
      err(where + ": range must be finite (got " + num(in.min) + " .. " + num(in.max) + ")");
    else if (!(in.min < in.max))
      err(where + ": range min < max expected (got " + num(in.min) + " .. " + num(in.max) + ")");
    if (in.sets.empty()) err(where + ": no fuzzy sets");
    std::set<std::string> set_names;
    for (const auto& s : in.sets) {
      ++at_set;
      const std::string w = where + " set '" + s.name + "'";
      if (s.name.empty()) err(where + ": a set has no name");
      if (!set_names.insert(s.name).second) err(w + ": name used twice");
      const auto& t = s.shape;
      if (!std::isfinite(t.a) || !std::isfinite(t.b) || !std::isfinite(t.c) ||
          !std::isfinite(t.d)) {
        err(w + ": vertices must be finite");
        continue;
      }
      if (!(t.a <= t.b)) err(w + ": a <= b broken (a=" + num(t.a) + " > b=" + num(t.b) + ")");
      if (!(t.b <= t.c)) err(w + ": b <= c broken (b=" + num(t.b) + " > c=" + num(t.c) + ")");
      if (!(t.c <= t.d)) err(w + ": c <= d broken (c=" + num(t.c) + " > d=" + num(t.d) + ")");
      if (std::isfinite(in.min) && std::isfinite(in.max) && (t.d < in.min || t.a > in.max))
        err(w + ": support [" + num(t.a) + ", " + num(t.d) + "] does not meet the range [" +
            num(in.min) + ", " + num(in.max) + "]");
    }
  }
  at_input = at_set = -1;
  const std::string out = "output '" + spec.output_name + "'";
  if (!std::isfinite(spec.output_min) || !std::isfinite(spec.output_max) ||
      !(spec.output_min <= spec.output_max))
    err(out + ": range must be finite with min <= max (got " + num(spec.output_min) + " .. " +
        num(spec.output_max) + ")");
  if (spec.outputs.empty()) err(out + ": no singletons");
  std::set<std::string> out_names;
  std::set<double> out_values;
  for (const auto& o : spec.outputs) {
    ++at_output;
    if (!out_names.insert(o.name).second) err(out + " singleton '" + o.name + "': name used twice");
    if (!std::isfinite(o.value))
      err(out + " singleton '" + o.name + "': value must be finite");
    else if (!out_values.insert(o.value).second)
      err(out + " singleton '" + o.name + "': value " + num(o.value) +
          " is not distinct from another singleton");
  }
  at_output = -1;
  const int n_rules = spec.rule_count();
  if (n_rules < 0) {
    err("rule table: more than 1,000,000 cells");
  } else if (static_cast<int>(spec.rules.size()) != n_rules) {
    err("rule table: " + std::to_string(spec.rules.size()) + " rules given, " +
        std::to_string(n_rules) + " expected (one consequent per cell)");
  }
  const bool table_complete = n_rules >= 0 && static_cast<int>(spec.rules.size()) == n_rules;
  for (size_t r = 0; r < spec.rules.size(); ++r) {
    const int consequent = spec.rules[r];
    at_rule = static_cast<int>(r);
    if (consequent >= 0 && consequent < static_cast<int>(spec.outputs.size())) continue;
    std::string cell = "rule " + std::to_string(r);
    if (table_complete) {
      const auto sets = spec.rule_cell(static_cast<int>(r));
      cell += " (";
      for (size_t i = 0; i < sets.size(); ++i)
        cell += (i ? " and " : "") + spec.inputs[i].name + " is " +
                spec.inputs[i].sets[static_cast<size_t>(sets[i])].name;
      cell += ")";
    }
    if (consequent < 0)
      err("rule table: no rule for cell " + cell + " (one consequent per cell expected)");
    else
      err(cell + ": consequent " + std::to_string(consequent) + " is not a singleton index (0.." +
          std::to_string(spec.outputs.size() - 1) + ")");
  }
  return errors;
}

}  // namespace quadfuzz::fuzzy
