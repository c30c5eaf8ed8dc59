#include "quadfuzz/learning/step_model.hpp"

#include <Eigen/Cholesky>
#include <cmath>
#include <fstream>
#include <sstream>

#include "quadfuzz/config/toml_reader.hpp"

namespace quadfuzz::learning {
namespace {

// The model knows the nine walking commands: SPRINT steps as MF (its speed is not in the
// model), anything else as STOP.
size_t index(gait::StepCommand c) {
  c = gait::walks_as(c);
  if (!gait::is_walk(c)) c = gait::StepCommand::kStop;
  return static_cast<size_t>(c);
}

std::optional<gait::StepCommand> command_named(const std::string& name) {
  for (int i = 0; i < gait::kNumStepCommands; ++i) {
    const auto c = static_cast<gait::StepCommand>(i);
    if (name == gait::to_string(c)) return c;
  }
  return std::nullopt;
}

}  // namespace

void StepModel::add_to(Acc& a, const Eigen::Vector3d& d) {
  ++a.n;
  const Eigen::Vector3d delta = d - a.mean;
  a.mean += delta / a.n;
  a.m2 += delta * (d - a.mean).transpose();
}

size_t StepModel::triple_index(gait::StepCommand before, gait::StepCommand previous,
                               gait::StepCommand command) {
  return (index(before) * kCommands + index(previous)) * kCommands + index(command);
}

void StepModel::add(gait::StepCommand previous, gait::StepCommand command,
                    const Eigen::Vector3d& d) {
  add_to(acc_[index(previous)][index(command)], d);
}

void StepModel::add(gait::StepCommand before, gait::StepCommand previous, gait::StepCommand command,
                    const Eigen::Vector3d& d) {
  add(previous, command, d);
  if (acc2_.empty()) acc2_.resize(static_cast<size_t>(kCommands * kCommands * kCommands));
  add_to(acc2_[triple_index(before, previous, command)], d);
}

StepStats StepModel::stats_of(const Acc& a) {
  StepStats s;
  s.count = a.n;
  s.mean = a.mean;
  if (a.n > 1) s.cov = a.m2 / (a.n - 1);
  return s;
}

StepStats StepModel::pair(gait::StepCommand previous, gait::StepCommand command) const {
  return stats_of(acc_[index(previous)][index(command)]);
}

StepStats StepModel::triple(gait::StepCommand before, gait::StepCommand previous,
                            gait::StepCommand command) const {
  return acc2_.empty() ? StepStats{} : stats_of(acc2_[triple_index(before, previous, command)]);
}

StepStats StepModel::command(gait::StepCommand command) const {
  // Chan et al.'s pairwise combination of the per-pair accumulators.
  Acc all;
  for (const auto& row : acc_) {
    const Acc& b = row[index(command)];
    if (b.n == 0) continue;
    const int n = all.n + b.n;
    const Eigen::Vector3d delta = b.mean - all.mean;
    all.m2 += b.m2 + delta * delta.transpose() * (static_cast<double>(all.n) * b.n / n);
    all.mean += delta * (static_cast<double>(b.n) / n);
    all.n = n;
  }
  return stats_of(all);
}

int StepModel::total() const {
  int n = 0;
  for (const auto& row : acc_)
    for (const Acc& a : row)
      n += a.n;
  return n;
}

Eigen::Vector3d StepModel::sample(gait::StepCommand previous, gait::StepCommand command,
                                  std::mt19937_64& rng) const {
  StepStats s = pair(previous, command);
  if (s.count < min_pair_count) s = this->command(command);
  return draw(s, rng);
}

Eigen::Vector3d StepModel::sample(gait::StepCommand before, gait::StepCommand previous,
                                  gait::StepCommand command, std::mt19937_64& rng) const {
  const StepStats s = triple(before, previous, command);
  if (s.count < min_pair_count) return sample(previous, command, rng);
  return draw(s, rng);
}

Eigen::Vector3d StepModel::draw(const StepStats& s, std::mt19937_64& rng) {
  std::normal_distribution<double> z;
  const Eigen::LLT<Eigen::Matrix3d> llt(s.cov + 1e-15 * Eigen::Matrix3d::Identity());
  if (llt.info() != Eigen::Success) return s.mean;
  const Eigen::Vector3d u(z(rng), z(rng), z(rng));
  return s.mean + llt.matrixL() * u;
}

std::string StepModel::to_toml() const {
  std::ostringstream o;
  o.precision(17);
  o << "# quadfuzz step model: per one-step command and the command before it, the body's\n"
       "# displacement over one step in the body frame at the step's start: mean [dx_m,\n"
       "# dy_m, dtheta_rad] and covariance (row-major 3x3), from `count` observed steps.\n";
  if (order() == 2)
    o << "# Second order: the [[step]] tables with `before` are (before, previous, command)\n"
         "# triples, used where count >= min_pair_count.\n";
  o << "min_pair_count = " << min_pair_count << "\n";
  const auto entry = [&](const Acc& a, int before, int p, int c) {
    if (a.n == 0) return;
    const StepStats s = stats_of(a);
    o << "\n[[step]]\n";
    if (before >= 0)
      o << "before = \"" << gait::to_string(static_cast<gait::StepCommand>(before)) << "\"\n";
    o << "previous = \"" << gait::to_string(static_cast<gait::StepCommand>(p)) << "\"\ncommand = \""
      << gait::to_string(static_cast<gait::StepCommand>(c)) << "\"\ncount = " << s.count
      << "\nmean = [" << s.mean(0) << ", " << s.mean(1) << ", " << s.mean(2) << "]\ncov = [";
    for (int i = 0; i < 9; ++i)
      o << (i ? ", " : "") << s.cov(i / 3, i % 3);
    o << "]\n";
  };
  for (int p = 0; p < kCommands; ++p)
    for (int c = 0; c < kCommands; ++c)
      entry(acc_[static_cast<size_t>(p)][static_cast<size_t>(c)], -1, p, c);
  if (!acc2_.empty())
    for (int b = 0; b < kCommands; ++b)
      for (int p = 0; p < kCommands; ++p)
        for (int c = 0; c < kCommands; ++c) {
          const auto cmd = [](int i) { return static_cast<gait::StepCommand>(i); };
          entry(acc2_[triple_index(cmd(b), cmd(p), cmd(c))], b, p, c);
        }
  return o.str();
}

StepModelLoad StepModel::load(const std::string& path) {
  StepModelLoad out;
  const std::optional<std::string> text = config::read_text_file(path, out.errors);
  if (!text) return out;
  return from_toml(*text, path);
}

StepModelLoad StepModel::from_toml(const std::string& text, const std::string& source) {
  StepModelLoad out;
  const std::optional<toml::table> parsed = config::parse_toml(text, source, out.errors);
  if (!parsed) return out;
  const toml::table& root = *parsed;
  auto where = [&](const toml::node& n) { return config::toml_where(source, n) + ": "; };
  StepModel m;
  if (const toml::node* n = root.get("min_pair_count")) {
    const auto v = n->value<int64_t>();
    if (!v || *v < 1)
      out.errors.push_back(where(*n) + "min_pair_count: expected an integer >= 1");
    else
      m.min_pair_count = static_cast<int>(*v);
  }
  const toml::array* steps = root["step"].as_array();
  if (!steps) {
    out.errors.push_back(source + ": no [[step]] tables");
    return out;
  }
  for (const toml::node& node : *steps) {
    const toml::table* t = node.as_table();
    if (!t) continue;
    const std::string at = where(node);
    auto cmd = [&](const char* key) -> std::optional<gait::StepCommand> {
      const auto name = (*t)[key].value<std::string>();
      const auto c = name ? command_named(*name) : std::nullopt;
      if (!c)
        out.errors.push_back(at + "step." + key +
                             ": expected a command name (MF LF RF LT RT BACKWARD STOP "
                             "SIDE_LEFT SIDE_RIGHT)");
      return c;
    };
    auto numbers = [&](const char* key, size_t n) -> std::optional<std::vector<double>> {
      const toml::array* a = (*t)[key].as_array();
      std::vector<double> v;
      if (a)
        for (const toml::node& x : *a)
          if (const auto d = x.value<double>(); d && std::isfinite(*d)) v.push_back(*d);
      if (!a || v.size() != n || a->size() != n) {
        out.errors.push_back(at + "step." + key + ": expected " + std::to_string(n) +
                             " finite numbers");
        return std::nullopt;
      }
      return v;
    };
    const bool second = t->contains("before");
    const auto before = second ? cmd("before") : std::optional<gait::StepCommand>();
    const auto prev = cmd("previous"), c = cmd("command");
    const auto count = (*t)["count"].value<int64_t>();
    if (!count || *count < 1) out.errors.push_back(at + "step.count: expected an integer >= 1");
    const auto mean = numbers("mean", 3), cov = numbers("cov", 9);
    if ((second && !before) || !prev || !c || !count || *count < 1 || !mean || !cov) continue;
    const gait::StepCommand b = before.value_or(gait::StepCommand::kStop);
    if (second && m.acc2_.empty())
      m.acc2_.resize(static_cast<size_t>(kCommands * kCommands * kCommands));
    Acc& a = second ? m.acc2_[triple_index(b, *prev, *c)] : m.acc_[index(*prev)][index(*c)];
    if (a.n != 0) {
      out.errors.push_back(at + "step: a second entry for " +
                           (second ? gait::to_string(b) + std::string(" -> ") : "") +
                           gait::to_string(*prev) + " -> " + gait::to_string(*c));
      continue;
    }
    a.n = static_cast<int>(*count);
    a.mean = Eigen::Vector3d((*mean)[0], (*mean)[1], (*mean)[2]);
    Eigen::Matrix3d s;
    for (int i = 0; i < 9; ++i)
      s(i / 3, i % 3) = (*cov)[static_cast<size_t>(i)];
    if (!s.isApprox(s.transpose(), 1e-9) || s.diagonal().minCoeff() < 0) {
      out.errors.push_back(at + "step.cov: expected a symmetric matrix with a diagonal >= 0");
      continue;
    }
    a.m2 = s * std::max(0, a.n - 1);
  }
  if (out.errors.empty()) out.model = m;
  return out;
}

}  // namespace quadfuzz::learning
