#pragma once
// `tcva run` as a graph of jobs (private to pipelines). Every unit of a run
// (the worlds, a set of shards of a world, a model's training, one of its
// evaluations, a block of a drive's episodes, a tuning, the report) is a Job
// with an ID, the IDs it needs first, a key (the digest of its inputs, read
// when they exist) and its work. A serial `tcva run` runs them in order;
// `--job ID` runs one, in any process on any host that sees the run folder.
//
// In the run folder's stages/: <id>.done holds the key a job was done with
// (written by rename after its outputs, so it is the job's publication),
// <id>.claim who is doing it (tcva/base/claim.h), <id>.seconds its seconds of
// work, <id>.failed the error that ended its last attempt.
#include <chrono>
#include <filesystem>
#include <functional>
#include <map>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "tcva/base/error.h"
#include "tcva/pipelines/config.h"
#include "tcva/pipelines/experiment_plan.h"
#include "tcva/pipelines/loop/worlds.h"
#include "tcva/pipelines/run_folder.h"

namespace tcva::pipelines {

// the phases of a run, in order: a job needs only jobs of earlier phases, so a
// scheduler can run each phase as one array of independent tasks
inline const std::vector<std::string> kPhases = {"worlds", "collect",     "dataset",     "train", "evaluate", "drive",
                                                 "drive_merge", "tune", "tuned_drive", "tuned_drive_merge", "report"};

struct Job {
  std::string id;
  std::string phase;              // one of kPhases
  std::vector<std::string> deps;  // IDs of jobs that must be done first
  // the digest of everything the job's result depends on; throws NotReady
  // when an input is missing
  std::function<std::string()> key;
  std::function<void()> work;
  std::string covered_by = {};  // a job whose being done makes this one done too (a drive's merge, for its blocks)
  // whether what the job made is still whole (empty: always); a job whose
  // outputs were damaged since (a truncated shard) is not done, and is run again
  std::function<bool()> intact = {};
};

// what every job of a run shares: the config, the folder, the experiment's
// plan, the worlds (loaded from the folder on first use, with the friction
// sweep's copies made in memory)
class RunContext {
 public:
  RunContext(const LoadedConfig& lc, RunFolder rf);
  const LoadedConfig& loaded;
  const TcvaConfig& config;
  const RunFolder folder;
  const ExperimentPlan plan;  // the jobs' entries: each job's lambdas hold references into it
  std::string world_key;    // the worlds' settings
  std::string collect_key;  // ... and every collected world's
  // the lock networks' own data (lock_data), when a planned training reads it:
  // what collects it and its key (empty otherwise)
  std::optional<TcvaConfig> lock_collect;
  std::string lock_collect_key;
  // the key of the data a training reads (its collect_job's)
  const std::string& data_key(const PlannedTraining& t) const { return t.reads_lock_data() ? lock_collect_key : collect_key; }
  const std::vector<NamedWorld>& worlds();

 private:
  std::optional<std::vector<NamedWorld>> worlds_;
};

class JobGraph {
 public:
  // checks that the ID is new, its deps exist and come from earlier phases
  Job& add(Job job);
  const std::vector<Job>& jobs() const { return jobs_; }
  const Job& at(const std::string& id) const;
  const Job* find(const std::string& id) const;

 private:
  std::vector<Job> jobs_;
  std::map<std::string, std::size_t> index_;
};

// what a scheduler gives each job of a phase
const JobResources& phase_resources(const ClusterConfig& cluster, const std::string& phase);

// the whole run's jobs in dependency order (run.cpp; the drive and tune jobs from run_drive.cpp)
JobGraph plan_jobs(const std::shared_ptr<RunContext>& context);
void add_drive_jobs(const std::shared_ptr<RunContext>& context, JobGraph& graph);

// a run folder's stamps, timings and claims
class JobFolder {
 public:
  explicit JobFolder(std::filesystem::path run_dir) : dir_(std::move(run_dir)) {}
  std::filesystem::path file(const std::string& id, const char* ext) const { return dir_ / "stages" / (id + ext); }
  std::string stamp(const std::string& id) const;  // "" when never done
  // the job's key when its inputs are there, and whether its stamp holds that key
  bool done(const Job& job) const;
  // ... or the job that covers it is (a drive's blocks once the drive is merged: cutting a drive later redoes nothing)
  bool done(const Job& job, const JobGraph& graph) const;
  // what a job is now: done, running (a live claim; `detail` names the host
  // and pid), failed (its last attempt; `detail` the error's first line) or todo
  struct State {
    std::string name, detail;
  };
  State state(const Job& job, const JobGraph& graph, std::chrono::duration<double> stale_after) const;
  // timing.json: every stages/<id>.seconds
  void write_timing() const;
  const std::filesystem::path& dir() const { return dir_; }

 private:
  std::filesystem::path dir_;
};

enum class JobOutcome { ran, up_to_date, busy };

struct JobRunOptions {
  std::chrono::duration<double> stale_after{120.0};
  // a job whose deps are not done: wait for them (while some process has
  // them in hand, or for a minute or stale_after for one to take them up)
  // instead of failing with NotReady; a failed dep fails this job too
  bool wait = false;
  bool force = false;  // run even when up to date
};

// one job: waits for or checks its deps, claims it, runs it, publishes its
// stamp; `busy` when another live process has it in hand
JobOutcome run_job(const JobGraph& graph, const Job& job, const JobFolder& folder, const JobRunOptions& options);

// the deps of a job that are not done, each as "<id>" or "<id> (failed: ...)" / "(running on host pid N)"
std::vector<std::string> missing_deps(const JobGraph& graph, const Job& job, const JobFolder& folder,
                                      std::chrono::duration<double> stale_after);

}  // namespace tcva::pipelines
