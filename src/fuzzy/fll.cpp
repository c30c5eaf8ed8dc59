#include "quadfuzz/fuzzy/fll.hpp"
#include "quadfuzz/core/text_file.hpp"

#include <algorithm>
#include <array>
#include <charconv>
#include <cmath>
#include <cstdlib>
#include <fstream>
#include <map>
#include <sstream>

namespace quadfuzz::fuzzy {
namespace {

std::vector<std::string> split_words(std::string_view s) {
  std::vector<std::string> words;
  size_t i = 0;
  while (i < s.size()) {
    while (i < s.size() && (s[i] == ' ' || s[i] == '\t'))
      ++i;
    size_t j = i;
    while (j < s.size() && s[j] != ' ' && s[j] != '\t')
      ++j;
    if (j > i) words.emplace_back(s.substr(i, j - i));
    i = j;
  }
  return words;
}

std::string_view trim(std::string_view s) {
  while (!s.empty() && (s.front() == ' ' || s.front() == '\t' || s.front() == '\r'))
    s.remove_prefix(1);
  while (!s.empty() && (s.back() == ' ' || s.back() == '\t' || s.back() == '\r'))
    s.remove_suffix(1);
  return s;
}

// A number as fuzzylite writes them: decimal, or nan / inf / -inf.
bool parse_number(const std::string& s, double& out) {
  if (s == "nan") {
    out = std::nan("");
    return true;
  }
  if (s == "inf" || s == "+inf") {
    out = HUGE_VAL;
    return true;
  }
  if (s == "-inf") {
    out = -HUGE_VAL;
    return true;
  }
  const char* begin = s.data();
  const char* end = s.data() + s.size();
  if (begin != end && *begin == '+') {
    ++begin;
    if (begin != end && (*begin == '-' || *begin == '+')) return false;  // "+-90"
  }
  auto [ptr, ec] = std::from_chars(begin, end, out);
  return ec == std::errc() && ptr == end;
}

std::string format_number(double v) {
  std::array<char, 64> buf{};
  auto [ptr, ec] = std::to_chars(buf.data(), buf.data() + buf.size(), v);
  return ec == std::errc() ? std::string(buf.data(), ptr) : std::string("nan");
}

enum class Section { kNone, kEngine, kInput, kOutput, kRuleBlock };

struct Parser {
  std::string source;
  std::vector<std::string> errors;
  FlcSpec spec;
  Section section = Section::kNone;
  bool have_output = false, have_rule_block = false;
  std::vector<int> input_line;                          // line of each InputVariable
  std::vector<std::vector<int>> set_line;               // line of each term
  std::vector<int> output_line;                         // line of each Constant
  std::vector<int> rule_line;                           // line of the rule of each cell (0: none)
  std::vector<std::pair<int, std::string>> rules_text;  // parsed after all variables
  int output_section_line = 0;
  int rule_block_line = 0;
  std::vector<bool> input_locked;  // lock-range of each input (fuzzylite's default: false)
  std::vector<std::vector<std::string>> seen_keys;  // properties given in each section
  int section_index = -1;

  void error(int line, const std::string& what) {
    errors.push_back(source + ":" + std::to_string(line) + ": " + what);
  }

