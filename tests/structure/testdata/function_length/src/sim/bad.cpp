// Planted for the function-length test: each function here is longer than 80 lines.
#include <string>
#include <vector>

namespace planted {

// 90 lines, counted from the template line to the closing brace
template <typename T>
T longFunction(const std::vector<T>& samples_recorded_during_the_run, double time_step_in_seconds,
               int steps) {
  T total{};
  total += samples_recorded_during_the_run[steps % 3] * time_step_in_seconds;
  total += samples_recorded_during_the_run[steps % 3] * time_step_in_seconds;
  total += samples_recorded_during_the_run[steps % 3] * time_step_in_seconds;
  total += samples_recorded_during_the_run[steps % 3] * time_step_in_seconds;
  total += samples_recorded_during_the_run[steps % 3] * time_step_in_seconds;
  total += samples_recorded_during_the_run[steps % 3] * time_step_in_seconds;
  total += samples_recorded_during_the_run[steps % 3] * time_step_in_seconds;
  total += samples_recorded_during_the_run[steps % 3] * time_step_in_seconds;
  total += samples_recorded_during_the_run[steps % 3] * time_step_in_seconds;
  total += samples_recorded_during_the_run[steps % 3] * time_step_in_seconds;
  total += samples_recorded_during_the_run[steps % 3] * time_step_in_seconds;
  total += samples_recorded_during_the_run[steps % 3] * time_step_in_seconds;
  total += samples_recorded_during_the_run[steps % 3] * time_step_in_seconds;
  total += samples_recorded_during_the_run[steps % 3] * time_step_in_seconds;
  total += samples_recorded_during_the_run[steps % 3] * time_step_in_seconds;
  total += samples_recorded_during_the_run[steps % 3] * time_step_in_seconds;
  total += samples_recorded_during_the_run[steps % 3] * time_step_in_seconds;
  total += samples_recorded_during_the_run[steps % 3] * time_step_in_seconds;
  total += samples_recorded_during_the_run[steps % 3] * time_step_in_seconds;
  total += samples_recorded_during_the_run[steps % 3] * time_step_in_seconds;
  total += samples_recorded_during_the_run[steps % 3] * time_step_in_seconds;
  total += samples_recorded_during_the_run[steps % 3] * time_step_in_seconds;
  total += samples_recorded_during_the_run[steps % 3] * time_step_in_seconds;
  total += samples_recorded_during_the_run[steps % 3] * time_step_in_seconds;
  total += samples_recorded_during_the_run[steps % 3] * time_step_in_seconds;
  total += samples_recorded_during_the_run[steps % 3] * time_step_in_seconds;
  total += samples_recorded_during_the_run[steps % 3] * time_step_in_seconds;
  total += samples_recorded_during_the_run[steps % 3] * time_step_in_seconds;
  total += samples_recorded_during_the_run[steps % 3] * time_step_in_seconds;
  total += samples_recorded_during_the_run[steps % 3] * time_step_in_seconds;
  total += samples_recorded_during_the_run[steps % 3] * time_step_in_seconds;
  total += samples_recorded_during_the_run[steps % 3] * time_step_in_seconds;
  total += samples_recorded_during_the_run[steps % 3] * time_step_in_seconds;
  total += samples_recorded_during_the_run[steps % 3] * time_step_in_seconds;
  total += samples_recorded_during_the_run[steps % 3] * time_step_in_seconds;
  total += samples_recorded_during_the_run[steps % 3] * time_step_in_seconds;
  total += samples_recorded_during_the_run[steps % 3] * time_step_in_seconds;
  total += samples_recorded_during_the_run[steps % 3] * time_step_in_seconds;
  total += samples_recorded_during_the_run[steps % 3] * time_step_in_seconds;
  total += samples_recorded_during_the_run[steps % 3] * time_step_in_seconds;
  total += samples_recorded_during_the_run[steps % 3] * time_step_in_seconds;
  total += samples_recorded_during_the_run[steps % 3] * time_step_in_seconds;
  total += samples_recorded_during_the_run[steps % 3] * time_step_in_seconds;
  total += samples_recorded_during_the_run[steps % 3] * time_step_in_seconds;
  total += samples_recorded_during_the_run[steps % 3] * time_step_in_seconds;
  total += samples_recorded_during_the_run[steps % 3] * time_step_in_seconds;
  total += samples_recorded_during_the_run[steps % 3] * time_step_in_seconds;
  total += samples_recorded_during_the_run[steps % 3] * time_step_in_seconds;
  total += samples_recorded_during_the_run[steps % 3] * time_step_in_seconds;
  total += samples_recorded_during_the_run[steps % 3] * time_step_in_seconds;
  total += samples_recorded_during_the_run[steps % 3] * time_step_in_seconds;
  total += samples_recorded_during_the_run[steps % 3] * time_step_in_seconds;
  total += samples_recorded_during_the_run[steps % 3] * time_step_in_seconds;
  total += samples_recorded_during_the_run[steps % 3] * time_step_in_seconds;
  total += samples_recorded_during_the_run[steps % 3] * time_step_in_seconds;
  total += samples_recorded_during_the_run[steps % 3] * time_step_in_seconds;
  total += samples_recorded_during_the_run[steps % 3] * time_step_in_seconds;
  total += samples_recorded_during_the_run[steps % 3] * time_step_in_seconds;
  total += samples_recorded_during_the_run[steps % 3] * time_step_in_seconds;
  total += samples_recorded_during_the_run[steps % 3] * time_step_in_seconds;
  total += samples_recorded_during_the_run[steps % 3] * time_step_in_seconds;
  total += samples_recorded_during_the_run[steps % 3] * time_step_in_seconds;
  total += samples_recorded_during_the_run[steps % 3] * time_step_in_seconds;
  total += samples_recorded_during_the_run[steps % 3] * time_step_in_seconds;
  total += samples_recorded_during_the_run[steps % 3] * time_step_in_seconds;
  total += samples_recorded_during_the_run[steps % 3] * time_step_in_seconds;
  total += samples_recorded_during_the_run[steps % 3] * time_step_in_seconds;
  total += samples_recorded_during_the_run[steps % 3] * time_step_in_seconds;
  total += samples_recorded_during_the_run[steps % 3] * time_step_in_seconds;
  total += samples_recorded_during_the_run[steps % 3] * time_step_in_seconds;
  total += samples_recorded_during_the_run[steps % 3] * time_step_in_seconds;
  total += samples_recorded_during_the_run[steps % 3] * time_step_in_seconds;
  total += samples_recorded_during_the_run[steps % 3] * time_step_in_seconds;
  total += samples_recorded_during_the_run[steps % 3] * time_step_in_seconds;
  total += samples_recorded_during_the_run[steps % 3] * time_step_in_seconds;
  total += samples_recorded_during_the_run[steps % 3] * time_step_in_seconds;
  total += samples_recorded_during_the_run[steps % 3] * time_step_in_seconds;
  total += samples_recorded_during_the_run[steps % 3] * time_step_in_seconds;
  total += samples_recorded_during_the_run[steps % 3] * time_step_in_seconds;
  total += samples_recorded_during_the_run[steps % 3] * time_step_in_seconds;
  total += samples_recorded_during_the_run[steps % 3] * time_step_in_seconds;
  total += samples_recorded_during_the_run[steps % 3] * time_step_in_seconds;
  total += samples_recorded_during_the_run[steps % 3] * time_step_in_seconds;
  total += samples_recorded_during_the_run[steps % 3] * time_step_in_seconds;
  return total;
}

class Mixer {
 public:
  Mixer(int channel_count_requested_by_the_scenario, double master_gain_from_settings);

