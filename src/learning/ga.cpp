#include "quadfuzz/learning/ga.hpp"

#include <algorithm>
#include <numeric>
#include <sstream>
#include <stdexcept>

#include "quadfuzz/learning/parallel.hpp"

namespace quadfuzz::learning {

double uniform01(std::mt19937_64& rng) {
  return static_cast<double>(rng() >> 11) * 0x1.0p-53;
}

std::string rng_text(const std::mt19937_64& rng) {
  std::ostringstream out;
  out << rng;
  return out.str();
}

std::mt19937_64 rng_from_text(const std::string& text, const std::string& what) {
  std::istringstream in(text);
  std::mt19937_64 rng;
  in >> rng;
  if (!in) throw std::invalid_argument(what + ": rng: not a saved std::mt19937_64 state");
  return rng;
}

double non_uniform_mutation(double y, double lo, double hi, int t, int T, double b,
                            std::mt19937_64& rng) {
  const bool up = (rng() >> 63) != 0;
  const double r = uniform01(rng);
  const double frac = T > 0 ? std::clamp(1.0 - static_cast<double>(t) / T, 0.0, 1.0) : 0.0;
  const double shrink = 1.0 - std::pow(r, std::pow(frac, b));
  const double moved = up ? y + (hi - y) * shrink : y - (y - lo) * shrink;
  return std::clamp(moved, lo, hi);
}

void one_point_crossover(Genes& x, Genes& y, size_t point) {
  for (size_t i = point; i < x.size() && i < y.size(); ++i)
    std::swap(x[i], y[i]);
}

size_t select_proportional(const std::vector<double>& cumulative, std::mt19937_64& rng) {
  const double total = cumulative.back();
  if (!(total > 0))
    return static_cast<size_t>(uniform01(rng) * static_cast<double>(cumulative.size()));
  const double x = uniform01(rng) * total;
  const auto it = std::upper_bound(cumulative.begin(), cumulative.end(), x);
  return std::min(static_cast<size_t>(it - cumulative.begin()), cumulative.size() - 1);
}

const char* to_string(Encoding e) {
  return e == Encoding::kDirect ? "direct" : "ordered";
}

MembershipGenome::MembershipGenome(const fuzzy::FlcSpec& base, Encoding encoding)
    : base_(base), encoding_(encoding) {
  for (const fuzzy::InputVariable& v : base_.inputs)
    for (size_t s = 0; s < v.sets.size(); ++s)
      for (int k = 0; k < 4; ++k) {
        lo_.push_back(encoding_ == Encoding::kDirect ? v.min : 0.0);
        hi_.push_back(encoding_ == Encoding::kDirect ? v.max : 1.0);
      }
}

Genes MembershipGenome::encode(const fuzzy::FlcSpec& spec) const {
  Genes g;
  for (const fuzzy::InputVariable& v : spec.inputs)
    for (const fuzzy::FuzzySet& s : v.sets) {
      const double pts[4] = {s.shape.a, s.shape.b, s.shape.c, s.shape.d};
      if (encoding_ == Encoding::kDirect) {
        for (double p : pts)
          g.push_back(std::clamp(p, v.min, v.max));
        continue;
      }
      double prev = v.min;  // each point: prev + u (max - prev)
      for (double p : pts) {
        const double x = std::clamp(p, prev, v.max);
        const double room = v.max - prev;
        g.push_back(room > 0 ? (x - prev) / room : 0.0);
        prev = x;
      }
    }
  return g;
}

fuzzy::FlcSpec MembershipGenome::decode(const Genes& genes) const {
  fuzzy::FlcSpec spec = base_;
  size_t i = 0;
  for (fuzzy::InputVariable& v : spec.inputs)
    for (fuzzy::FuzzySet& s : v.sets) {
      double pts[4];
      double prev = v.min;
      for (double& p : pts) {
        const double u = i < genes.size() ? genes[i] : 0.0;
        ++i;
        // prev + u (max - prev) can round past max (then the next point would fall back
        // below it): each point is kept within [prev, max].
        p = encoding_ == Encoding::kDirect
                ? u
                : std::clamp(prev + std::clamp(u, 0.0, 1.0) * (v.max - prev), prev, v.max);
        prev = p;
      }
      s.shape = {pts[0], pts[1], pts[2], pts[3]};
    }
  return spec;
}

bool MembershipGenome::valid(const Genes& genes) const {
  return genes.size() == size() && fuzzy::validate(decode(genes)).empty();
}

std::vector<std::string> GaParams::validate() const {
  std::vector<std::string> e;
  if (population < 2) e.push_back("ga.population: expected at least 2");
  if (generations < 1) e.push_back("ga.generations: expected at least 1");
  auto prob = [&](const char* name, double v) {
    if (!(v >= 0 && v <= 1))
      e.push_back(std::string("ga.") + name + ": expected a probability in [0, 1]");
  };
  prob("p_crossover", p_crossover);
  prob("p_mutation", p_mutation);
  if (!(b > 0)) e.push_back("ga.b: expected a number > 0");
  if (threads < 0) e.push_back("ga.threads: expected 0 (every core) or more");
  return e;
}

RealGa::RealGa(const GaParams& p, GeneSpace space, const Genes& start)
    : p_(p), space_(std::move(space)), rng_(p.seed) {
  population_.push_back(start);
  while (static_cast<int>(population_.size()) < p_.population) {
    // Every gene mutated as at t = 0, one at a time; a move is kept only if the genome stays
    // valid (moving all genes at once breaks some FLC set's order almost surely).
    Genes g = start;
    for (size_t i = 0; i < g.size(); ++i) {
      const double old = g[i];
      g[i] = non_uniform_mutation(old, space_.lo[i], space_.hi[i], 0, 1, p_.b, rng_);
      if (!space_.ok(g)) g[i] = old;
    }
    population_.push_back(g);
  }
  best_ = start;
}

GaState RealGa::state() const {
  return {generation_, population_, best_, best_fitness_, rng_text(rng_)};
}

void RealGa::restore(const GaState& s) {
  if (s.generation < 0 || s.generation > p_.generations)
    throw std::invalid_argument("GA state: generation " + std::to_string(s.generation) +
                                ": expected 0.." + std::to_string(p_.generations));
  if (static_cast<int>(s.population.size()) != p_.population)
    throw std::invalid_argument("GA state: population of " + std::to_string(s.population.size()) +
                                ": expected " + std::to_string(p_.population));
  for (const Genes& g : s.population) {
    if (g.size() != space_.size())
      throw std::invalid_argument("GA state: an individual of " + std::to_string(g.size()) +
                                  " genes: expected " + std::to_string(space_.size()));
    for (size_t i = 0; i < g.size(); ++i)
      if (!(g[i] >= space_.lo[i] && g[i] <= space_.hi[i]))
        throw std::invalid_argument("GA state: gene " + std::to_string(i) + " = " +
                                    std::to_string(g[i]) + " outside its bounds");
  }
  for (size_t k = 0; k < s.population.size(); ++k)
    if (!space_.ok(s.population[k]))
      throw std::invalid_argument("GA state: individual " + std::to_string(k) + " is not a valid " +
                                  space_.what);
  if (s.best.size() == space_.size() && !space_.ok(s.best))
    throw std::invalid_argument("GA state: the best individual is not a valid " + space_.what);
  if (s.best.size() != space_.size())
    throw std::invalid_argument("GA state: the best individual has " +
                                std::to_string(s.best.size()) + " genes: expected " +
                                std::to_string(space_.size()));
  rng_ = rng_from_text(s.rng, "GA state");
  generation_ = s.generation;
  population_ = s.population;
  best_ = s.best;
  best_fitness_ = s.best_fitness;
}

GenerationStats RealGa::step(const BatchFitness& fitness) {
  const size_t n = population_.size();
  const std::vector<double> f = fitness(population_, generation_);
  if (f.size() != n)
    throw std::invalid_argument("GA fitness: " + std::to_string(f.size()) + " values for " +
                                std::to_string(n) + " individuals");
  for (size_t i = 0; i < n; ++i)
    if (!std::isfinite(f[i]))
      throw std::invalid_argument("GA fitness of individual " + std::to_string(i) +
                                  " in generation " + std::to_string(generation_) +
                                  " is not finite (" + std::to_string(f[i]) + ")");
  GenerationStats st;
  st.generation = generation_;
  const auto best_it = std::max_element(f.begin(), f.end());
  const size_t best_i = static_cast<size_t>(best_it - f.begin());
  st.best = *best_it;
  st.mean = std::accumulate(f.begin(), f.end(), 0.0) / static_cast<double>(n);
  if (st.best > best_fitness_) {
    best_fitness_ = st.best;
    best_ = population_[best_i];
  }
  // Fitness-proportional reproduction on f - min(f): the worst individual is not chosen
  // (payoffs can be negative); all equal: uniform.
  const double fmin = *std::min_element(f.begin(), f.end());
  std::vector<double> cumulative(n);
  double run = 0;
  for (size_t i = 0; i < n; ++i)
    cumulative[i] = run += f[i] - fmin;
  std::vector<Genes> next;
  next.reserve(n);
  for (size_t i = 0; i < n; ++i)
    next.push_back(population_[select_proportional(cumulative, rng_)]);
  // One-point crossover of consecutive pairs.
  for (size_t i = 0; i + 1 < n; i += 2) {
    if (uniform01(rng_) >= p_.p_crossover || next[i].size() < 2) continue;
    const size_t point =
        1 + static_cast<size_t>(uniform01(rng_) * static_cast<double>(next[i].size() - 1));
    Genes x = next[i], y = next[i + 1];
    one_point_crossover(x, y, point);
    if (space_.ok(x) && space_.ok(y)) {
      next[i] = std::move(x);
      next[i + 1] = std::move(y);
    } else {
      ++st.rejected;  // the parents survive
    }
  }
  // Non-uniform mutation, gene by gene.
  for (Genes& g : next)
    for (size_t k = 0; k < g.size(); ++k) {
      if (uniform01(rng_) >= p_.p_mutation) continue;
      const double old = g[k];
      g[k] = non_uniform_mutation(old, space_.lo[k], space_.hi[k], generation_, p_.generations,
                                  p_.b, rng_);
      if (!space_.ok(g)) {
        g[k] = old;
        ++st.rejected;
      }
    }
  if (p_.elitism) next[0] = population_[best_i];
  population_ = std::move(next);
  ++generation_;
  return st;
}

namespace {

GeneSpace space_of(const MembershipGenome& genome) {
  GeneSpace s;
  for (size_t i = 0; i < genome.size(); ++i) {
    s.lo.push_back(genome.lo(i));
    s.hi.push_back(genome.hi(i));
  }
  s.valid = [genome](const Genes& g) { return genome.valid(g); };
  s.what = "FLC";
  return s;
}

}  // namespace

Ga::Ga(const GaParams& p, const MembershipGenome& genome, const fuzzy::FlcSpec& start)
    : threads_(p.threads), genome_(genome), ga_(p, space_of(genome), genome.encode(start)) {}

GenerationStats Ga::step(const Fitness& fitness) {
  return ga_.step([&](const std::vector<Genes>& population, int generation) {
    std::vector<double> f(population.size());
    parallel_for(population.size(), threads_,
                 [&](size_t i) { f[i] = fitness(genome_.decode(population[i]), generation); });
    return f;
  });
}

GenerationStats Ga::step_batch(const FlcBatchFitness& fitness) {
  return ga_.step([&](const std::vector<Genes>& population, int generation) {
    std::vector<fuzzy::FlcSpec> flcs;
    flcs.reserve(population.size());
    for (const Genes& g : population)
      flcs.push_back(genome_.decode(g));
    return fitness(flcs, generation);
  });
}

}  // namespace quadfuzz::learning
