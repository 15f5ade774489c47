#include "coupling/contact_model.hpp"

#include <cmath>
#include <stdexcept>
#include <string>

namespace grit::coupling {

namespace {

void require(bool ok, const char* key, double value, const char* accepted) {
  if (!ok)
    throw std::invalid_argument(std::string("contact.") + key + " = " + std::to_string(value) +
                                ": accepted " + accepted);
}

}  // namespace

ContactLaw parse_contact_law(const std::string& name) {
  if (name == "penalty") return ContactLaw::penalty;
  if (name == "kinematic") return ContactLaw::kinematic;
  throw std::invalid_argument("contact.law: '" + name + "' is not one of \"penalty\", \"kinematic\"");
}

void ContactModel::validate() const {
  require(std::isfinite(distance_ratio) && distance_ratio > 0.0 && distance_ratio <= 2.0, "distance_ratio",
          distance_ratio, "0 < distance_ratio <= 2 (r_c / dx)");
  require(std::isfinite(stiffness_factor) && stiffness_factor > 0.0 && stiffness_factor <= 100.0,
          "stiffness_factor", stiffness_factor, "0 < stiffness_factor <= 100");
  require(damping_ratio >= 0.0 && damping_ratio <= 2.0, "damping_ratio", damping_ratio, "0 <= damping_ratio <= 2");
  require(friction_coefficient >= 0.0 && friction_coefficient <= 2.0, "friction_coefficient", friction_coefficient,
          "0 <= friction_coefficient <= 2");
  require(tangential_stiffness_ratio > 0.0 && tangential_stiffness_ratio <= 1.0, "tangential_stiffness_ratio",
          tangential_stiffness_ratio, "0 < tangential_stiffness_ratio <= 1");
  require(time_step_factor > 0.0 && time_step_factor <= 0.5, "time_step_factor", time_step_factor,
          "0 < time_step_factor <= 0.5 (leap-frog is unstable above 2 sqrt(m/k))");
}

}  // namespace grit::coupling
