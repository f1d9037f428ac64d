#pragma once
// how an episode ended: the names datasets, drive summaries and reports use.
// The rule that picks one from a step's events is pipelines::episode_end()
// (tcva/pipelines/episode.h); the learner reads is_crash() to know which
// labels stay on after the end.
#include <string_view>

namespace tcva::dataset {

// the events that end an episode, in precedence order: when one step raises
// several, the first wins. Collision and out_of_bounds are crashes (the
// world's edge is a wall): after a crash the vehicle stays crashed.
enum class EpisodeEnd { collision, out_of_bounds, flipped, stuck };

inline const char* end_name(EpisodeEnd e) {
  switch (e) {
    case EpisodeEnd::collision: return "collision";
    case EpisodeEnd::out_of_bounds: return "out_of_bounds";
    case EpisodeEnd::flipped: return "flipped";
    case EpisodeEnd::stuck: return "stuck";
  }
  return "unknown";
}

// true for the end names after which the vehicle stays crashed
inline bool is_crash(std::string_view end) { return end == "collision" || end == "out_of_bounds"; }

// the names of episodes no event ended
inline constexpr const char* kTimeLimit = "time_limit";  // the episode's time ran out
inline constexpr const char* kBudget = "budget";         // collection's sample budget ran out
inline constexpr const char* kGoal = "goal";             // the goal was reached (drive)

}  // namespace tcva::dataset
