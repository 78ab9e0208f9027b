// Per-run metrics: a model observes its own run tick by tick (at the control
// rate, independent of the output sampling) and reports one row of run-level
// metrics and a table of per-item metrics (per move, per leg, ...).
#pragma once

#include <limits>
#include <memory>
#include <string>
#include <utility>
#include <vector>

#include "sim/hybrid_model.h"

namespace aquasim::sim {

struct MetricColumn {
  MetricColumn() = default;
  MetricColumn(std::string name_, std::string unit_, std::string description_,
               std::string nan_when_ = {})
      : name(std::move(name_)),
        unit(std::move(unit_)),
        description(std::move(description_)),
        nan_when(std::move(nan_when_)) {}

  std::string name;
  std::string unit;  // "1" for dimensionless
  std::string description;
  std::string nan_when;  // when it is NaN (empty: never), for docs/signals.md
};

// A metric's column in its row (the run's, or an item's), as declaring it
// returned it: the part that declared it writes `row[slot.index]`.
struct MetricSlot {
  int index = -1;
};

// A row written by the slots its columns' declarations returned:
// `SlotWriter row(metrics.run); row[at.peak_current] = value;`.
class SlotWriter {
 public:
  explicit SlotWriter(std::vector<double>& row) : row_(row) {}
  double& operator[](MetricSlot slot) const { return row_[static_cast<std::size_t>(slot.index)]; }

 private:
  std::vector<double>& row_;
};

// The metrics a model reports: run columns, and an item table.
struct MetricsLayout {
  std::vector<MetricColumn> run;
  std::string item_table;  // e.g. "move_metrics"
  std::string item_name;   // e.g. "move"
  std::vector<MetricColumn> item;
  // The signals the metrics read (checked against the model's when an
  // experiment is loaded).
  std::vector<std::string> signals;

  // Declares a run column or an item column; returns its slot.
  MetricSlot AddRun(MetricColumn column) {
    run.push_back(std::move(column));
    return {static_cast<int>(run.size()) - 1};
  }
  MetricSlot AddItem(MetricColumn column) {
    item.push_back(std::move(column));
    return {static_cast<int>(item.size()) - 1};
  }
};

struct RunMetrics {
  // Rows of `layout`'s sizes, every value NaN until a part writes its slot.
  static RunMetrics Rows(const MetricsLayout& layout, std::size_t items);
  std::vector<double> run;                 // one value per layout.run column
  std::vector<std::vector<double>> items;  // one row per item, layout.item columns
  // What a run that ended ok did that its numbers should be read with
  // (feet chattering, support lost, drivers clipping...), each with its
  // reason; the /runs table's `warnings`.
  std::vector<std::string> warnings;
};

inline RunMetrics RunMetrics::Rows(const MetricsLayout& layout, std::size_t items) {
  constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
  RunMetrics rows;
  rows.run.assign(layout.run.size(), kNaN);
  rows.items.assign(items, std::vector<double>(layout.item.size(), kNaN));
  return rows;
}

// A run's warnings as one line, "; " between them ("" for none).
inline std::string WarningsText(const std::vector<std::string>& warnings) {
  std::string text;
  for (const std::string& warning : warnings) text += (text.empty() ? "" : "; ") + warning;
  return text;
}

class MetricsObserver {
 public:
  virtual ~MetricsObserver() = default;
  // After the controller tick at time t: all outputs (model.Channels()
  // order) and the events that tick emitted.
  virtual void OnTick(double t, const double* outputs, const Event* events,
                      std::size_t event_count) = 0;
  virtual RunMetrics Finish() = 0;
};

}  // namespace aquasim::sim
