// One start of a minimisation: an NLopt optimiser on its own thread whose
// objective and constraints wait for the search to run the point asked for
// (minimization.h). Values at a point already evaluated are reused, so a
// point NLopt asks for twice is run once.
#pragma once

#include <condition_variable>
#include <map>
#include <mutex>
#include <string>
#include <thread>
#include <vector>

#include "config/search_spec.h"
#include "search/search.h"

namespace aquasim::search {

// What the optimiser gets back for a point: the objective, and each
// constraint's excess (<= 0 when it holds).
struct PointValues {
  double objective = 0.0;
  std::vector<double> excess;
};

class OptimizerStart {
 public:
  // `start` in the unit cube.
  OptimizerStart(const config::SearchSpec& spec, Point start);
  OptimizerStart(const OptimizerStart&) = delete;
  OptimizerStart& operator=(const OptimizerStart&) = delete;
  // Stops the optimiser (if still going) and joins its thread.
  ~OptimizerStart();

  // Waits until the optimiser asks for a point (true: `u` is it, in the
  // unit cube) or has ended (false).
  bool Next(Point& u);
  // The values at the point Next gave.
  void Tell(const PointValues& values);
  // How it ended (after Next returned false).
  const std::string& outcome() const { return outcome_; }

 private:
  enum class State { kThinking, kAsking, kAnswered, kEnded };
  void Main();
  // On the optimiser's thread: the values at `u`, run if new.
  const PointValues& At(const Point& u);
  static double Objective(unsigned n, const double* u, double* gradient, void* data);
  static double Constraint(unsigned n, const double* u, double* gradient, void* data);

  const config::SearchSpec& spec_;
  Point start_;
  std::mutex mutex_;
  std::condition_variable changed_;
  State state_ = State::kThinking;
  bool abort_ = false;
  Point asked_;
  PointValues answer_;
  std::map<Point, PointValues> known_;
  std::string outcome_;
  struct ConstraintData {
    OptimizerStart* start;
    std::size_t index;
  };
  std::vector<ConstraintData> constraint_data_;
  std::thread thread_;
};

}  // namespace aquasim::search
