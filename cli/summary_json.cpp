// summary.json, written and read through one member list (summary_members): each member is
// written and read under the same key, in the same order, by the same line. What a writer derives
// (rates, units, the ledger's closing errors) is written and not read; what older files lack is
// read where present.
#include <cmath>
#include <fstream>
#include <limits>
#include <sstream>

#include "cli/output/atomic_file.hpp"
#include "cli/output/error.hpp"
#include "cli/output/json_members.hpp"
#include "cli/output/json_reader.hpp"
#include "cli/output/json_writer.hpp"
#include "summary.hpp"

namespace grit::cli {

namespace {

using output::JsonMembers;
using output::JsonWriter;

// Writes the members summary_members walks.
class JsonOut {
 public:
  static constexpr bool reading = false;
  explicit JsonOut(JsonWriter& j) : j_(j) {}

  template <class T>
  void member(std::string_view key, const T& v) {
    j_.member(key, v);
  }
  void vector3(std::string_view key, const Eigen::Vector3d& v) {
    j_.key(key).begin_array();
    for (int k = 0; k < 3; ++k) j_.value(v[k]);
    j_.end_array();
  }
  void strings(std::string_view key, const std::vector<std::string>& v) {
    j_.key(key).begin_array();
    for (const auto& s : v) j_.value(s);
    j_.end_array();
  }
  // One of `names`, stored as the index `v`.
  template <class I, std::size_t N>
  void choice(std::string_view key, const I& v, const char* const (&names)[N]) {
    j_.member(key, names[static_cast<std::size_t>(v)]);
  }
  void number_map(std::string_view key, const std::vector<std::pair<std::string, double>>& v) {
    j_.key(key).begin_object();
    for (const auto& [name, value] : v) j_.member(name, value);
    j_.end_object();
  }
  // Written only: derived from the other members.
  template <class T>
  void derived(std::string_view key, const T& v) {
    j_.member(key, v);
  }
  void derived(std::string_view key, const Eigen::Vector3d& v) { vector3(key, v); }
  // A member that older files lack: written always, read where present.
  template <class T>
  void member_if_present(std::string_view key, const T& v) {
    j_.member(key, v);
  }
  // A nested object; f(io) walks its members.
  template <class F>
  void object(std::string_view key, F&& f) {
    j_.key(key).begin_object();
    f(*this);
    j_.end_object();
  }
  // Members written when `present` (read: present when the file holds `marker`).
  template <class F>
  void group(const bool& present, std::string_view /*marker*/, F&& f) {
    if (present) f();
  }
  template <class T, class F>
  void optional_object(std::string_view key, const std::optional<T>& v, F&& f) {
    if (v) object(key, [&](JsonOut& io) { f(io, *v); });
  }
  // An array of objects; f(io, element) walks each one's members. Not `required`: read where present.
  template <class T, class F>
  void objects(std::string_view key, const std::vector<T>& v, F&& f, bool /*required*/ = true) {
    j_.key(key).begin_array();
    for (const T& e : v) {
      j_.begin_object();
      f(*this, e);
      j_.end_object();
    }
    j_.end_array();
  }

 private:
  JsonWriter& j_;
};

// Reads them back, naming the file and the key path in every error (JsonMembers).
class JsonIn {
 public:
  static constexpr bool reading = true;
  explicit JsonIn(JsonMembers m) : m_(std::move(m)) {}

  void member(std::string_view key, std::string& v) { v = m_.string(key); }
  void member(std::string_view key, double& v) { v = m_.number(key); }
  void member(std::string_view key, bool& v) { v = m_.boolean(key); }
  template <std::integral I>
  void member(std::string_view key, I& v) {
    v = static_cast<I>(m_.whole_number(key, static_cast<double>(std::numeric_limits<I>::max())));
  }
  void vector3(std::string_view key, Eigen::Vector3d& v) {
    const std::vector<double> x = m_.numbers3(key);
    v = Eigen::Vector3d(x[0], x[1], x[2]);
  }
  void strings(std::string_view key, std::vector<std::string>& v) { v = m_.strings(key); }
  template <class I, std::size_t N>
  void choice(std::string_view key, I& v, const char* const (&names)[N]) {
    const std::string text = m_.string(key);
    std::string accepted;
    for (std::size_t k = 0; k < N; ++k) {
      if (text == names[k]) {
        v = static_cast<I>(k);
        return;
      }
      accepted += (k == 0 ? "\"" : k + 1 == N ? " or \"" : ", \"") + std::string(names[k]) + "\"";
    }
    m_.fail(m_.full(key), "expected " + accepted, m_.get(key));
  }
  void number_map(std::string_view key, std::vector<std::pair<std::string, double>>& v) {
    const JsonMembers o = m_.object(key);
    v.clear();
    for (const std::string& name : m_.get(key).keys()) v.emplace_back(name, o.number(name));
  }
  template <class T>
  void derived(std::string_view, const T&) {}
  template <class T>
  void member_if_present(std::string_view key, T& v) {
    if (m_.find(key)) member(key, v);
  }
  template <class F>
  void object(std::string_view key, F&& f) {
    JsonIn inner(m_.object(key));
    f(inner);
  }
  template <class F>
  void group(bool& present, std::string_view marker, F&& f) {
    present = m_.find(marker) != nullptr;
    if (present) f();
  }
  template <class T, class F>
  void optional_object(std::string_view key, std::optional<T>& v, F&& f) {
    if (!m_.find(key)) return;
    v.emplace();
    object(key, [&](JsonIn& io) { f(io, *v); });
  }
  template <class T, class F>
  void objects(std::string_view key, std::vector<T>& v, F&& f, bool required = true) {
    if (!required && !m_.find(key)) return;
    v.assign(m_.array(key).size(), T{});
    for (std::size_t k = 0; k < v.size(); ++k) {
      JsonIn element(m_.element(key, k));
      f(element, v[k]);
    }
  }
  const JsonMembers& members() const { return m_; }