  void property(int line, const std::string& key, const std::string& value) {
    const auto words = split_words(value);
    auto expect = [&](bool ok, const std::string& expected) {
      if (!ok) error(line, key + ": expected " + expected + ", got '" + value + "'");
    };
    if (key == "description") return;
    if (section == Section::kNone) {
      error(line, "'" + key + ":' outside a section (expected Engine:, InputVariable:, ...)");
      return;
    }
    if (key != "term" && key != "rule") {
      auto& seen = seen_keys[static_cast<size_t>(section_index)];
      if (std::find(seen.begin(), seen.end(), key) != seen.end()) {
        error(line, key + ": given twice in this section");
        return;
      }
      seen.push_back(key);
    }
    if (key == "enabled") {
      expect(value == "true", "true (disabled parts are not represented)");
      return;
    }
    switch (section) {
      case Section::kEngine:
        error(line, "Engine: unknown property '" + key + "'");
        return;
      case Section::kInput: {
        InputVariable& in = spec.inputs.back();
        if (key == "range") {
          expect(
              words.size() == 2 && parse_number(words[0], in.min) && parse_number(words[1], in.max),
              "two numbers MIN MAX");
        } else if (key == "lock-range") {
          expect(value == "true" || value == "false", "true or false");
          input_locked.back() = value == "true";
        } else if (key == "term") {
          input_term(line, in, words);
        } else {
          error(line, "InputVariable: unsupported property '" + key + "'");
        }
        return;
      }
      case Section::kOutput:
        if (key == "range") {
          expect(words.size() == 2 && parse_number(words[0], spec.output_min) &&
                     parse_number(words[1], spec.output_max),
                 "two numbers MIN MAX");
        } else if (key == "lock-range" || key == "lock-previous") {
          expect(value == "false", "false (output locking is not represented)");
        } else if (key == "aggregation") {
          expect(value == "none", "none (each rule contributes its own singleton)");
        } else if (key == "defuzzifier") {
          expect(!words.empty() && words[0] == "WeightedAverage" &&
                     (words.size() == 1 || (words.size() == 2 && (words[1] == "TakagiSugeno" ||
                                                                  words[1] == "Automatic"))),
                 "WeightedAverage [TakagiSugeno|Automatic]");
        } else if (key == "default") {
          expect(value == "nan", "nan (no rule fired is reported, not replaced by a default)");
        } else if (key == "term") {
          output_term(line, words);
        } else {
          error(line, "OutputVariable: unsupported property '" + key + "'");
        }
        return;
      case Section::kRuleBlock:
        if (key == "conjunction") {
          if (value == "Minimum")
            spec.conjunction = Conjunction::kMinimum;
          else if (value == "AlgebraicProduct")
            spec.conjunction = Conjunction::kProduct;
          else
            expect(false, "Minimum or AlgebraicProduct");
        } else if (key == "disjunction" || key == "implication") {
          // Unused: rules use only `and`, and singleton outputs are not implicated.
        } else if (key == "activation") {
          if (value == "General")
            spec.decoding = Decoding::kCentreOfArea;
          else if (!words.empty() && words[0] == "Highest" &&
                   (words.size() == 1 || (words.size() == 2 && words[1] == "1")))
            spec.decoding = Decoding::kStrongestRule;
          else
            expect(false, "General (centre of area) or Highest 1 (the strongest rule's command)");
        } else if (key == "rule") {
          rules_text.emplace_back(line, value);
        } else {
          error(line, "RuleBlock: unsupported property '" + key + "'");
        }
        return;
      case Section::kNone:
        return;
    }
  }

  void input_term(int line, InputVariable& in, const std::vector<std::string>& w) {
    if (w.size() < 2) {
      error(line, "term: expected 'NAME Trapezoid A B C D' or 'NAME Triangle A B C'");
      return;
    }
    FuzzySet s;
    s.name = w[0];
    const std::string& kind = w[1];
    std::vector<double> v;
    for (size_t i = 2; i < w.size(); ++i) {
      double x = 0;
      if (!parse_number(w[i], x)) {
        error(line, "term '" + s.name + "': '" + w[i] + "' is not a number");
        return;
      }
      v.push_back(x);
    }
    if (kind == "Trapezoid" && (v.size() == 4 || (v.size() == 5 && v[4] == 1.0))) {
      s.shape = {v[0], v[1], v[2], v[3]};
    } else if (kind == "Triangle" && (v.size() == 3 || (v.size() == 4 && v[3] == 1.0))) {
      s.shape = {v[0], v[1], v[1], v[2]};
    } else if (kind == "Trapezoid" || kind == "Triangle") {
      error(line, "term '" + s.name + "': " + kind + " expects " +
                      (kind == "Trapezoid" ? "4" : "3") + " vertices (and only height 1), got " +
                      std::to_string(v.size()) + " numbers");
      return;
    } else {
      error(line, "term '" + s.name + "': " + kind +
                      " is not supported (only Trapezoid and Triangle inputs)");
      return;
    }
    in.sets.push_back(s);
    set_line.back().push_back(line);
  }

