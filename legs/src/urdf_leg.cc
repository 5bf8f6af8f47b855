#include "actpoly/legs/urdf_leg.h"

#include <console_bridge/console.h>
#include <nlopt.h>
#include <urdf_parser/urdf_parser.h>

#include <Eigen/Cholesky>
#include <algorithm>
#include <array>
#include <atomic>
#include <cmath>
#include <iterator>
#include <kdl/chain.hpp>
#include <kdl/chaindynparam.hpp>
#include <kdl/chainfksolverpos_recursive.hpp>
#include <kdl/chainjnttojacsolver.hpp>
#include <limits>
#include <mutex>
#include <sstream>
#include <stdexcept>

#include "actpoly/geometry/internal/validation.h"
#include "actpoly/geometry/tolerances.h"
#include "urdf_chain.h"

namespace actpoly {

struct UrdfDescription::Model {
  urdf::ModelInterfaceSharedPtr urdf;
  std::string source;
  double total_mass = 0.0;
};

namespace {

// urdfdom reports why it rejects a file through console_bridge, a global
// logger: collect its errors while one parse runs (parses are serialised).
class ErrorCollector final : public console_bridge::OutputHandler {
 public:
  void log(const std::string& text, console_bridge::LogLevel level, const char*, int) final {
    if (level >= console_bridge::CONSOLE_BRIDGE_LOG_ERROR) errors += (errors.empty() ? "" : "; ") + text;
  }
  std::string errors;
};

UrdfDescription::Model Parse(const std::string& xml, const std::string& source) {
  if (const std::size_t nul = xml.find('\0'); nul != std::string::npos) {
    throw std::invalid_argument("urdf '" + source + "' is not XML text: a NUL byte at offset " + std::to_string(nul));
  }
  static std::mutex parse_mutex;
  ErrorCollector collector;
  urdf::ModelInterfaceSharedPtr urdf;
  {
    const std::lock_guard<std::mutex> lock(parse_mutex);
    console_bridge::useOutputHandler(&collector);
    urdf = urdf::parseURDF(xml);
    console_bridge::restorePreviousOutputHandler();
  }
  // urdfdom may log an error and still return a model: a mass of "nan" is
  // then a massless link.
  if (!urdf || !collector.errors.empty()) {
    throw std::invalid_argument("urdf '" + source + "' is not a valid URDF" +
                                (collector.errors.empty() ? std::string() : ": " + collector.errors));
  }
  UrdfDescription::Model model{urdf, source, 0.0};
  for (const auto& [name, link] : urdf->links_) {
    if (!link->inertial) continue;
    const urdf::Inertial& in = *link->inertial;
    const double values[] = {in.mass, in.ixx, in.iyy, in.izz, in.ixy, in.ixz, in.iyz};
    if (!std::isfinite(in.mass) || in.mass < 0.0 ||
        !std::all_of(std::begin(values), std::end(values), [](double v) { return std::isfinite(v); })) {
      std::ostringstream message;
      message << "urdf '" << source << "': link '" << name << "' has mass " << in.mass << " kg and inertia (" << in.ixx
              << ", " << in.iyy << ", " << in.izz << ", " << in.ixy << ", " << in.ixz << ", " << in.iyz
              << "): the mass must be finite and non-negative, the inertia finite";
      throw std::invalid_argument(message.str());
    }
    model.total_mass += in.mass;
  }
  return model;
}

KDL::Frame ToKdl(const urdf::Pose& pose) {
  return KDL::Frame(KDL::Rotation::Quaternion(pose.rotation.x, pose.rotation.y, pose.rotation.z, pose.rotation.w),
                    KDL::Vector(pose.position.x, pose.position.y, pose.position.z));
}

// A link's inertia in its own frame (mass at the centre of mass; the
// rotational part about the centre, rotated into the link frame).
KDL::RigidBodyInertia LinkInertia(const urdf::Link& link) {
  if (!link.inertial) return KDL::RigidBodyInertia::Zero();
  const urdf::Inertial& in = *link.inertial;
  const KDL::Frame com = ToKdl(in.origin);
  const KDL::RotationalInertia about_com(in.ixx, in.iyy, in.izz, in.ixy, in.ixz, in.iyz);
  const KDL::RigidBodyInertia rotated = com.M * KDL::RigidBodyInertia(0.0, KDL::Vector::Zero(), about_com);
  return KDL::RigidBodyInertia(in.mass, com.p, rotated.getRotationalInertia());
}

// The link's inertia plus that of every subtree fixed to it, except `skip`
// (the next link of the chain).
KDL::RigidBodyInertia RigidInertia(const urdf::Link& link, const urdf::Link* skip) {
  KDL::RigidBodyInertia inertia = LinkInertia(link);
  for (const urdf::JointSharedPtr& joint : link.child_joints) {
    if (joint->type != urdf::Joint::FIXED) continue;
    for (const urdf::LinkSharedPtr& child : link.child_links) {
      if (child->name == joint->child_link_name && child.get() != skip) {
        inertia = inertia + ToKdl(joint->parent_to_joint_origin_transform) * RigidInertia(*child, nullptr);
      }
    }
  }
  return inertia;
}

std::string KnownLinks(const urdf::ModelInterface& urdf) {
  std::string known;
  for (const auto& [name, link] : urdf.links_) known += (known.empty() ? "" : ", ") + name;
  return known;
}

KDL::Joint ToKdlJoint(const urdf::Joint& joint) {
  const KDL::Frame origin = ToKdl(joint.parent_to_joint_origin_transform);
  const KDL::Vector axis(joint.axis.x, joint.axis.y, joint.axis.z);
  switch (joint.type) {
    case urdf::Joint::REVOLUTE:
    case urdf::Joint::CONTINUOUS:
      return KDL::Joint(joint.name, origin.p, origin.M * axis, KDL::Joint::RotAxis);
    case urdf::Joint::PRISMATIC:
      return KDL::Joint(joint.name, origin.p, origin.M * axis, KDL::Joint::TransAxis);
    case urdf::Joint::FIXED:
      return KDL::Joint(joint.name, KDL::Joint::None);
    default:
      throw std::invalid_argument("joint '" + joint.name +
                                  "' is floating, planar or of unknown type: a leg needs revolute, continuous, "
                                  "prismatic or fixed joints");
  }
}

std::atomic<std::uint64_t> next_chain_id{1};

std::shared_ptr<const UrdfLeg::Chain> BuildChain(const UrdfDescription::Model& model, const std::string& leg,
                                                 const std::string& base_link, const std::string& foot_link) {
  const urdf::ModelInterface& urdf = *model.urdf;
  const std::string where = "leg '" + leg + "' of urdf '" + model.source + "': ";
  for (const std::string* name : {&base_link, &foot_link}) {
    if (!urdf.getLink(*name)) {
      throw std::invalid_argument(where + "no link '" + *name + "' (links: " + KnownLinks(urdf) + ")");
    }
  }
  // The path up from the foot must reach the base: a serial chain down the tree.
  std::vector<urdf::LinkConstSharedPtr> path;  // foot first
  for (urdf::LinkConstSharedPtr link = urdf.getLink(foot_link); link->name != base_link;) {
    path.push_back(link);
    link = link->getParent();
    if (!link) {
      throw std::invalid_argument(where + "link '" + foot_link + "' is not below link '" + base_link +
                                  "' in the kinematic tree, so there is no serial chain from one to the other");
    }
  }
  if (path.empty()) throw std::invalid_argument(where + "the base and foot links are the same link");

  auto chain = std::make_shared<UrdfLeg::Chain>();
  chain->id = next_chain_id.fetch_add(1);
  std::vector<double> q_min, q_max, effort, velocity;
  for (auto it = path.rbegin(); it != path.rend(); ++it) {
    const urdf::Link& link = **it;
    const urdf::Joint& joint = *link.parent_joint;
    if (joint.mimic) throw std::invalid_argument(where + "joint '" + joint.name + "' mimics another joint");
    const urdf::Link* next = std::next(it) == path.rend() ? nullptr : std::next(it)->get();
    const KDL::RigidBodyInertia inertia = RigidInertia(link, next);
    chain->kdl.addSegment(
        KDL::Segment(link.name, ToKdlJoint(joint), ToKdl(joint.parent_to_joint_origin_transform), inertia));
    if (!chain->joint_names.empty() || joint.type != urdf::Joint::FIXED) chain->mass += inertia.getMass();
    if (joint.type == urdf::Joint::FIXED) continue;
    if (!joint.limits || !(joint.limits->effort > 0.0) || !std::isfinite(joint.limits->effort)) {
      throw std::invalid_argument(where + "joint '" + joint.name + "' needs a positive, finite effort limit (got " +
                                  (joint.limits ? std::to_string(joint.limits->effort) : std::string("none")) + ")");
    }
    const bool unlimited = joint.type == urdf::Joint::CONTINUOUS;
    constexpr double kInfinity = std::numeric_limits<double>::infinity();
    q_min.push_back(unlimited ? -kInfinity : joint.limits->lower);
    q_max.push_back(unlimited ? kInfinity : joint.limits->upper);
    effort.push_back(joint.limits->effort);
    // URDF requires a velocity; 0 (urdfdom's default when absent) or a
    // non-finite one is no limit.
    const double speed = joint.limits->velocity;
    velocity.push_back(speed > 0.0 && std::isfinite(speed) ? speed : kInfinity);
    chain->joint_names.push_back(joint.name);
  }
  if (chain->joint_names.empty()) throw std::invalid_argument(where + "the chain has no moving joint");
  const auto to_eigen = [](const std::vector<double>& v) {
    return Eigen::Map<const Eigen::VectorXd>(v.data(), v.size()).eval();
  };
  chain->q_min = to_eigen(q_min);
  chain->q_max = to_eigen(q_max);
  chain->tau_max = to_eigen(effort);
  chain->tau_min = -chain->tau_max;
  chain->qd_max = to_eigen(velocity);
  return chain;
}

// KDL's solvers keep state, and so do its joints (KDL::Joint::pose caches
// its last angle and frame in mutable members): each LegKinematics owns a
// copy of the chain and a set of solvers on it, so that legs shared between
// threads compute the same bits on every thread.
struct Workspace final : LegWorkspace {
  explicit Workspace(const UrdfLeg::Chain& chain)
      : chain_id(chain.id),
        kdl(chain.kdl),
        q(chain.kdl.getNrOfJoints()),
        jacobian(chain.kdl.getNrOfJoints()),
        gravity_torques(chain.kdl.getNrOfJoints()),
        qd(chain.kdl.getNrOfJoints()),
        coriolis(chain.kdl.getNrOfJoints()),
        mass(chain.kdl.getNrOfJoints()),
        fk(kdl),
        jac(kdl),
        dynamics(kdl, KDL::Vector(0.0, 0.0, 1.0)),
        dynamics_x(kdl, KDL::Vector(1.0, 0.0, 0.0)),
        dynamics_y(kdl, KDL::Vector(0.0, 1.0, 0.0)) {}
  Workspace(const Workspace&) = delete;
  Workspace& operator=(const Workspace&) = delete;
  std::uint64_t chain_id;
  KDL::Chain kdl;  // before the solvers, which refer to it
  KDL::JntArray q;
  KDL::Frame foot;
  KDL::Jacobian jacobian;
  KDL::JntArray gravity_torques;
  KDL::JntArray qd, coriolis;
  KDL::JntSpaceInertiaMatrix mass;
  KDL::ChainFkSolverPos_recursive fk;
  KDL::ChainJntToJacSolver jac;
  // M(q), c(q, q̇) and the gravity torques of a unit gravity along z; the
  // other two along x and y (g is linear in the gravity vector).
  KDL::ChainDynParam dynamics, dynamics_x, dynamics_y;
};

void Evaluate(const UrdfLeg::Chain& chain, Workspace& ws, const double* q, LegKinematics& out) {
  const int n = static_cast<int>(chain.joint_names.size());
  for (int j = 0; j < n; ++j) ws.q(j) = q[j];
  const int fk = ws.fk.JntToCart(ws.q, ws.foot);
  const int jac = ws.jac.JntToJac(ws.q, ws.jacobian);
  if (fk < 0 || jac < 0) {
    throw std::logic_error("KDL failed on a chain it was built for (FK status " + std::to_string(fk) +
                           ", Jacobian status " + std::to_string(jac) + ")");
  }
  out.p_WF = Eigen::Vector3d(ws.foot.p.x(), ws.foot.p.y(), ws.foot.p.z());
  out.J_WF = ws.jacobian.data.topRows<3>();
}

struct IkProblem {
  const UrdfLeg::Chain* chain;
  Workspace* workspace;
  LegKinematics* kinematics;
  Eigen::Vector3d target;
};

double IkObjective(unsigned n, const double* q, double* gradient, void* data) {
  IkProblem& problem = *static_cast<IkProblem*>(data);
  Evaluate(*problem.chain, *problem.workspace, q, *problem.kinematics);
  const Eigen::Vector3d error = problem.kinematics->p_WF - problem.target;
  if (gradient != nullptr) Eigen::Map<Eigen::VectorXd>(gradient, n) = problem.kinematics->J_WF.transpose() * error;
  return 0.5 * error.squaredNorm();
}

// Gauss–Newton steps from q (damped least squares, so any n), kept within
// the joint limits: from a seed near a solution — the last sample's angles
// along a motion — a few steps reach it. False when kSteps do not get
// within kFootPositionTolerance.
bool NewtonFromSeed(IkProblem& problem, const Eigen::VectorXd& q_min, const Eigen::VectorXd& q_max, Eigen::VectorXd& q,
                    double& residual) {
  constexpr int kSteps = 8;
  for (int step = 0;; ++step) {
    Evaluate(*problem.chain, *problem.workspace, q.data(), *problem.kinematics);
    const Eigen::Vector3d error = problem.target - problem.kinematics->p_WF;
    residual = error.norm();
    if (residual <= kFootPositionTolerance) return true;
    if (step == kSteps || !std::isfinite(residual)) return false;
    const Eigen::MatrixXd& J = problem.kinematics->J_WF;
    const double damping = 1e-12 * std::max(1.0, J.squaredNorm());
    const Eigen::MatrixXd H = J.transpose() * J + damping * Eigen::MatrixXd::Identity(J.cols(), J.cols());
    q = (q + H.ldlt().solve(J.transpose() * error)).cwiseMax(q_min).cwiseMin(q_max);
  }
}

std::string NloptStatus(nlopt_result status) {
  const char* name = nlopt_result_to_string(status);
  return name != nullptr ? name : std::to_string(static_cast<int>(status));
}

}  // namespace

UrdfDescription UrdfDescription::FromFile(const std::string& path) {
  return UrdfDescription(
      std::make_shared<const Model>(Parse(internal::ReadBoundedFile(path, kMaxUrdfBytes, "urdf file"), path)));
}

UrdfDescription UrdfDescription::FromString(const std::string& xml, const std::string& source) {
  return UrdfDescription(std::make_shared<const Model>(Parse(xml, source)));
}

const std::string& UrdfDescription::robot_name() const { return model_->urdf->getName(); }
const std::string& UrdfDescription::source() const { return model_->source; }
double UrdfDescription::total_mass() const { return model_->total_mass; }

UrdfLeg::UrdfLeg(const UrdfDescription& urdf, std::string name, const std::string& base_link,
                 const std::string& foot_link)
    : UrdfLeg(BuildChain(*urdf.model_, name, base_link, foot_link), std::move(name)) {}

UrdfLeg::UrdfLeg(std::shared_ptr<const Chain> chain, std::string name)
    : LegModel(std::move(name), chain->q_min, chain->q_max, chain->tau_min, chain->tau_max, chain->qd_max),
      chain_(std::move(chain)) {}

const std::vector<std::string>& UrdfLeg::joint_names() const { return chain_->joint_names; }
double UrdfLeg::mass() const { return chain_->mass; }

std::unique_ptr<LegWorkspace> UrdfLeg::DoMakeWorkspace() const { return std::make_unique<Workspace>(*chain_); }

void UrdfLeg::DoCompute(const Eigen::Ref<const Eigen::VectorXd>& q, LegKinematics& out) const {
  auto* ws = static_cast<Workspace*>(out.workspace.get());
  if (ws == nullptr || ws->chain_id != chain_->id) {  // made by another leg: still correct, but allocates
    out.workspace = DoMakeWorkspace();
    ws = static_cast<Workspace*>(out.workspace.get());
  }
  const Eigen::VectorXd q_copy = q;  // contiguous
  Evaluate(*chain_, *ws, q_copy.data(), out);
}

void UrdfLeg::DoGravityTorques(const Eigen::Ref<const Eigen::VectorXd>&, const Eigen::Vector3d& gravity,
                               LegKinematics& out) const {
  // DoCompute has just put q into the workspace's KDL arrays.
  auto& ws = static_cast<Workspace&>(*out.workspace);
  out.g.setZero();
  KDL::ChainDynParam* per_axis[3] = {&ws.dynamics_x, &ws.dynamics_y, &ws.dynamics};
  for (int axis = 0; axis < 3; ++axis) {
    if (gravity[axis] == 0.0) continue;
    const int status = per_axis[axis]->JntToGravity(ws.q, ws.gravity_torques);
    if (status < 0) throw std::logic_error("KDL's gravity torques failed with status " + std::to_string(status));
    out.g += gravity[axis] * ws.gravity_torques.data;
  }
}

bool UrdfLeg::DoHasInertia() const { return chain_->mass > 0.0; }

Eigen::Matrix3Xd UrdfLeg::DoJointPoints(const Eigen::Ref<const Eigen::VectorXd>& q) const {
  Workspace ws(*chain_);
  for (int j = 0; j < num_joints(); ++j) ws.q(j) = q[j];
  const int segments = static_cast<int>(chain_->kdl.getNrOfSegments());
  Eigen::Matrix3Xd points(3, segments - 1);
  for (int s = 1; s < segments; ++s) {
    KDL::Frame frame;
    if (ws.fk.JntToCart(ws.q, frame, s) < 0) throw std::logic_error("KDL failed on a chain it was built for");
    points.col(s - 1) = Eigen::Vector3d(frame.p.x(), frame.p.y(), frame.p.z());
  }
  return points;
}

Eigen::VectorXd UrdfLeg::DoInertialTorques(const Eigen::Ref<const Eigen::VectorXd>&,
                                           const Eigen::Ref<const Eigen::VectorXd>& qd,
                                           const Eigen::Ref<const Eigen::VectorXd>& qdd, LegKinematics& out) const {
  // DoCompute has just put q into the workspace's KDL arrays.
  auto& ws = static_cast<Workspace&>(*out.workspace);
  for (Eigen::Index j = 0; j < qd.size(); ++j) ws.qd(static_cast<unsigned>(j)) = qd[j];
  const int mass = ws.dynamics.JntToMass(ws.q, ws.mass);
  const int coriolis = ws.dynamics.JntToCoriolis(ws.q, ws.qd, ws.coriolis);
  if (mass < 0 || coriolis < 0) {
    throw std::logic_error("KDL's dynamics failed (mass status " + std::to_string(mass) + ", Coriolis status " +
                           std::to_string(coriolis) + ")");
  }
  return ws.mass.data * qdd + ws.coriolis.data;
}

IkResult UrdfLeg::DoInverseKinematics(const Eigen::Vector3d& p_WF, const Eigen::VectorXd* seed) const {
  const int n = num_joints();
  LegKinematics kinematics = MakeKinematics();
  IkProblem problem{chain_.get(), static_cast<Workspace*>(kinematics.workspace.get()), &kinematics, p_WF};
  IkResult result;
  if (seed) {
    result.q = seed->cwiseMax(q_min()).cwiseMin(q_max());
    if (NewtonFromSeed(problem, q_min(), q_max(), result.q, result.residual)) {
      result.status = IkStatus::kOk;
      return result;
    }
  }
  nlopt_opt opt = nlopt_create(NLOPT_LD_SLSQP, static_cast<unsigned>(n));
  nlopt_set_lower_bounds(opt, q_min().data());
  nlopt_set_upper_bounds(opt, q_max().data());
  nlopt_set_min_objective(opt, IkObjective, &problem);
  nlopt_set_stopval(opt, 0.5 * kFootPositionTolerance * kFootPositionTolerance * 1e-2);
  nlopt_set_xtol_abs1(opt, 1e-15);
  nlopt_set_maxeval(opt, 500);

  // Starts: the seed (within the limits), then the middle of the joint
  // range, then the points at 1/4 and 3/4 of it, … (a joint without limits
  // starts at 0, then at ∓π/2).
  std::vector<Eigen::VectorXd> starts;
  if (seed) starts.push_back(seed->cwiseMax(q_min()).cwiseMin(q_max()));
  for (const double fraction : {0.5, 0.25, 0.75, 0.1, 0.9}) {
    Eigen::VectorXd& q = starts.emplace_back(n);
    for (int j = 0; j < n; ++j) {
      q[j] = std::isfinite(q_min()[j]) && std::isfinite(q_max()[j]) ? q_min()[j] + fraction * (q_max()[j] - q_min()[j])
                                                                    : (fraction - 0.5) * 2.0 * M_PI;
    }
  }
  result.residual = std::numeric_limits<double>::infinity();
  nlopt_result status = NLOPT_FAILURE;
  int evaluations = 0;
  for (Eigen::VectorXd& q : starts) {
    double objective = 0.0;
    status = nlopt_optimize(opt, q.data(), &objective);
    evaluations += nlopt_get_numevals(opt);
    const double residual = std::sqrt(2.0 * objective);
    if (residual < result.residual) {
      result.residual = residual;
      result.q = q;
    }
    if (result.residual <= kFootPositionTolerance) break;
  }
  nlopt_destroy(opt);
  if (result.residual <= kFootPositionTolerance) {
    result.status = IkStatus::kOk;
    return result;
  }
  std::ostringstream message;
  message << "leg " << name() << ": NLopt (SLSQP, " << evaluations << " evaluations, last status "
          << NloptStatus(status) << ") found no configuration within the joint limits that reaches ("
          << p_WF.transpose() << ") m; closest residual " << result.residual << " m";
  result.status = IkStatus::kNotConverged;
  result.message = message.str();
  return result;
}

Robot MakeUrdfRobot(const UrdfDescription& urdf, const std::string& base_link,
                    const std::vector<std::pair<std::string, std::string>>& feet) {
  if (feet.empty()) throw std::invalid_argument("urdf '" + urdf.source() + "': feet must name at least one foot link");
  std::vector<std::shared_ptr<const LegModel>> legs;
  for (const auto& [leg, foot] : feet) legs.push_back(std::make_shared<UrdfLeg>(urdf, leg, base_link, foot));
  return Robot(urdf.robot_name(), std::move(legs), urdf.total_mass());
}

}  // namespace actpoly