 private:
  JsonMembers m_;
};

constexpr const char* kAxisNames[] = {"x", "y", "z"};
constexpr const char* kEndNames[] = {"lower", "upper"};

// The one member list of summary.json. S is Summary (reading) or const Summary (writing).
template <class Io, class S>
void summary_members(Io& io, S& s) {
  const char* J = s.dimension == 2 ? "J/m" : "J";
  const char* kg = s.dimension == 2 ? "kg/m" : "kg";
  io.derived("grit_version", GRIT_VERSION);
  io.member("scene", s.scene);
  io.member("scene_hash", s.scene_hash);
  io.member("title", s.title);
  io.member("dimension", s.dimension);
  io.member("rigid_backend", s.rigid_backend);
  io.strings("active_effects", s.active_effects);
  io.member("end_reason", s.end_reason);
  bool failed = !s.failure.empty();
  io.group(failed, "failure", [&] { io.member("failure", s.failure); });
  io.member("material", s.material);
  io.member("resolution_m", s.resolution);
  io.strings("overrides", s.overrides);
  io.member("particles", s.particles);
  io.member("steps", s.steps);
  io.member_if_present("resting_steps", s.resting_steps);
  io.member("simulated_time_s", s.simulated_time);
  io.member("wall_time_s", s.wall_time);
  io.derived("particle_steps_per_second", particle_steps_per_second(s));
  io.derived("conventions",
             "velocities in m/s, world frame, y up; rebound angle from +x, counter-clockwise; "
             "omega_z < 0 is forward (clockwise) rotation");
  io.objects("impactors", s.impactors, [](auto& o, auto& m) {
    o.member("name", m.name);
    o.member("shape", m.shape_file);
    o.member_if_present("fixed", m.fixed);
    o.member("mass_kg", m.mass);  // infinite for a fixed impactor: written as null
    o.member("speed", m.speed);
    o.member("impact_angle_deg", m.impact_angle_deg);
    o.member("theta_deg", m.theta_deg);
    o.vector3("initial_velocity", m.initial_velocity);
    o.vector3("rebound_velocity", m.rebound_velocity);
    o.vector3("angular_velocity", m.angular_velocity);
    o.member("rebound_speed", m.rebound_speed);
    o.member("rebound_angle_deg", m.rebound_angle_deg);
    o.member("restitution", m.restitution);
    o.member_if_present("kinetic_energy", m.kinetic_energy);  // absent before the energy ledger
  });
  std::vector<std::string> quantities;  // which of crater, erosion and target_extent this summary holds
  if (s.target_hit) quantities.insert(quantities.end(), {"crater", "erosion"});
  if (s.target_moves) quantities.emplace_back("target_extent");
  if constexpr (!Io::reading) io.strings("quantities", quantities);
  io.group(s.target_hit, "crater", [&] {
    io.object("crater", [&](auto& c) {
      c.member("depth_m", s.crater.depth);
      c.member("length_m", s.crater.length);
      c.member("lip_height_m", s.crater.lip_height);
      c.member_if_present("area_m2", s.crater.area);
      if constexpr (Io::reading) s.crater.volume = s.crater.area;  // 2D: the area per metre; older 3D files
      if (s.dimension == 3) c.member_if_present("volume_m3", s.crater.volume);
    });
    io.member("eroded_mass", s.eroded_mass);
    io.derived("eroded_mass_unit", kg);
    io.member("eroded_particles", s.eroded_particles);
  });
  io.group(s.target_moves, "target_extent", [&] {
    io.object("target_extent", [&](auto& x) {
      x.member("particles", s.extent.particles);
      x.vector3("lower_m", s.extent.lower);
      x.vector3("upper_m", s.extent.upper);
      x.derived("size_m", s.extent.size());
      x.choice("end_axis", s.extent.axis, kAxisNames);
      x.choice("end", s.extent.upper_end, kEndNames);
      x.member("end_band_m", s.extent.band);
      x.member("end_radius_m", s.extent.end_radius);
      x.derived("end_width_m", 2.0 * s.extent.end_radius);
      x.member_if_present("max_radius_m", s.extent.max_radius);  // absent in older files
      x.derived("max_width_m", 2.0 * s.extent.max_radius);
    });
  });
  io.objects("target_bodies", s.bodies, [](auto& o, auto& b) {
    o.member("particles", b.particles);
    o.member("mass", b.mass);
    o.vector3("centre_of_mass_m", b.centre_of_mass);
    o.vector3("velocity", b.velocity);
  }, false);  // absent in older files
  io.object("energy", [&](auto& e) {
    auto& b = s.energy;
    e.derived("unit", J);
    e.member("initial_total", b.initial_total);
    for (const auto& line : coupling::EnergyBudget::lines) {
      if (line.required) e.member(line.name, b.*line.value);
      else e.member_if_present(line.name, b.*line.value);  // later lines: absent in older files
    }
    e.derived("balance_error", b.balance_error());
    e.derived("contact_error", b.contact_error());
    bool ledger = true;  // the target's ledger: absent in files from before it
    e.group(ledger, "target", [&] {
      e.object("target", [&](auto& t) {
        for (const auto& line : sph::TargetEnergy::lines) {
          if (line.required) t.member(line.name, b.target.*line.value);
          else t.member_if_present(line.name, b.target.*line.value);  // later lines: absent in older files
        }
        t.derived("constitutive_residual", b.target.constitutive_residual());
        t.derived("booking_error", b.target.booking_error());
      });
    });
    if constexpr (Io::reading)
      if (!ledger) b.target.kinetic = b.target_kinetic, b.target.internal = b.target_internal,
                   b.target.plastic_work = b.plastic_work;
    // The lowest e any particle reached (sph::CoolestParticle): absent in files from before it.
    e.optional_object("coolest_particle", s.coolest, [](auto& c, auto& v) {
      c.member("specific_internal_energy", v.specific_internal_energy);
      c.derived("unit", "J/kg");
      c.member("id", v.id);
      c.member("time_s", v.time);
    });
    e.derived("numerical_dissipation", b.numerical_dissipation());
    e.derived("numerical_dissipation_fraction",
              b.initial_total > 0.0 ? b.numerical_dissipation() / b.initial_total : 0.0);
  });
  io.number_map("time_per_stage_s", s.stage_seconds);
  io.optional_object("sequence", s.sequence, [&](auto& q, auto& t) {
    q.member("impacts_planned", t.impacts_planned);
    q.member("impacts_done", t.impacts_done);
    q.derived("mass_unit", kg);
    q.member("initial_target_mass", t.initial_target_mass);
    q.member("target_mass", t.target_mass);
    q.member("initial_particles", t.initial_particles);
    q.member("target_particles", t.target_particles);
    q.member("eroded_mass", t.eroded_mass);
    q.member("eroded_particles", t.eroded_particles);
    q.member("plastic_work", t.plastic_work);
    q.derived("plastic_work_unit", J);
  });
}

}  // namespace

void write_summary(const std::filesystem::path& path, const Summary& s) {
  JsonWriter j;
  j.begin_object();
  JsonOut io(j);
  summary_members(io, s);
  j.end_object();
  output::write_file_atomically(path, j.str() + "\n");
}

Summary read_summary(const std::filesystem::path& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw output::OutputError(path.string() + ": cannot open");
  std::ostringstream text;
  text << in.rdbuf();
  return parse_summary(text.str(), path.string());
}

Summary parse_summary(std::string_view json, const std::string& origin) {
  try {
    const output::JsonValue document = output::parse_json(json, origin);
    JsonIn io(JsonMembers(origin, document, "", "(is this a grit summary.json, written by a grit run?)"));
    Summary s;
    summary_members(io, s);
    if (s.dimension != 2 && s.dimension != 3) io.members().fail("dimension", "expected 2 or 3", io.members().get("dimension"));
    // What the list cannot say: a fixed impactor's mass (null) is infinite; a summary that measured
    // no crater holds NaN there; one from before the energy ledger books the target from the totals.
    for (ImpactorSummary& m : s.impactors)
      if (m.fixed && std::isnan(m.mass)) m.mass = std::numeric_limits<double>::infinity();
    if (!s.target_hit) {
      const double nan = std::numeric_limits<double>::quiet_NaN();
      s.crater.depth = s.crater.length = s.crater.lip_height = s.crater.area = s.crater.volume = nan;
      s.eroded_mass = nan;
    }
    return s;
  } catch (const output::OutputError&) {
    throw;  // JsonMembers names the file and the key already
  } catch (const std::exception& error) {
    // JsonError from the grammar names the origin already; anything else gets it.
    const std::string what = error.what();
    if (what.rfind(origin, 0) == 0) throw output::OutputError(what);
    throw output::OutputError(origin + ": " + what);
  }
}

}  // namespace grit::cli