  void output_term(int line, const std::vector<std::string>& w) {
    double value = 0;
    if (w.size() == 3 && w[1] == "Constant" && parse_number(w[2], value)) {
      spec.outputs.push_back({w[0], value});
      output_line.push_back(line);
    } else if (w.size() >= 2 && w[1] != "Constant") {
      error(line,
            "term '" + w[0] + "': " + w[1] + " is not supported (only Constant singleton outputs)");
    } else {
      error(line, "term: expected 'NAME Constant VALUE'");
    }
  }

  int find_input(const std::string& name) const {
    for (size_t i = 0; i < spec.inputs.size(); ++i)
      if (spec.inputs[i].name == name) return static_cast<int>(i);
    return -1;
  }

  void rule(int line, const std::string& text) {
    const auto w = split_words(text);
    // if X is A and Y is B ... then Z is C
    if (w.empty() || w[0] != "if") {
      error(line, "rule: expected 'if ... then ...'");
      return;
    }
    std::vector<int> cell(spec.inputs.size(), -1);
    size_t i = 1;
    while (true) {
      if (i + 2 >= w.size() || w[i + 1] != "is") {
        error(line, "rule: expected 'VARIABLE is SET' after '" + w[i - 1] + "'");
        return;
      }
      const int in = find_input(w[i]);
      if (in < 0) {
        error(line, "rule: '" + w[i] + "' is not an input variable");
        return;
      }
      const std::string& set = w[i + 2];
      if (set == "not" || set == "very" || set == "somewhat" || set == "seldom" ||
          set == "extremely" || set == "any") {
        error(line, "rule: hedge '" + set + "' is not supported");
        return;
      }
      int k = -1;
      const auto& sets = spec.inputs[static_cast<size_t>(in)].sets;
      for (size_t s = 0; s < sets.size(); ++s)
        if (sets[s].name == set) k = static_cast<int>(s);
      if (k < 0) {
        error(line, "rule: '" + set + "' is not a set of input '" + w[i] + "'");
        return;
      }
      if (cell[static_cast<size_t>(in)] >= 0) {
        error(line, "rule: input '" + w[i] + "' appears twice");
        return;
      }
      cell[static_cast<size_t>(in)] = k;
      i += 3;
      if (i >= w.size()) {
        error(line, "rule: missing 'then'");
        return;
      }
      if (w[i] == "and") {
        ++i;
        continue;
      }
      if (w[i] == "or") {
        error(line, "rule: 'or' is not supported (only conjunctions)");
        return;
      }
      if (w[i] == "then") break;
      error(line, "rule: expected 'and' or 'then', got '" + w[i] + "'");
      return;
    }
    // w[i] == "then": then OUTPUT is TERM, nothing after
    if (i + 3 >= w.size() || w[i + 2] != "is") {
      error(line, "rule: expected 'then " + spec.output_name + " is TERM'");
      return;
    }
    if (i + 4 < w.size()) {
      error(line, w[i + 4] == "with" ? std::string("rule: weights ('with') are not supported")
                                     : "rule: unexpected '" + w[i + 4] + "' after the consequent");
      return;
    }
    if (w[i + 1] != spec.output_name) {
      error(line, "rule: '" + w[i + 1] + "' is not the output variable '" + spec.output_name + "'");
      return;
    }
    int m = -1;
    for (size_t o = 0; o < spec.outputs.size(); ++o)
      if (spec.outputs[o].name == w[i + 3]) m = static_cast<int>(o);
    if (m < 0) {
      error(line, "rule: '" + w[i + 3] + "' is not a term of output '" + spec.output_name + "'");
      return;
    }
    for (size_t in = 0; in < cell.size(); ++in) {
      if (cell[in] < 0) {
        error(line, "rule: input '" + spec.inputs[in].name +
                        "' is missing (every rule names one set of every input)");
        return;
      }
    }
    const int r = spec.rule_index(cell);
    if (rule_line[static_cast<size_t>(r)] != 0) {
      error(line, "rule: this cell already has a rule (line " +
                      std::to_string(rule_line[static_cast<size_t>(r)]) + ")");
      return;
    }
    rule_line[static_cast<size_t>(r)] = line;
    spec.rules[static_cast<size_t>(r)] = m;
  }