 private:
  int channels_;
  std::vector<double> gains_;
  std::string label_;
};

// 81 lines, one over the limit, with a braced member in its initialiser list
Mixer::Mixer(int channel_count_requested_by_the_scenario, double master_gain_from_settings)
    : channels_(channel_count_requested_by_the_scenario),
      gains_{master_gain_from_settings, master_gain_from_settings * 0.5},
      label_("a mixer with a label long enough to wrap") {
  gains_.push_back(channels_ * 0.5);
  gains_.push_back(channels_ * 0.5);
  gains_.push_back(channels_ * 0.5);
  gains_.push_back(channels_ * 0.5);
  gains_.push_back(channels_ * 0.5);
  gains_.push_back(channels_ * 0.5);
  gains_.push_back(channels_ * 0.5);
  gains_.push_back(channels_ * 0.5);
  gains_.push_back(channels_ * 0.5);
  gains_.push_back(channels_ * 0.5);
  gains_.push_back(channels_ * 0.5);
  gains_.push_back(channels_ * 0.5);
  gains_.push_back(channels_ * 0.5);
  gains_.push_back(channels_ * 0.5);
  gains_.push_back(channels_ * 0.5);
  gains_.push_back(channels_ * 0.5);
  gains_.push_back(channels_ * 0.5);
  gains_.push_back(channels_ * 0.5);
  gains_.push_back(channels_ * 0.5);
  gains_.push_back(channels_ * 0.5);
  gains_.push_back(channels_ * 0.5);
  gains_.push_back(channels_ * 0.5);
  gains_.push_back(channels_ * 0.5);
  gains_.push_back(channels_ * 0.5);
  gains_.push_back(channels_ * 0.5);
  gains_.push_back(channels_ * 0.5);
  gains_.push_back(channels_ * 0.5);
  gains_.push_back(channels_ * 0.5);
  gains_.push_back(channels_ * 0.5);
  gains_.push_back(channels_ * 0.5);
  gains_.push_back(channels_ * 0.5);
  gains_.push_back(channels_ * 0.5);
  gains_.push_back(channels_ * 0.5);
  gains_.push_back(channels_ * 0.5);
  gains_.push_back(channels_ * 0.5);
  gains_.push_back(channels_ * 0.5);
  gains_.push_back(channels_ * 0.5);
  gains_.push_back(channels_ * 0.5);
  gains_.push_back(channels_ * 0.5);
  gains_.push_back(channels_ * 0.5);
  gains_.push_back(channels_ * 0.5);
  gains_.push_back(channels_ * 0.5);
  gains_.push_back(channels_ * 0.5);
  gains_.push_back(channels_ * 0.5);
  gains_.push_back(channels_ * 0.5);
  gains_.push_back(channels_ * 0.5);
  gains_.push_back(channels_ * 0.5);
  gains_.push_back(channels_ * 0.5);
  gains_.push_back(channels_ * 0.5);
  gains_.push_back(channels_ * 0.5);
  gains_.push_back(channels_ * 0.5);
  gains_.push_back(channels_ * 0.5);
  gains_.push_back(channels_ * 0.5);
  gains_.push_back(channels_ * 0.5);
  gains_.push_back(channels_ * 0.5);
  gains_.push_back(channels_ * 0.5);
  gains_.push_back(channels_ * 0.5);
  gains_.push_back(channels_ * 0.5);
  gains_.push_back(channels_ * 0.5);
  gains_.push_back(channels_ * 0.5);
  gains_.push_back(channels_ * 0.5);
  gains_.push_back(channels_ * 0.5);
  gains_.push_back(channels_ * 0.5);
  gains_.push_back(channels_ * 0.5);
  gains_.push_back(channels_ * 0.5);
  gains_.push_back(channels_ * 0.5);
  gains_.push_back(channels_ * 0.5);
  gains_.push_back(channels_ * 0.5);
  gains_.push_back(channels_ * 0.5);
  gains_.push_back(channels_ * 0.5);
  gains_.push_back(channels_ * 0.5);
  gains_.push_back(channels_ * 0.5);
  gains_.push_back(channels_ * 0.5);
  gains_.push_back(channels_ * 0.5);
  gains_.push_back(channels_ * 0.5);
  gains_.push_back(channels_ * 0.5);
}

}  // namespace planted
