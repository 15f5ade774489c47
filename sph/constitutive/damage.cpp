#include "sph/constitutive/damage.hpp"

#include <cmath>
#include <limits>

#include "sph/constitutive/parameter_check.hpp"

namespace grit::sph {

void JohnsonCookDamage::validate() const {
  constexpr const char* model = "JohnsonCookDamage";
  detail::require_finite(model, "D1", D1);
  detail::require_finite(model, "D2", D2);
  detail::require_finite(model, "D3", D3);
  detail::require_finite(model, "D4", D4);
  detail::require_finite(model, "D5", D5);
  detail::require_positive(model, "reference_strain_rate", reference_strain_rate);
  if (D5 != 0.0) {
    detail::require_non_negative(model, "room_temperature", room_temperature);
    if (!(melt_temperature > room_temperature) || !std::isfinite(melt_temperature))
      detail::throw_bad_parameter(model, "melt_temperature", melt_temperature, "a finite value > room_temperature");
  }
  detail::require_positive(model, "minimum_failure_strain", minimum_failure_strain);
  if (softens() && !(fracture_energy > 0.0 && std::isfinite(fracture_energy)))
    detail::throw_bad_parameter(model, "fracture_energy", fracture_energy,
                                "a finite value > 0 (J/m^2) with evolution = fracture_energy");
  if (!(nonlocal_radius >= 0.0 && std::isfinite(nonlocal_radius)))
    detail::throw_bad_parameter(model, "nonlocal_radius", nonlocal_radius, "a finite value >= 0 (m; 0: local)");
  if (nonlocal_radius > 0.0 && !softens())
    detail::throw_bad_parameter(model, "nonlocal_radius", nonlocal_radius,
                                "0 with evolution = instant (the nonlocal criterion belongs to the fracture_energy law)");
  // -infinity switches the cutoff off; NaN is rejected.
  if (std::isnan(triaxiality_cutoff) || triaxiality_cutoff == std::numeric_limits<double>::infinity())
    detail::throw_bad_parameter(model, "triaxiality_cutoff", triaxiality_cutoff, "a finite value or -infinity");
  // The continuation starts from a positive fit value: a range that reaches past the fit's zero is no range.
  if (std::isnan(maximum_triaxiality) || !(maximum_triaxiality > triaxiality_cutoff) ||
      (std::isfinite(maximum_triaxiality) && !(D1 + D2 * std::exp(D3 * maximum_triaxiality) > 0.0)))
    detail::throw_bad_parameter(model, "maximum_triaxiality", maximum_triaxiality,
                                "a value > triaxiality_cutoff (or +infinity) at which D1 + D2 exp(D3 sigma*) > 0");
}

}  // namespace grit::sph
