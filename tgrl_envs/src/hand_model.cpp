// The Shadow Hand pen scene: urdf/shadow_hand.urdf (urdfdom) -> MJCF text -> mjModel (mjVFS).
//
// The URDF holds the kinematic tree, limits, axes, damping, masses, inertias and the primitive
// shapes. This file adds what URDF cannot hold: the placement of the hand in the world (palm up,
// fingers along -y), armature, the J1+J2 tendons and the 20 position actuators, the 92 touch
// sites and sensors, the pen, the goal, floor, light and options.
#include "tgrl_envs/hand_model.hpp"

#include <urdf_parser/urdf_parser.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <iomanip>
#include <map>
#include <set>
#include <sstream>
#include <stdexcept>

namespace tgrl::envs {

namespace {

using V3 = std::array<double, 3>;
using Q4 = std::array<double, 4>;  // w x y z

// ------------------------------------------------------------------ small rigid-body algebra
Q4 qmul(const Q4& a, const Q4& b) {
  return {a[0] * b[0] - a[1] * b[1] - a[2] * b[2] - a[3] * b[3],
          a[0] * b[1] + a[1] * b[0] + a[2] * b[3] - a[3] * b[2],
          a[0] * b[2] - a[1] * b[3] + a[2] * b[0] + a[3] * b[1],
          a[0] * b[3] + a[1] * b[2] - a[2] * b[1] + a[3] * b[0]};
}
V3 qrot(const Q4& q, const V3& v) {
  const Q4 p{0, v[0], v[1], v[2]};
  const Q4 r = qmul(qmul(q, p), Q4{q[0], -q[1], -q[2], -q[3]});
  return {r[1], r[2], r[3]};
}
Q4 qaxis(const V3& axis, double angle) {
  const double n = std::sqrt(axis[0] * axis[0] + axis[1] * axis[1] + axis[2] * axis[2]);
  const double s = std::sin(angle / 2) / n;
  return {std::cos(angle / 2), axis[0] * s, axis[1] * s, axis[2] * s};
}
V3 add(const V3& a, const V3& b) { return {a[0] + b[0], a[1] + b[1], a[2] + b[2]}; }

struct Frame {
  V3 p{0, 0, 0};
  Q4 q{1, 0, 0, 0};
  Frame operator*(const Frame& c) const { return {add(p, qrot(q, c.p)), qmul(q, c.q)}; }
};
Frame to_frame(const urdf::Pose& o) {
  return {{o.position.x, o.position.y, o.position.z},
          {o.rotation.w, o.rotation.x, o.rotation.y, o.rotation.z}};
}

// ------------------------------------------------------------------ names and constants
const std::vector<std::string> kJointOrder = {
    "rh_WRJ2", "rh_WRJ1", "rh_FFJ4", "rh_FFJ3", "rh_FFJ2", "rh_FFJ1", "rh_MFJ4", "rh_MFJ3",
    "rh_MFJ2", "rh_MFJ1", "rh_RFJ4", "rh_RFJ3", "rh_RFJ2", "rh_RFJ1", "rh_LFJ5", "rh_LFJ4",
    "rh_LFJ3", "rh_LFJ2", "rh_LFJ1", "rh_THJ5", "rh_THJ4", "rh_THJ3", "rh_THJ2", "rh_THJ1"};
const char* const kFingers[] = {"ff", "mf", "rf", "lf"};

// Position actuators (Shadow's order). xFJ0 drives the fixed tendon J1+J2.
struct ActSpec {
  std::string joint;  // "rh_FFJ0" means the tendon
  double kp, force;
};
const std::vector<ActSpec> kActuators = {
    {"rh_WRJ2", 10, 10}, {"rh_WRJ1", 10, 10}, {"rh_FFJ4", 1, 2}, {"rh_FFJ3", 1, 2},
    {"rh_FFJ0", 1, 2},   {"rh_MFJ4", 1, 2},   {"rh_MFJ3", 1, 2}, {"rh_MFJ0", 1, 2},
    {"rh_RFJ4", 1, 2},   {"rh_RFJ3", 1, 2},   {"rh_RFJ0", 1, 2}, {"rh_LFJ5", 1, 2},
    {"rh_LFJ4", 1, 2},   {"rh_LFJ3", 1, 2},   {"rh_LFJ0", 1, 2}, {"rh_THJ5", 1, 2},
    {"rh_THJ4", 1, 2},   {"rh_THJ3", 1, 2},   {"rh_THJ2", 1, 2}, {"rh_THJ1", 1, 2}};
constexpr double kTendonRange = 3.1415;  // J1+J2, as Menagerie
constexpr double kArmature = 0.001;
// J1 and J2 share one actuator (their sum); a weak spring on each splits the sum evenly when
// nothing presses on the finger (the real hand's coupling spring), ~1% off the commanded sum.
constexpr double kCouplingStiffness = 0.02;

// Scene: hand frame (fingers +z, palm -y) -> world (fingers -y, palm +z): x->-x, y->-z, z->-y.
const Q4 kPlace{0, 0, M_SQRT1_2, -M_SQRT1_2};
const V3 kPalmWorld{0, 0, 0.2};  // palm origin (WRJ1) in the world at the neutral wrist
constexpr double kPenRadius = 0.008, kPenHalfLength = 0.1, kPenDensity = 1000;
// Pen start, in the level palm frame (before kPalmTilt): across the palm, where it comes to
// rest from the neutral pose (found by simulation; test_hand_model checks it stays there):
// on the palm's surface near the knuckles, its little-finger end raised on the cupped
// metacarpal, against the curled little finger.
const V3 kPenOnPalm{0.0104, -0.0148, 0.082};
const V3 kPenAxisOnPalm{0.984, 0.146, 0.105};
// The palm faces up, tilted by this much (rad) towards the fingers, so that a pen lying
// across it rolls against the curled fingers of the neutral pose instead of off the wrist.
constexpr double kPalmTilt = 0.1;

// ------------------------------------------------------------------ URDF access
struct Shape {
  int type;  // urdf::Geometry::SPHERE, BOX, CYLINDER, or -1: capsule
  V3 size;   // MuJoCo size: sphere r; box half sizes; cylinder/capsule r, half length
  Frame origin;
};

std::vector<Shape> link_shapes(const urdf::Link& link, const std::string& file) {
  std::vector<Shape> out;
  for (const auto& c : link.collision_array) {
    if (!c || !c->geometry) continue;
    Shape s;
    s.origin = to_frame(c->origin);
    switch (c->geometry->type) {
      case urdf::Geometry::SPHERE:
        s.type = urdf::Geometry::SPHERE;
        s.size = {static_cast<const urdf::Sphere&>(*c->geometry).radius, 0, 0};
        break;
      case urdf::Geometry::BOX: {
        const auto& d = static_cast<const urdf::Box&>(*c->geometry).dim;
        s.type = urdf::Geometry::BOX;
        s.size = {d.x / 2, d.y / 2, d.z / 2};
        break;
      }
      case urdf::Geometry::CYLINDER: {
        const auto& cy = static_cast<const urdf::Cylinder&>(*c->geometry);
        s.type = urdf::Geometry::CYLINDER;
        s.size = {cy.radius, cy.length / 2, 0};
        break;
      }
      default:
        throw std::runtime_error(file + ": link '" + link.name +
                                 "': only box, cylinder and sphere collisions are supported");
    }
    out.push_back(s);
  }
  // A cylinder with a sphere of its radius at each end is a capsule (URDF has none).
  auto near = [](const V3& a, const V3& b) {
    return std::abs(a[0] - b[0]) + std::abs(a[1] - b[1]) + std::abs(a[2] - b[2]) < 1e-6;
  };
  std::vector<bool> used(out.size(), false);
  std::vector<Shape> merged;
  for (size_t i = 0; i < out.size(); ++i) {
    if (out[i].type != urdf::Geometry::CYLINDER) continue;
    const Shape& cy = out[i];
    const V3 ends[2] = {(cy.origin * Frame{{0, 0, cy.size[1]}, {1, 0, 0, 0}}).p,
                        (cy.origin * Frame{{0, 0, -cy.size[1]}, {1, 0, 0, 0}}).p};
    int found[2] = {-1, -1};
    for (int e = 0; e < 2; ++e)
      for (size_t j = 0; j < out.size(); ++j)
        if (!used[j] && out[j].type == urdf::Geometry::SPHERE &&
            std::abs(out[j].size[0] - cy.size[0]) < 1e-9 && near(out[j].origin.p, ends[e]) &&
            static_cast<int>(j) != found[0]) {
          found[e] = static_cast<int>(j);
          break;
        }
    if (found[0] >= 0 && found[1] >= 0) {
      used[i] = used[found[0]] = used[found[1]] = true;
      Shape cap = cy;
      cap.type = -1;
      merged.push_back(cap);
    }
  }
  for (size_t i = 0; i < out.size(); ++i)
    if (!used[i]) merged.push_back(out[i]);
  return merged;
}

// The capsule of a finger/thumb segment (for the touch layout).
Shape segment_capsule(const urdf::ModelInterface& urdf, const std::string& link,
                      const std::string& file) {
  const auto l = urdf.getLink(link);
  if (!l) throw std::runtime_error(file + ": missing link '" + link + "'");
  for (const auto& s : link_shapes(*l, file))
    if (s.type == -1) return s;
  throw std::runtime_error(file + ": link '" + link +
                           "' needs a capsule collision (cylinder + two end spheres)");
}
Shape link_box(const urdf::ModelInterface& urdf, const std::string& link,
               const std::string& file) {
  const auto l = urdf.getLink(link);
  if (!l) throw std::runtime_error(file + ": missing link '" + link + "'");
  for (const auto& s : link_shapes(*l, file))
    if (s.type == urdf::Geometry::BOX) return s;
  throw std::runtime_error(file + ": link '" + link + "' needs a box collision");
}

// ------------------------------------------------------------------ touch layout
struct Site {
  std::string name, body;
  bool sphere;
  V3 size, pos;
};

// Sites on a capsule along z (core z0..z1, radius r); "front" is -y (the palm side).
void segment_sites(const std::string& link, const Shape& cap, int n_front, double half_w,
                   std::vector<Site>& out) {
  const double r = cap.size[0], zc = cap.origin.p[2], hl = cap.size[1];
  const double x0 = cap.origin.p[0], y0 = cap.origin.p[1];
  const double extent = 2 * (hl + r);  // the whole capsule, caps included
  const std::string base = "rh_T_" + link.substr(3) + "_";
  int k = 0;
  if (n_front == 4) {  // 2 columns x 2 rows, each row half the length
    for (int row = 0; row < 2; ++row)
      for (int col = 0; col < 2; ++col)
        out.push_back({base + "front_" + std::to_string(k++), link, false,
                       {half_w, half_w, extent / 4},
                       {x0 + (col == 0 ? half_w : -half_w), y0 - r,
                        zc - extent / 4 + row * extent / 2}});
  } else {  // left, right, full length
    for (int col = 0; col < 2; ++col)
      out.push_back({base + "front_" + std::to_string(k++), link, false,
                     {half_w, half_w, extent / 2},
                     {x0 + (col == 0 ? half_w : -half_w), y0 - r, zc}});
  }
  for (int col = 0; col < 2; ++col)
    out.push_back({base + "back_" + std::to_string(col), link, false,
                   {half_w, half_w, extent / 2},
                   {x0 + (col == 0 ? half_w : -half_w), y0 + r, zc}});
  out.push_back({base + "tip", link, true, {r + 0.001, 0, 0}, {x0, y0, zc + hl}});
}

std::vector<Site> touch_layout(const urdf::ModelInterface& urdf, const std::string& file) {
  std::vector<Site> s;
  // palm: a 3 x 3 grid on the front face minus the cell under the thumb base (8), plus one on
  // the little finger's metacarpal.
  const Shape palm = link_box(urdf, "rh_palm", file);
  const V3 c = palm.origin.p, h = palm.size;
  int k = 0;
  for (int row = 0; row < 3; ++row)
    for (int col = 0; col < 3; ++col) {
      if (row == 0 && col == 2) continue;  // +x (thumb side), wrist row: the thumb base
      s.push_back({"rh_T_palm_front_" + std::to_string(k++), "rh_palm", false,
                   {h[0] / 3, 0.007, h[2] / 3},
                   {c[0] + (col - 1) * 2 * h[0] / 3, c[1] - h[1], c[2] + (row - 1) * 2 * h[2] / 3}});
    }
  const Shape mc = link_box(urdf, "rh_lfmetacarpal", file);
  s.push_back({"rh_T_lfmetacarpal_front_0", "rh_lfmetacarpal", false,
               {mc.size[0], 0.007, std::min(0.016, mc.size[2])},
               {mc.origin.p[0], mc.origin.p[1] - mc.size[1], mc.origin.p[2]}});
  for (const char* f : kFingers) {
    const std::string F(f);
    segment_sites("rh_" + F + "proximal", segment_capsule(urdf, "rh_" + F + "proximal", file), 4,
                  0.005, s);
    segment_sites("rh_" + F + "middle", segment_capsule(urdf, "rh_" + F + "middle", file), 2,
                  0.0045, s);
    segment_sites("rh_" + F + "distal", segment_capsule(urdf, "rh_" + F + "distal", file), 2,
                  0.0045, s);
  }
  const double thumb_w[3] = {0.007, 0.006, 0.0056};
  const char* thumb[3] = {"rh_thproximal", "rh_thmiddle", "rh_thdistal"};
  for (int i = 0; i < 3; ++i)
    segment_sites(thumb[i], segment_capsule(urdf, thumb[i], file), 2, thumb_w[i], s);
  return s;
}

// ------------------------------------------------------------------ MJCF writer
std::string num(double x) {
  if (std::abs(x) < 1e-12) x = 0;
  std::ostringstream o;
  o << std::setprecision(9) << x;
  return o.str();
}
std::string vec(const double* v, int n) {
  std::string s;
  for (int i = 0; i < n; ++i) s += (i ? " " : "") + num(v[i]);
  return s;
}
std::string vec(const V3& v) { return vec(v.data(), 3); }
std::string vec(const Q4& q) { return vec(q.data(), 4); }

struct Writer {
  const urdf::ModelInterface& urdf;
  const std::string& file;
  std::map<std::string, std::vector<const Site*>> sites_by_body;
  std::ostringstream xml;
  std::vector<std::pair<std::string, std::string>> excludes;
  std::vector<std::string> joint_emit_order;  // hinge/slide joints as written (qpos order)