  void section_header(int line, const std::string& key, const std::string& name) {
    seen_keys.emplace_back();
    section_index = static_cast<int>(seen_keys.size()) - 1;
    if (key == "Engine") {
      if (section != Section::kNone) error(line, "Engine: must come first, once");
      section = Section::kEngine;
      spec.name = name;
    } else if (key == "InputVariable") {
      if (have_output || have_rule_block)
        error(line, "InputVariable: inputs must come before the output and the rule block");
      section = Section::kInput;
      spec.inputs.push_back({name, 0, 0, {}});
      input_line.push_back(line);
      input_locked.push_back(false);
      set_line.emplace_back();
    } else if (key == "OutputVariable") {
      if (have_output) error(line, "OutputVariable: only one output variable is supported");
      section = Section::kOutput;
      have_output = true;
      spec.output_name = name;
      output_section_line = line;
    } else if (key == "RuleBlock") {
      if (have_rule_block) error(line, "RuleBlock: only one rule block is supported");
      section = Section::kRuleBlock;
      have_rule_block = true;
      rule_block_line = line;
    }
    if (name.empty()) error(line, key + ": a name is expected");
  }

  void parse(std::string_view text) {
    int line_no = 0;
    while (!text.empty()) {
      const size_t nl = text.find('\n');
      std::string_view raw = text.substr(0, nl);
      text = nl == std::string_view::npos ? std::string_view{} : text.substr(nl + 1);
      ++line_no;
      const size_t hash = raw.find('#');
      if (hash != std::string_view::npos) raw = raw.substr(0, hash);
      const std::string_view l = trim(raw);
      if (l.empty()) continue;
      if (l.rfind("FUNCTION_BLOCK", 0) == 0 || l.rfind("FunctionBlock", 0) == 0 ||
          l.rfind("VAR_INPUT", 0) == 0) {
        error(line_no, "this is FCL, not FLL");
        return;
      }
      const size_t colon = l.find(':');
      if (colon == std::string_view::npos) {
        error(line_no, "expected 'key: value', got '" + std::string(l) + "'");
        continue;
      }
      const std::string key(trim(l.substr(0, colon)));
      const std::string value(trim(l.substr(colon + 1)));
      if (key == "Engine" || key == "InputVariable" || key == "OutputVariable" ||
          key == "RuleBlock") {
        section_header(line_no, key, value);
      } else {
        property(line_no, key, value);
      }
    }
    if (!have_output) error(line_no, "no OutputVariable");
    if (!have_rule_block) error(line_no, "no RuleBlock");
    // Clamping is one switch for the whole engine: every input must say the same.
    for (size_t i = 1; i < input_locked.size(); ++i)
      if (input_locked[i] != input_locked[0])
        error(input_line[i], "InputVariable: lock-range " +
                                 std::string(input_locked[i] ? "true" : "false (the default)") +
                                 " differs from input '" + spec.inputs[0].name +
                                 "'; every input must agree");
    if (!input_locked.empty()) spec.clamp_inputs = input_locked[0];
    const int n = spec.rule_count();
    if (n < 0 || spec.inputs.empty()) return;
    spec.rules.assign(static_cast<size_t>(n), -1);
    rule_line.assign(static_cast<size_t>(n), 0);
    for (const auto& [line, text_of_rule] : rules_text)
      rule(line, text_of_rule);
  }

