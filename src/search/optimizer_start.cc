// An NLopt optimiser driven one point at a time (see optimizer_start.h).
#include "search/optimizer_start.h"

#include <algorithm>
#include <nlopt.hpp>
#include <stdexcept>

namespace aquasim::search {
namespace {

nlopt::algorithm AlgorithmOf(config::MinimizeConfig::Method method) {
  switch (method) {
    case config::MinimizeConfig::Method::kCobyla:
      return nlopt::LN_COBYLA;
    case config::MinimizeConfig::Method::kSubplex:
      return nlopt::LN_SBPLX;
    case config::MinimizeConfig::Method::kNelderMead:
      return nlopt::LN_NELDERMEAD;
    case config::MinimizeConfig::Method::kBobyqa:
      return nlopt::LN_BOBYQA;
  }
  return nlopt::LN_COBYLA;
}

const char* ResultText(nlopt::result result) {
  switch (result) {
    case nlopt::XTOL_REACHED:
      return "the step fell below the tolerance";
    case nlopt::FTOL_REACHED:
      return "the objective stopped improving";
    case nlopt::MAXEVAL_REACHED:
      return "the evaluation budget was spent";
    case nlopt::STOPVAL_REACHED:
      return "the objective reached its stop value";
    default:
      return "NLopt ended";
  }
}

// The unit-cube optimiser of the method, its stopping rules set.
nlopt::opt MakeOptimizer(const config::MinimizeConfig& config, unsigned n, bool constrained) {
  const nlopt::algorithm local = AlgorithmOf(config.method);
  const bool lagrangian = constrained && local != nlopt::LN_COBYLA;
  nlopt::opt opt(lagrangian ? nlopt::LN_AUGLAG : local, n);
  if (lagrangian) {
    nlopt::opt inner(local, n);
    inner.set_xtol_abs(config.tolerance);
    inner.set_initial_step(0.2);
    opt.set_local_optimizer(inner);
  }
  opt.set_lower_bounds(std::vector<double>(n, 0.0));
  opt.set_upper_bounds(std::vector<double>(n, 1.0));
  opt.set_xtol_abs(config.tolerance);
  opt.set_maxeval(config.budget);
  opt.set_initial_step(0.2);
  return opt;
}

}  // namespace

OptimizerStart::OptimizerStart(const config::SearchSpec& spec, Point start)
    : spec_(spec), start_(std::move(start)) {
  for (std::size_t i = 0; i < spec.constraints.size(); ++i) constraint_data_.push_back({this, i});
  thread_ = std::thread([this] { Main(); });
}

OptimizerStart::~OptimizerStart() {
  {
    const std::lock_guard<std::mutex> lock(mutex_);
    abort_ = true;
  }
  changed_.notify_all();
  thread_.join();
}

void OptimizerStart::Main() {
  std::string outcome;
  try {
    const auto n = static_cast<unsigned>(start_.size());
    nlopt::opt opt = MakeOptimizer(spec_.config, n, !spec_.constraints.empty());
    opt.set_min_objective(&OptimizerStart::Objective, this);
    for (ConstraintData& data : constraint_data_) {
      opt.add_inequality_constraint(&OptimizerStart::Constraint, &data, 0.0);
    }
    std::vector<double> u = start_;
    double f = 0.0;
    outcome = ResultText(opt.optimize(u, f));
  } catch (const nlopt::roundoff_limited&) {
    outcome = "NLopt stopped: round-off limited progress";
  } catch (const nlopt::forced_stop&) {
    outcome = "abandoned";
  } catch (const std::exception& e) {
    outcome = std::string("NLopt failed: ") + e.what();
  }
  const std::lock_guard<std::mutex> lock(mutex_);
  outcome_ = outcome;
  state_ = State::kEnded;
  changed_.notify_all();
}

const PointValues& OptimizerStart::At(const Point& given) {
  Point u = given;
  for (double& x : u) x = std::clamp(x, 0.0, 1.0);
  std::unique_lock<std::mutex> lock(mutex_);
  const auto known = known_.find(u);
  if (known != known_.end()) return known->second;
  asked_ = u;
  state_ = State::kAsking;
  changed_.notify_all();
  changed_.wait(lock, [&] { return state_ == State::kAnswered || abort_; });
  if (abort_) throw nlopt::forced_stop();
  state_ = State::kThinking;
  return known_.emplace(u, answer_).first->second;
}

double OptimizerStart::Objective(unsigned n, const double* u, double* gradient, void* data) {
  (void)gradient;  // derivative-free methods ask for none
  auto* self = static_cast<OptimizerStart*>(data);
  return self->At(Point(u, u + n)).objective;
}

double OptimizerStart::Constraint(unsigned n, const double* u, double* gradient, void* data) {
  (void)gradient;
  const auto* constraint = static_cast<const ConstraintData*>(data);
  return constraint->start->At(Point(u, u + n)).excess[constraint->index];
}

bool OptimizerStart::Next(Point& u) {
  std::unique_lock<std::mutex> lock(mutex_);
  changed_.wait(lock, [&] { return state_ == State::kAsking || state_ == State::kEnded; });
  if (state_ == State::kEnded) return false;
  u = asked_;
  return true;
}

void OptimizerStart::Tell(const PointValues& values) {
  {
    const std::lock_guard<std::mutex> lock(mutex_);
    answer_ = values;
    state_ = State::kAnswered;
  }
  changed_.notify_all();
}

}  // namespace aquasim::search