  std::string rgba_of(const urdf::Link& l) const {
    for (const auto& v : l.visual_array)
      if (v && v->material) {
        const auto& c = v->material->color;
        auto r4 = [](float v) { return num(std::round(v * 1000.0) / 1000.0); };
        return r4(c.r) + " " + r4(c.g) + " " + r4(c.b) + " " + r4(c.a);
      }
    return "0.6 0.6 0.6 1";
  }

  static int order_of(const std::string& joint) {
    const auto it = std::find(kJointOrder.begin(), kJointOrder.end(), joint);
    return it == kJointOrder.end() ? 1000 : static_cast<int>(it - kJointOrder.begin());
  }

  void body(const urdf::Link& l, const std::string& indent, const Frame* placement) {
    const urdf::Joint* j = l.parent_joint.get();
    const Frame f = placement ? *placement : to_frame(j->parent_to_joint_origin_transform);
    xml << indent << "<body name=\"" << l.name << "\" pos=\"" << vec(f.p) << "\" quat=\""
        << vec(f.q) << "\">\n";
    const std::string in = indent + "  ";
    if (l.inertial) {
      const auto& I = *l.inertial;
      const Frame io = to_frame(I.origin);
      // the tensor in the link frame: R I R^T (fullinertia takes no separate orientation)
      const double Il[3][3] = {{I.ixx, I.ixy, I.ixz}, {I.ixy, I.iyy, I.iyz}, {I.ixz, I.iyz, I.izz}};
      double R[3][3], T[3][3] = {};
      for (int c = 0; c < 3; ++c) {
        V3 e{0, 0, 0};
        e[c] = 1;
        const V3 col = qrot(io.q, e);
        for (int r = 0; r < 3; ++r) R[r][c] = col[r];
      }
      for (int a = 0; a < 3; ++a)
        for (int b = 0; b < 3; ++b)
          for (int k = 0; k < 3; ++k)
            for (int l2 = 0; l2 < 3; ++l2) T[a][b] += R[a][k] * Il[k][l2] * R[b][l2];
      const double full[6] = {T[0][0], T[1][1], T[2][2], T[0][1], T[0][2], T[1][2]};
      xml << in << "<inertial pos=\"" << vec(io.p) << "\" mass=\"" << num(I.mass)
          << "\" fullinertia=\"" << vec(full, 6) << "\"/>\n";
    }
    if (j && !placement) {
      if (j->type == urdf::Joint::REVOLUTE || j->type == urdf::Joint::CONTINUOUS ||
          j->type == urdf::Joint::PRISMATIC) {
        const V3 ax{j->axis.x, j->axis.y, j->axis.z};
        joint_emit_order.push_back(j->name);
        xml << in << "<joint name=\"" << j->name << "\" type=\""
            << (j->type == urdf::Joint::PRISMATIC ? "slide" : "hinge") << "\" axis=\""
            << vec(ax) << "\"";
        if (j->type != urdf::Joint::CONTINUOUS && j->limits)
          xml << " limited=\"true\" range=\"" << num(j->limits->lower) << " "
              << num(j->limits->upper) << "\"";
        else
          xml << " limited=\"false\"";
        const double damping = j->dynamics ? j->dynamics->damping : 0.0;
        const double friction = j->dynamics ? j->dynamics->friction : 0.0;
        xml << " damping=\"" << num(damping) << "\" frictionloss=\"" << num(friction)
            << "\" armature=\"" << num(kArmature) << "\"";
        const std::string& n = j->name;
        if (n.size() == 7 && n.compare(0, 3, "rh_") == 0 && n[4] == 'F' && n[5] == 'J' &&
            (n[6] == '1' || n[6] == '2') && n[3] != 'T')
          xml << " stiffness=\"" << num(kCouplingStiffness) << "\"";
        xml << "/>\n";
      } else if (j->type != urdf::Joint::FIXED) {
        throw std::runtime_error(file + ": joint '" + j->name +
                                 "': floating and planar joints are not supported");
      }
    }
    const auto shapes = link_shapes(l, file);
    int gi = 0;
    for (const auto& s : shapes) {
      const char* type = s.type == -1                         ? "capsule"
                         : s.type == urdf::Geometry::SPHERE   ? "sphere"
                         : s.type == urdf::Geometry::BOX      ? "box"
                                                              : "cylinder";
      const int n = s.type == urdf::Geometry::BOX ? 3 : s.type == urdf::Geometry::SPHERE ? 1 : 2;
      xml << in << "<geom name=\"" << l.name << "_c" << gi++ << "\" type=\"" << type
          << "\" size=\"" << vec(s.size.data(), n) << "\" pos=\"" << vec(s.origin.p)
          << "\" quat=\"" << vec(s.origin.q) << "\" rgba=\"" << rgba_of(l) << "\"/>\n";
    }
    if (!shapes.empty()) {
      // contacts with ancestors up to three bodies up are kinematic neighbours (overlapping at
      // the joints), not contacts.
      int depth = 0;
      for (const urdf::Link* a = l.getParent().get(); a && depth < 3;
           a = a->getParent().get(), ++depth)
        if (!a->collision_array.empty()) excludes.emplace_back(a->name, l.name);
    }
    if (auto it = sites_by_body.find(l.name); it != sites_by_body.end())
      for (const Site* s : it->second)
        xml << in << "<site name=\"" << s->name << "\" type=\"" << (s->sphere ? "sphere" : "box")
            << "\" size=\"" << vec(s->size.data(), s->sphere ? 1 : 3) << "\" pos=\""
            << vec(s->pos) << "\" class=\"touch\"/>\n";
    std::vector<std::pair<int, const urdf::Link*>> kids;
    for (const auto& c : l.child_links)
      kids.emplace_back(order_of(c->parent_joint->name), c.get());
    std::stable_sort(kids.begin(), kids.end(),
                     [](const auto& a, const auto& b) { return a.first < b.first; });
    for (const auto& k : kids) body(*k.second, in, nullptr);
    xml << indent << "</body>\n";
  }
};

std::shared_ptr<urdf::ModelInterface> read_urdf(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw std::runtime_error("cannot open URDF file '" + path + "'");
  std::stringstream ss;
  ss << in.rdbuf();
  auto model = urdf::parseURDF(ss.str());
  if (!model) throw std::runtime_error("failed to parse URDF file '" + path + "'");
  for (const auto& name : kJointOrder) {
    const auto j = model->getJoint(name);
    if (!j) throw std::runtime_error(path + ": missing joint '" + name + "'");
    if (j->type != urdf::Joint::REVOLUTE || !j->limits)
      throw std::runtime_error(path + ": joint '" + name + "' must be revolute with limits");
  }
  return model;
}

// Frame of `link` relative to the root link, with the given joint angles (others zero).
Frame link_pose(const urdf::ModelInterface& urdf, const std::string& link,
                const std::map<std::string, double>& q) {
  Frame f;
  for (auto l = urdf.getLink(link); l && l->parent_joint; l = l->getParent()) {
    const auto& j = *l->parent_joint;
    Frame jf = to_frame(j.parent_to_joint_origin_transform);
    if (auto it = q.find(j.name); it != q.end())
      jf.q = qmul(jf.q, qaxis({j.axis.x, j.axis.y, j.axis.z}, it->second));
    f = jf * f;
  }
  return f;
}

double ctrl_center(const urdf::ModelInterface& urdf, const std::string& joint) {
  const auto j = urdf.getJoint(joint);
  return 0.5 * (j->limits->lower + j->limits->upper);
}

// The neutral pose: what zero action holds (every actuator at the middle of its ctrlrange;
// J1 = J2 = half the tendon's middle).
std::map<std::string, double> neutral_pose(const urdf::ModelInterface& urdf) {
  std::map<std::string, double> q;
  for (const auto& a : kActuators) {
    if (a.joint.back() == '0') {
      const std::string f = a.joint.substr(0, a.joint.size() - 1);
      q[f + "1"] = q[f + "2"] = kTendonRange / 4;
    } else {
      q[a.joint] = ctrl_center(urdf, a.joint);
    }
  }
  return q;
}

double kp_of(const std::string& joint) {
  for (const auto& a : kActuators)
    if (a.joint == joint) return a.kp;
  return 1;
}

// Mass and mass-weighted centre (in the frame of `link`) of the subtree below `link`, pose q.
void subtree_mass(const urdf::ModelInterface& urdf, const urdf::Link& link, const Frame& f,
                  const std::map<std::string, double>& q, double& mass, V3& moment) {
  if (link.inertial) {
    const V3 c = (f * to_frame(link.inertial->origin)).p;
    mass += link.inertial->mass;
    for (int k = 0; k < 3; ++k) moment[k] += link.inertial->mass * c[k];
  }
  for (const auto& c : link.child_links) {
    const auto& j = *c->parent_joint;
    Frame jf = to_frame(j.parent_to_joint_origin_transform);
    if (auto it = q.find(j.name); it != q.end())
      jf.q = qmul(jf.q, qaxis({j.axis.x, j.axis.y, j.axis.z}, it->second));
    subtree_mass(urdf, *c, f * jf, q, mass, moment);
  }
}

struct Scene {
  Frame root;       // rh_forearm in the world
  Frame palm;       // rh_palm in the world at the neutral wrist
  std::vector<double> pen;  // xyz + quat wxyz
  std::map<std::string, double> neutral;
};

Scene scene_placement(const urdf::ModelInterface& urdf) {
  // Level the palm where zero action holds it: the wrist at its actuators' mid-range, less the
  // static sag of WRJ1 under the hand's weight (gravity along the palm's +y once the palm faces
  // up; the position servo settles at torque / kp below its target).
  const auto neutral = neutral_pose(urdf);
  double mass = 0;
  V3 moment{0, 0, 0};
  subtree_mass(urdf, *urdf.getLink("rh_palm"), Frame{}, neutral, mass, moment);
  const double sag = 9.81 * moment[2] / kp_of("rh_WRJ1");  // |torque about x| / kp
  auto neutral_held = neutral;
  neutral_held["rh_WRJ1"] -= sag;
  const std::map<std::string, double> wrist = {
      {"rh_WRJ2", neutral.at("rh_WRJ2")}, {"rh_WRJ1", neutral_held.at("rh_WRJ1") + kPalmTilt}};
  const Frame palm_in_root = link_pose(urdf, "rh_palm", wrist);
  Scene s;
  s.palm = {kPalmWorld, kPlace};
  // root * palm_in_root = palm  =>  root = palm * inverse(palm_in_root)
  const Q4 qi{palm_in_root.q[0], -palm_in_root.q[1], -palm_in_root.q[2], -palm_in_root.q[3]};
  const V3 pi = qrot(qi, palm_in_root.p);
  s.root = s.palm * Frame{{-pi[0], -pi[1], -pi[2]}, qi};
  const V3 p = (s.palm * Frame{kPenOnPalm, {1, 0, 0, 0}}).p;
  // the pen's axis (its z) along kPenAxisOnPalm: rotate z onto it about z x axis
  const V3& a = kPenAxisOnPalm;
  const double na = std::sqrt(a[0] * a[0] + a[1] * a[1] + a[2] * a[2]);
  const Q4 q = qmul(s.palm.q, qaxis({-a[1], a[0], 0}, std::acos(a[2] / na)));
  s.pen = {p[0], p[1], p[2], q[0], q[1], q[2], q[3]};
  s.neutral = neutral_held;
  return s;
}

std::string generate(const urdf::ModelInterface& urdf, const std::string& file,
                     const HandModelConfig& cfg) {
  const auto sites = touch_layout(urdf, file);
  const Scene scene = scene_placement(urdf);
  Writer w{urdf, file, {}, {}, {}, {}};
  // Neighbouring fingers that overlap in the neutral pose (the cupped little finger's middle
  // and distal run into the ring finger's): not counted as contacts.
  for (const char* a : {"rh_rfmiddle", "rh_rfdistal"})
    for (const char* b : {"rh_lfmiddle", "rh_lfdistal"}) w.excludes.emplace_back(a, b);
  if (cfg.touch_sensors)
    for (const auto& s : sites) w.sites_by_body[s.body].push_back(&s);
  std::ostringstream& x = w.xml;
  x << "<!-- Generated by tgrl_envs (hand_model.cpp) from " << file << " -->\n"
    << "<mujoco model=\"shadow_hand_pen\">\n"
    << "  <compiler angle=\"radian\" inertiafromgeom=\"auto\"/>\n"
    << "  <option timestep=\"" << num(cfg.timestep)
    << "\" iterations=\"20\" cone=\"elliptic\" impratio=\"10\"/>\n"
    << "  <size njmax=\"600\" nconmax=\"150\"/>\n"
    << "  <visual><global offwidth=\"1280\" offheight=\"960\"/><quality shadowsize=\"2048\"/>"
       "</visual>\n"
    << "  <default>\n"
    << "    <geom friction=\"1 0.005 0.001\" condim=\"3\" solref=\"0.02 1\""
       " solimp=\"0.9 0.95 0.001\"/>\n"
    << "    <default class=\"touch\"><site group=\"3\" rgba=\"0.9 0.3 0.3 0.25\"/></default>\n"
    << "  </default>\n"
    << "  <asset>\n"
    << "    <texture name=\"grid\" type=\"2d\" builtin=\"checker\" rgb1=\"0.2 0.3 0.4\""
       " rgb2=\"0.1 0.2 0.3\" width=\"256\" height=\"256\"/>\n"
    << "    <material name=\"grid\" texture=\"grid\" texrepeat=\"8 8\" reflectance=\"0.1\"/>\n"
    << "  </asset>\n"
    << "  <worldbody>\n"
    << "    <light name=\"top\" pos=\"0 0 1.5\" dir=\"0 0 -1\" directional=\"true\"/>\n"
    << "    <geom name=\"floor\" type=\"plane\" size=\"1 1 0.05\" pos=\"0 0 0\""
       " material=\"grid\"/>\n";
  const auto root = urdf.getRoot();
  w.body(*root, "    ", &scene.root);
  const auto& pen = scene.pen;
  x << "    <body name=\"pen\" pos=\"" << vec(&pen[0], 3) << "\" quat=\"" << vec(&pen[3], 4)
    << "\">\n"
    << "      <freejoint name=\"pen_joint\"/>\n"
    << "      <geom name=\"pen\" type=\"capsule\" size=\"" << num(kPenRadius) << " "
    << num(kPenHalfLength) << "\" density=\"" << num(kPenDensity)
    << "\" condim=\"4\" friction=\"1 0.005 0.0001\" rgba=\"0.9 0.75 0.1 1\"/>\n"
    << "      <site name=\"pen_tip\" pos=\"0 0 " << num(kPenHalfLength) << "\" size=\"0.003\""
    << " rgba=\"0.8 0.1 0.1 1\"/>\n"
    << "    </body>\n"
    << "    <body name=\"goal\" mocap=\"true\" pos=\"" << num(pen[0]) << " " << num(pen[1])
    << " " << num(pen[2] + 0.15) << "\" quat=\"" << vec(&pen[3], 4) << "\">\n"
    << "      <geom name=\"goal\" type=\"capsule\" size=\"" << num(kPenRadius) << " "
    << num(kPenHalfLength) << "\" contype=\"0\" conaffinity=\"0\" group=\"1\""
    << " rgba=\"0.9 0.75 0.1 0.35\"/>\n"
    << "      <site name=\"goal_tip\" pos=\"0 0 " << num(kPenHalfLength) << "\" size=\"0.003\""
    << " rgba=\"0.8 0.1 0.1 0.5\"/>\n"
    << "    </body>\n"
    << "  </worldbody>\n";
  // home: the neutral pose (zero action) with the pen on the palm
  x << "  <keyframe>\n    <key name=\"home\" qpos=\"";
  for (const auto& j : w.joint_emit_order) {
    const auto it = scene.neutral.find(j);
    x << num(it == scene.neutral.end() ? 0.0 : it->second) << " ";
  }
  x << vec(&pen[0], 7) << "\" ctrl=\"";
  for (size_t a = 0; a < kActuators.size(); ++a) {
    const auto& j = kActuators[a].joint;
    x << (a ? " " : "")
      << num(j.back() == '0' ? kTendonRange / 2 : ctrl_center(urdf, j));
  }
  x << "\"/>\n  </keyframe>\n";
  x << "  <contact>\n";
  for (const auto& e : w.excludes)
    x << "    <exclude body1=\"" << e.first << "\" body2=\"" << e.second << "\"/>\n";
  x << "  </contact>\n";
  x << "  <tendon>\n";
  for (const char* f : kFingers) {
    std::string F(f);
    for (auto& ch : F) ch = static_cast<char>(std::toupper(ch));
    x << "    <fixed name=\"rh_" << F << "J0\" limited=\"true\" range=\"0 " << num(kTendonRange)
      << "\">\n"
      << "      <joint joint=\"rh_" << F << "J2\" coef=\"1\"/>\n"
      << "      <joint joint=\"rh_" << F << "J1\" coef=\"1\"/>\n"
      << "    </fixed>\n";
  }
  x << "  </tendon>\n";
  x << "  <actuator>\n";
  for (const auto& a : kActuators) {
    const bool tendon = a.joint.back() == '0';
    double lo = 0, hi = kTendonRange;
    if (!tendon) {
      const auto j = urdf.getJoint(a.joint);
      lo = j->limits->lower;
      hi = j->limits->upper;
    }
    x << "    <position name=\"rh_A_" << a.joint.substr(3) << "\" "
      << (tendon ? "tendon" : "joint") << "=\"" << a.joint << "\" kp=\"" << num(a.kp)
      << "\" ctrllimited=\"true\" ctrlrange=\"" << num(lo) << " " << num(hi)
      << "\" forcelimited=\"true\" forcerange=\"" << num(-a.force) << " " << num(a.force)
      << "\"/>\n";
  }
  x << "  </actuator>\n";
  if (cfg.touch_sensors) {
    x << "  <sensor>\n";
    for (const auto& s : sites) x << "    <touch name=\"" << s.name << "\" site=\"" << s.name << "\"/>\n";
    x << "  </sensor>\n";
  }
  x << "</mujoco>\n";
  return x.str();
}

}  // namespace

std::string default_hand_urdf_path() {
  if (const char* e = std::getenv("TGRL_URDF"); e && *e) return e;
  return std::string(TGRL_SOURCE_DIR) + "/urdf/shadow_hand.urdf";
}

mjModel* compile_mjcf(const std::string& xml) {
  // mjVFS is ~2 MB (file name table): keep it off the stack.
  auto vfs = std::make_unique<mjVFS>();
  mj_defaultVFS(vfs.get());
  const char* name = "shadow_hand_pen.xml";
  if (mj_makeEmptyFileVFS(vfs.get(), name, static_cast<int>(xml.size())) != 0)
    throw std::runtime_error("compile_mjcf: cannot create the virtual file");
  const int i = mj_findFileVFS(vfs.get(), name);
  std::memcpy(vfs->filedata[i], xml.data(), xml.size());
  char err[1024] = "";
  mjModel* m = mj_loadXML(name, vfs.get(), err, sizeof(err));
  mj_deleteVFS(vfs.get());
  if (!m) throw std::runtime_error(std::string("MuJoCo could not compile the hand model: ") + err);
  return m;
}

std::string generate_hand_mjcf(const std::string& urdf_path, const HandModelConfig& cfg) {
  const std::string path = urdf_path.empty() ? default_hand_urdf_path() : urdf_path;
  const auto urdf = read_urdf(path);
  return generate(*urdf, path, cfg);
}

HandModel::~HandModel() {
  if (m_) mj_deleteModel(m_);
}

std::unique_ptr<HandModel> HandModel::load(const HandModelConfig& cfg) {
  if (!(cfg.timestep > 0) || cfg.timestep > 0.05)
    throw std::runtime_error("HandModel: timestep must be in (0, 0.05]");
  std::unique_ptr<HandModel> h(new HandModel());
  const std::string path = cfg.urdf_path.empty() ? default_hand_urdf_path() : cfg.urdf_path;
  const auto urdf = read_urdf(path);
  h->mjcf_ = generate(*urdf, path, cfg);
  h->m_ = compile_mjcf(h->mjcf_);
  const mjModel* m = h->m_;
  auto need = [&](int type, const std::string& name) {
    const int id = mj_name2id(m, type, name.c_str());
    if (id < 0) throw std::runtime_error("HandModel: compiled model lacks '" + name + "'");
    return id;
  };
  for (const auto& name : kJointOrder) {
    const int id = need(mjOBJ_JOINT, name);
    h->joints_.push_back({name, m->jnt_range[2 * id], m->jnt_range[2 * id + 1],
                          m->jnt_qposadr[id], m->jnt_dofadr[id]});
  }
  for (int a = 0; a < m->nu; ++a)
    h->actuators_.push_back({mj_id2name(m, mjOBJ_ACTUATOR, a), m->actuator_ctrlrange[2 * a],
                             m->actuator_ctrlrange[2 * a + 1]});
  for (int s = 0; s < m->nsensor; ++s)
    if (m->sensor_type[s] == mjSENS_TOUCH) {
      if (h->touch_adr_ < 0) h->touch_adr_ = m->sensor_adr[s];
      h->touch_names_.push_back(mj_id2name(m, mjOBJ_SENSOR, s));
    }
  h->pen_body_ = need(mjOBJ_BODY, "pen");
  const int pj = need(mjOBJ_JOINT, "pen_joint");
  h->pen_qpos_adr_ = m->jnt_qposadr[pj];
  h->pen_dof_adr_ = m->jnt_dofadr[pj];
  h->goal_mocap_ = m->body_mocapid[need(mjOBJ_BODY, "goal")];
  h->palm_body_ = need(mjOBJ_BODY, "rh_palm");
  h->pen_initial_pose_.assign(m->qpos0 + h->pen_qpos_adr_, m->qpos0 + h->pen_qpos_adr_ + 7);
  const int key = need(mjOBJ_KEY, "home");
  h->home_qpos_.assign(m->key_qpos + key * m->nq, m->key_qpos + (key + 1) * m->nq);
  h->home_ctrl_.assign(m->key_ctrl + key * m->nu, m->key_ctrl + (key + 1) * m->nu);
  return h;
}

}  // namespace tgrl::envs
