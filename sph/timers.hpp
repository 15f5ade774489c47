#pragma once
// The stages of the target's step, declared once (Stage, kStageTable: name, and the effect that runs
// it), and the wall time and call count of each.
#include <omp.h>

#include <array>
#include <cstddef>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "bytes/byte_stream.hpp"
#include "sph/effect.hpp"

namespace grit::sph {

// In pipeline order.
enum class Stage {
  neighbour_search,
  mls_density,
  equation_of_state,
  kernel_gradient_correction,
  artificial_stress,
  momentum,
  gravity,
  continuum_rates,
  viscosity_switch,
  integration,
  deviatoric_stress,
  plasticity,
  adiabatic_heating,
  damage,
};

struct StageInfo {
  Stage stage;
  std::string_view name;         // in summary.json's time_per_stage_s, the bench and the demo
  std::optional<Effect> effect;  // the effect that runs it (viscosity_switch: with a switch other than
                                 // none); none: every step runs it
};

// Index-aligned with Stage.
inline constexpr StageInfo kStageTable[] = {
    {Stage::neighbour_search, "neighbour_search", std::nullopt},
    {Stage::mls_density, "mls_density", Effect::mls_density},
    {Stage::equation_of_state, "equation_of_state", std::nullopt},
    {Stage::kernel_gradient_correction, "kernel_gradient_correction", Effect::kernel_gradient_correction},
    {Stage::artificial_stress, "artificial_stress", Effect::artificial_stress},
    {Stage::momentum, "momentum", std::nullopt},
    {Stage::gravity, "gravity", Effect::gravity},
    {Stage::continuum_rates, "continuum_rates", std::nullopt},
    {Stage::viscosity_switch, "viscosity_switch", Effect::artificial_viscosity},
    {Stage::integration, "integration", std::nullopt},
    {Stage::deviatoric_stress, "deviatoric_stress", Effect::elasticity},
    {Stage::plasticity, "plasticity", Effect::plasticity},
    {Stage::adiabatic_heating, "adiabatic_heating", Effect::thermal_softening},
    {Stage::damage, "damage", Effect::damage},
};
inline constexpr std::size_t kStageCount = std::size(kStageTable);
static_assert([] {
  for (std::size_t k = 0; k < kStageCount; ++k)
    if (static_cast<std::size_t>(kStageTable[k].stage) != k) return false;
  return true;
}(), "kStageTable's rows must follow Stage's order");

class Timers {
 public:
  struct Entry {
    std::string name;
    double seconds = 0.0;
    long calls = 0;
  };

  // Runs f and charges its wall time to the stage.
  template <class F>
  void time(Stage stage, F&& f) {
    Slot& slot = slots_[static_cast<std::size_t>(stage)];
    const double t0 = omp_get_wtime();
    f();
    slot.seconds += omp_get_wtime() - t0;
    ++slot.calls;
  }

  // The stages that ran, in pipeline order.
  std::vector<Entry> entries() const {
    std::vector<Entry> out;
    for (std::size_t k = 0; k < kStageCount; ++k)
      if (slots_[k].calls > 0) out.push_back({std::string(kStageTable[k].name), slots_[k].seconds, slots_[k].calls});
    return out;
  }
  long calls(Stage stage) const { return slots_[static_cast<std::size_t>(stage)].calls; }
  long calls(std::string_view name) const {
    for (std::size_t k = 0; k < kStageCount; ++k)
      if (kStageTable[k].name == name) return slots_[k].calls;
    return 0;
  }
  double total_seconds() const {
    double s = 0.0;
    for (const Slot& slot : slots_) s += slot.seconds;
    return s;
  }

  // For checkpoints: a resumed run's stage times go on from the checkpoint's, as its steps do. One
  // member per stage, named by kStageTable, so a table that changed is refused, never misread.
  template <class Self, class F>
  static void for_each_field(Self& t, F&& f) {
    for (std::size_t k = 0; k < kStageCount; ++k) f(kStageTable[k].name.data(), t.slots_[k]);
  }
  void write(bytes::ByteWriter& out) const { bytes::write_members(out, *this); }
  void read(bytes::ByteReader& in) { *this = bytes::read_members<Timers>(in, "the stage timer list"); }

 private:
  struct Slot {
    double seconds = 0.0;
    long calls = 0;
  };
  std::array<Slot, kStageCount> slots_{};
};

}  // namespace grit::sph