  // Validation errors, each with the line of the element it is about.
  void check() {
    for (const auto& e : validate(spec)) {
      int line = 0;
      if (e.input >= 0 && e.set >= 0)
        line = set_line[static_cast<size_t>(e.input)][static_cast<size_t>(e.set)];
      else if (e.input >= 0)
        line = input_line[static_cast<size_t>(e.input)];
      else if (e.output >= 0)
        line = output_line[static_cast<size_t>(e.output)];
      else if (e.rule >= 0 && static_cast<size_t>(e.rule) < rule_line.size())
        line = rule_line[static_cast<size_t>(e.rule)];
      if (line == 0 && e.rule >= 0) line = rule_block_line;  // a cell without a rule
      if (line == 0 && e.message.rfind("output '", 0) == 0) line = output_section_line;
      if (line > 0)
        error(line, e.message);
      else
        errors.push_back(source + ": " + e.message);
    }
  }
};

}  // namespace

FllResult parse_fll(std::string_view text, const std::string& source) {
  Parser p;
  p.source = source;
  p.parse(core::without_bom(text));
  if (p.errors.empty()) p.check();
  FllResult r;
  r.errors = std::move(p.errors);
  if (r.errors.empty()) r.spec = std::move(p.spec);
  return r;
}

FllResult read_fll_file(const std::string& path) {
  std::string text;
  if (std::string e = core::read_text_file(path, core::kMaxConfigBytes, text); !e.empty())
    return {std::nullopt, {std::move(e)}};
  return parse_fll(text, path);
}

std::string write_fll(const FlcSpec& spec) {
  std::ostringstream os;
  const auto n = [](double v) { return format_number(v); };
  if (!spec.name.empty()) os << "Engine: " << spec.name << "\n";  // optional; never nameless
  for (const auto& in : spec.inputs) {
    os << "InputVariable: " << in.name << "\n"
       << "  enabled: true\n"
       << "  range: " << n(in.min) << " " << n(in.max) << "\n"
       << "  lock-range: " << (spec.clamp_inputs ? "true" : "false") << "\n";
    for (const auto& s : in.sets) {
      const Trapezoid& t = s.shape;
      if (t.b == t.c)
        os << "  term: " << s.name << " Triangle " << n(t.a) << " " << n(t.b) << " " << n(t.d)
           << "\n";
      else
        os << "  term: " << s.name << " Trapezoid " << n(t.a) << " " << n(t.b) << " " << n(t.c)
           << " " << n(t.d) << "\n";
    }
  }
  os << "OutputVariable: " << spec.output_name << "\n"
     << "  enabled: true\n"
     << "  range: " << n(spec.output_min) << " " << n(spec.output_max) << "\n"
     << "  lock-range: false\n"
     << "  aggregation: none\n"
     << "  defuzzifier: WeightedAverage TakagiSugeno\n"
     << "  default: nan\n"
     << "  lock-previous: false\n";
  for (const auto& o : spec.outputs)
    os << "  term: " << o.name << " Constant " << n(o.value) << "\n";
  os << "RuleBlock: rules\n"
     << "  enabled: true\n"
     << "  conjunction: "
     << (spec.conjunction == Conjunction::kMinimum ? "Minimum" : "AlgebraicProduct") << "\n"
     << "  disjunction: none\n"
     << "  implication: none\n"
     << "  activation: " << (spec.decoding == Decoding::kStrongestRule ? "Highest 1" : "General")
     << "\n";
  for (int r = 0; r < spec.rule_count(); ++r) {
    const auto cell = spec.rule_cell(r);
    os << "  rule: if ";
    for (size_t i = 0; i < cell.size(); ++i)
      os << (i ? " and " : "") << spec.inputs[i].name << " is "
         << spec.inputs[i].sets[static_cast<size_t>(cell[i])].name;
    os << " then " << spec.output_name << " is "
       << spec.outputs[static_cast<size_t>(spec.rules[static_cast<size_t>(r)])].name << "\n";
  }
  return os.str();
}

}  // namespace quadfuzz::fuzzy
