#pragma once
// who drives in an experiment: the experiment plan (experiment_plan.h) makes
// a drive of each, which the drive jobs run and the drive and hill tables
// show. A driver is a reference policy of experiment.references, or a model of a type and training seed, trained on a
// share of the data (experiment.drive_fractions), driving under a lock rule
// (experiment.model_locks); its drive folder is drive/<world>/<who>/.
#include <cstdint>
#include <string>
#include <vector>

#include "tcva/pipelines/config.h"
#include "tcva/pipelines/run_folder.h"

namespace tcva::pipelines {

struct Driver {
  std::string who;    // a reference's name, or driver_name(type, seed, share, lock)
  std::string label;  // as the tables name it
  std::string type;   // the model type, or the reference's name
  std::uint64_t seed = 0;
  double share = 1.0;
  DriveLock lock = DriveLock::policy;
  bool model = false;
};

inline Driver reference_driver(Reference r) {
  const std::string name = schema::name_of(r);
  return {name, model_label(name), name, 0, 1.0, DriveLock::policy, false};
}

// a model's driver; its label names the type alone (tables that show several
// shares or lock rules add them: driver_label)
inline Driver model_driver(const std::string& type, std::uint64_t seed, double share = 1.0, DriveLock lock = DriveLock::policy) {
  return {driver_name(type, seed, share, lock), model_label(type), type, seed, share, lock, true};
}

// a model driver's label with its share of the data and its lock rule when they are not the defaults
inline std::string driver_label(const Driver& d) {
  if (!d.model) return d.label;
  return d.label + (d.share < 1.0 ? fmt::format(", {:g} % data", 100 * d.share) : "") + (d.lock == DriveLock::policy ? "" : ", lock " + schema::name_of(d.lock));
}

// the shares of the data whose models drive: the whole set, then experiment.drive_fractions
inline std::vector<double> drive_shares(const ExperimentConfig& ex) {
  std::vector<double> shares{1.0};
  shares.insert(shares.end(), ex.drive_fractions.begin(), ex.drive_fractions.end());
  return shares;
}

// every model driver of the experiment: per seed of drive_seeds, share, lock rule and type, in that order
inline std::vector<Driver> model_drivers(const ExperimentConfig& ex) {
  std::vector<Driver> d;
  for (auto seed : ex.drive_seeds)
    for (double share : drive_shares(ex))
      for (DriveLock lock : ex.model_locks)
        for (const auto& type : ex.models) d.push_back(model_driver(type, seed, share, lock));
  return d;
}

}  // namespace tcva::pipelines
