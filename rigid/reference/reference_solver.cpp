#include "rigid/reference/reference_solver.hpp"

#include <stdexcept>

#include "rigid/reference/free_rotation.hpp"

namespace grit::rigid {

namespace {

// Strang splitting per step: half kick (force and torque), drift (exact
// translation, exact or DLM rotation), half kick. Translation:
// x += v dt + a dt^2/2, v += a dt, exact for a constant force. Planar rotation
// about the principal z axis: theta += omega dt + alpha dt^2/2, exact for a
// constant torque. 3D: world torque kicks the body momentum, and the free
// rotation in between carries the gyroscopic term (free_rotation.hpp).
class ReferenceSolver final : public Solver {
 public:
  explicit ReferenceSolver(const SolverOptions& options) : Solver("reference", options) {
    if (options.collisions.enabled) {
      throw std::invalid_argument(
          "reference solver: it has no collision detection, so bodies cannot collide with each other; use the "
          "bullet or ode backend for collisions, or switch them off");
    }
  }

 private:
  struct Body {
    double inverse_mass = 0.0;
    Eigen::Vector3d moments = Eigen::Vector3d::Zero();
    Eigen::Vector3d inverse_moments = Eigen::Vector3d::Zero();
    Eigen::Vector3d position = Eigen::Vector3d::Zero();
    Eigen::Quaterniond orientation = Eigen::Quaterniond::Identity();  // principal frame -> world
    Eigen::Vector3d velocity = Eigen::Vector3d::Zero();
    Eigen::Vector3d body_momentum = Eigen::Vector3d::Zero();  // angular momentum in principal axes, kg m^2/s
  };
  static constexpr std::size_t kWordsPerBody = 13;

  void create_body(double mass, const Eigen::Vector3d& principal_moments, const ConvexPolyhedron*) override {
    Body body;
    body.inverse_mass = 1.0 / mass;
    body.moments = principal_moments;
    body.inverse_moments = principal_moments.cwiseInverse();
    bodies_.push_back(body);
  }

  Eigen::Vector3d world_angular_velocity(const Body& b) const {
    return b.orientation * b.inverse_moments.cwiseProduct(b.body_momentum);
  }

  BodyMotion read_motion(BodyId id) const override {
    const Body& b = bodies_[id];
    return BodyMotion{b.position, b.orientation, b.velocity, world_angular_velocity(b)};
  }

  void write_pose(BodyId id, const Eigen::Vector3d& position, const Eigen::Quaterniond& orientation) override {
    Body& b = bodies_[id];
    const Eigen::Vector3d omega = world_angular_velocity(b);  // the world angular velocity is kept
    b.position = position;
    b.orientation = orientation;
    b.body_momentum = b.moments.cwiseProduct(b.orientation.conjugate() * omega);
  }

  void write_linear_velocity(BodyId id, const Eigen::Vector3d& velocity) override { bodies_[id].velocity = velocity; }

  void write_angular_velocity(BodyId id, const Eigen::Vector3d& omega) override {
    Body& b = bodies_[id];
    b.body_momentum = b.moments.cwiseProduct(b.orientation.conjugate() * omega);
  }

  void advance(double dt, std::span<const Eigen::Vector3d> force, std::span<const Eigen::Vector3d> torque) override {
    const bool planar = motion() == Motion::planar;
    for (std::size_t i = 0; i < bodies_.size(); ++i) {
      Body& b = bodies_[i];
      const Eigen::Vector3d acceleration = force[i] * b.inverse_mass + gravity();
      b.position += dt * b.velocity + (0.5 * dt * dt) * acceleration;
      b.velocity += dt * acceleration;

      if (planar) {
        // Body z is world z: the torque kicks pi_z directly, the turn is exact.
        b.body_momentum.z() += 0.5 * dt * torque[i].z();
        const double angle = dt * b.inverse_moments.z() * b.body_momentum.z();
        b.orientation = b.orientation * Eigen::Quaterniond(std::cos(0.5 * angle), 0.0, 0.0, std::sin(0.5 * angle));
        b.orientation.normalize();
        b.body_momentum.z() += 0.5 * dt * torque[i].z();
      } else {
        const Eigen::Vector3d half_impulse = (0.5 * dt) * torque[i];
        b.body_momentum += b.orientation.conjugate() * half_impulse;
        reference::free_rotation_step(b.orientation, b.body_momentum, b.inverse_moments, dt);
        b.body_momentum += b.orientation.conjugate() * half_impulse;
      }
    }
  }

  void save_words(std::vector<double>& words) const override {
    words.clear();
    words.reserve(kWordsPerBody * bodies_.size());
    for (const Body& b : bodies_) {
      words.insert(words.end(), b.position.data(), b.position.data() + 3);
      words.insert(words.end(), b.orientation.coeffs().data(), b.orientation.coeffs().data() + 4);
      words.insert(words.end(), b.velocity.data(), b.velocity.data() + 3);
      words.insert(words.end(), b.body_momentum.data(), b.body_momentum.data() + 3);
    }
  }

  void restore_words(std::span<const double> words) override {
    if (words.size() != kWordsPerBody * bodies_.size()) throw std::invalid_argument("reference solver: state has the wrong size");
    const double* w = words.data();
    for (Body& b : bodies_) {
      b.position = Eigen::Vector3d(w[0], w[1], w[2]);
      b.orientation.coeffs() = Eigen::Vector4d(w[3], w[4], w[5], w[6]);
      b.velocity = Eigen::Vector3d(w[7], w[8], w[9]);
      b.body_momentum = Eigen::Vector3d(w[10], w[11], w[12]);
      w += kWordsPerBody;
    }
  }

  std::vector<Body> bodies_;
};

}  // namespace

std::unique_ptr<Solver> make_reference_solver(const SolverOptions& options) {
  return std::make_unique<ReferenceSolver>(options);
}

}  // namespace grit::rigid
