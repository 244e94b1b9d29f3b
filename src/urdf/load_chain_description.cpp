// Reading a serial chain out of a URDF.
//
// urdfdom is the parser of record: it decides what a URDF element means (defaults, rpy → rotation,
// required attributes). Around it we add what it lacks for our purpose:
//  - a depth scan and a TinyXML pre-parse, so that input which would crash TinyXML never reaches
//    it, and so that "not XML" and "not a robot" get a precise message with a line number;
//  - capture of urdfdom's console messages, which become the detail of our LoadError;
//  - our own graph of links and joints (urdfdom lets self-loops, links with two parents and
//    cycles through), walked iteratively with every structural check;
//  - the chain proper: root → tip path, fixed and locked joints folded into origins, bodies
//    rigidly attached merged, numbers checked for finiteness and physical consistency.
#include <conga/urdf/load_chain_description.hpp>

#include <urdf_parser/urdf_parser.h>
#include <Eigen/Geometry>
#include <algorithm>
#include <cctype>
#include <cmath>
#include <fstream>
#include <iterator>
#include <limits>
#include <map>
#include <optional>
#include <sstream>
#include <string>
#include <system_error>
#include <utility>
#include <vector>

#include "console_capture.hpp"
#include "inertia.hpp"
#include "xml_precheck.hpp"

namespace conga::urdf {
namespace {

// Limits of what we hand to TinyXML. A URDF nests a handful of levels (robot/link/visual/
// geometry/mesh, or gazebo plugin blocks a few more); 256 leaves room for anything sane while
// staying far from TinyXML's stack overflow even under AddressSanitizer.
constexpr std::size_t kMaxNestingDepth = 256;
constexpr std::size_t kMaxInputBytes = std::size_t{256} << 20;  // 256 MiB
// How many of urdfdom's messages, and how many characters of each, go into an exception.
constexpr std::size_t kMaxReportedMessages = 6;
constexpr std::size_t kMaxMessageChars = 240;

std::string in_quotes(std::string_view name) {
  constexpr std::size_t kMaxNameChars = 120;
  std::string out = "'";
  if (name.size() > kMaxNameChars) {
    out.append(name.substr(0, kMaxNameChars));
    out += "...";
  } else {
    out.append(name);
  }
  out += "'";
  return out;
}

std::string number(double value) {
  std::ostringstream out;
  out.precision(10);
  out << value;
  return out.str();
}

// Where each <link>/<joint> element starts in the text, from the TinyXML pre-parse.
struct SourceLines {
  std::map<std::string, int, std::less<>> links;
  std::map<std::string, int, std::less<>> joints;
};

class Loader {
 public:
  Loader(std::string source, const LoadOptions& options)
      : source_(std::move(source)), options_(options) {}

  ChainDescription load(std::string_view xml);

 private:
  // ---- the graph ------------------------------------------------------------------------------
  struct Node {  // a link
    std::string name;
    const ::urdf::Link* link = nullptr;
    int parent_joint = -1;
    std::vector<int> child_joints;
  };
  struct Edge {  // a joint
    std::string name;
    const ::urdf::Joint* joint = nullptr;
    int parent = -1;
    int child = -1;
    bool locked = false;
    double locked_value = 0.0;
  };

  [[noreturn]] void fail(std::string element, std::string detail) const {
    throw LoadError(source_, std::move(element), std::move(detail));
  }
  std::string link_element(std::string_view name) const {
    std::string out = "link " + in_quotes(name);
    if (auto it = lines_.links.find(name); it != lines_.links.end()) {
      out += " (line " + std::to_string(it->second) + ")";
    }
    return out;
  }
  std::string joint_element(std::string_view name) const {
    std::string out = "joint " + in_quotes(name);
    if (auto it = lines_.joints.find(name); it != lines_.joints.end()) {
      out += " (line " + std::to_string(it->second) + ")";
    }
    return out;
  }

  void precheck_and_index(std::string_view xml);
  template <class RawJoint>
  void check_raw_cycles(const std::vector<RawJoint>& joints) const;
  ::urdf::ModelInterfaceSharedPtr parse_with_urdfdom(std::string_view xml);
  void report_urdfdom_failure(const std::vector<std::string>& messages) const;
  void build_graph(const ::urdf::ModelInterface& model);
  void check_structure() const;
  void apply_options();
  int find_link(std::string_view name) const;
  int choose_root() const;
  int choose_tip(int root) const;
  std::vector<int> path_joints(int root, int tip) const;
  Eigen::Isometry3d origin_of(const Edge& edge) const;
  Eigen::Vector3d axis_of(const Edge& edge) const;
  Eigen::Isometry3d locked_motion(const Edge& edge) const;
  JointDescription::Limits limits_of(const Edge& edge) const;
  std::optional<detail::MassProperties> inertial_of(const Node& node) const;
  ChainDescription walk(int root, int tip, const std::vector<int>& path);

  std::string source_;
  const LoadOptions& options_;
  SourceLines lines_;
  std::vector<Node> nodes_;
  std::vector<Edge> edges_;
  std::map<std::string, int, std::less<>> node_index_;
  std::map<std::string, int, std::less<>> edge_index_;
};

// ---- input checks before urdfdom ----------------------------------------------------------------

void Loader::precheck_and_index(std::string_view xml) {
  if (xml.size() > kMaxInputBytes) {
    fail("XML", "input of " + std::to_string(xml.size()) + " bytes is larger than the " +
                    std::to_string(kMaxInputBytes >> 20) + " MiB the loader accepts");
  }
  if (const std::size_t nul = xml.find('\0'); nul != std::string_view::npos) {
    fail("XML", "contains a NUL byte at offset " + std::to_string(nul) + ": not an XML text");
  }
  if (detail::element_depth(xml, kMaxNestingDepth) > kMaxNestingDepth) {
    fail("XML", "elements are nested deeper than " + std::to_string(kMaxNestingDepth) +
                    " levels; no URDF needs that, and the XML parser would exhaust the stack");
  }

  const std::string text(xml);
  TiXmlDocument document;
  const char* const parsed_to = document.Parse(text.c_str());  // as urdfdom calls it
  if (document.Error()) {
    std::string what = "not well-formed XML: ";
    if (document.ErrorId() == TiXmlBase::TIXML_ERROR_DOCUMENT_EMPTY) {
      what += "no element found (an empty file, or plain text)";
    } else {
      what += document.ErrorDesc() != nullptr ? document.ErrorDesc() : "parse error";
    }
    if (document.ErrorRow() > 0) {
      what += " (line " + std::to_string(document.ErrorRow()) + ", column " +
              std::to_string(document.ErrorCol()) + ")";
    }
    fail("XML", what);
  }
  const TiXmlElement* robot = document.FirstChildElement("robot");
  if (robot == nullptr) {
    const TiXmlElement* top = document.RootElement();
    std::string what = "no <robot> element at the top level";
    if (top != nullptr && top->Value() != nullptr) {
      what += " (found <" + std::string(top->Value()).substr(0, 60) + ">)";
    }
    fail("<robot>", what + ": not a URDF");
  }
  // Exactly one top-level element, the <robot>: a second <robot> or any other element or text
  // before or after it would otherwise be ignored without a word.
  for (const TiXmlNode* node = document.FirstChild(); node != nullptr; node = node->NextSibling()) {
    if (node == robot) continue;
    const int type = node->Type();
    if (type == TiXmlNode::TINYXML_COMMENT || type == TiXmlNode::TINYXML_DECLARATION ||
        type == TiXmlNode::TINYXML_UNKNOWN)  // <!DOCTYPE …>
      continue;
    std::string what;
    if (type == TiXmlNode::TINYXML_ELEMENT) {
      what = "a second top-level element <" +
             std::string(node->Value() != nullptr ? node->Value() : "").substr(0, 60) + ">";
    } else {
      what = "text or markup outside the <robot> element";
    }
    if (node->Row() > 0) what += " (line " + std::to_string(node->Row()) + ")";
    fail("<robot>", what + ": a URDF has exactly one top-level <robot>");
  }
  // TinyXML stops, without an error, at text that does not start a node.
  if (parsed_to != nullptr) {
    std::size_t offset = static_cast<std::size_t>(parsed_to - text.c_str());
    while (offset < text.size() && std::isspace(static_cast<unsigned char>(text[offset]))) ++offset;
    if (offset < text.size()) {
      const auto line =
          1 + std::count(text.begin(), text.begin() + static_cast<long>(offset), '\n');
      fail("<robot>", "text after the <robot> element (line " + std::to_string(line) +
                          "): a URDF has exactly one top-level <robot>");
    }
  }
  struct RawJoint {
    std::string name, parent, child;
  };
  std::vector<RawJoint> raw_joints;
  for (const TiXmlElement* e = robot->FirstChildElement(); e != nullptr;
       e = e->NextSiblingElement()) {
    const char* name = e->Attribute("name");
    if (name == nullptr || e->Value() == nullptr) continue;
    const std::string_view tag = e->Value();
    if (tag == "link") lines_.links.emplace(name, e->Row());
    if (tag != "joint") continue;
    lines_.joints.emplace(name, e->Row());
    const TiXmlElement* parent = e->FirstChildElement("parent");
    const TiXmlElement* child = e->FirstChildElement("child");
    const char* parent_link = parent != nullptr ? parent->Attribute("link") : nullptr;
    const char* child_link = child != nullptr ? child->Attribute("link") : nullptr;
    if (parent_link != nullptr && child_link != nullptr) {
      raw_joints.push_back({name, parent_link, child_link});
    }
  }
  check_raw_cycles(raw_joints);
}

// urdfdom links each parent to its children with owning pointers, so a loop of joints in the
// file (a link that is its own ancestor) becomes a reference cycle that urdfdom never frees, even
// when it then rejects the model. Such files are refused here, from the text, before urdfdom
// builds anything. A link with two parents but no loop is left to the checks on the model.
template <class RawJoint>
void Loader::check_raw_cycles(const std::vector<RawJoint>& joints) const {
  std::map<std::string_view, std::vector<std::size_t>> children;  // parent link → joint indices
  for (std::size_t j = 0; j < joints.size(); ++j) {
    if (joints[j].parent == joints[j].child) {
      fail(joint_element(joints[j].name),
           "connects link " + in_quotes(joints[j].parent) + " to itself");
    }
    children[joints[j].parent].push_back(j);
  }
  // Iterative depth-first search over links; meeting a link that is still open closes a loop.
  enum class State : unsigned char { open, done };
  std::map<std::string_view, State> state;
  for (const auto& [start, unused] : children) {
    if (state.count(start) != 0) continue;
    std::vector<std::pair<std::string_view, std::size_t>> stack{{start, 0}};
    state[start] = State::open;
    while (!stack.empty()) {
      auto& [link, next] = stack.back();
      const auto it = children.find(link);
      if (it == children.end() || next >= it->second.size()) {
        state[link] = State::done;
        stack.pop_back();
        continue;
      }
      const RawJoint& joint = joints[it->second[next++]];
      const std::string_view child = joint.child;
      const auto seen = state.find(child);
      if (seen == state.end()) {
        state[child] = State::open;
        stack.emplace_back(child, 0);
      } else if (seen->second == State::open) {
        fail(link_element(child), "lies on a cycle of joints (closed by joint " +
                                      in_quotes(joint.name) + "): a URDF must be a tree");
      }
    }
  }
}

// urdfdom names the element it choked on as "joint [x]", "Joint [x]", "link [x]", "Link [x]" or
// "link 'x'"; find the first such mention so that LoadError::element() is precise.
std::optional<std::pair<std::string, std::string>> named_element(std::string_view message) {
  for (const std::string_view kind : {"joint", "link"}) {
    std::size_t from = 0;
    while (from < message.size()) {
      std::size_t at = std::string_view::npos;
      for (const char first : {kind[0], static_cast<char>(kind[0] - 'a' + 'A')}) {
        std::string pattern(kind);
        pattern[0] = first;
        const std::size_t hit = message.find(pattern, from);
        if (hit < at) at = hit;
      }
      if (at == std::string_view::npos) break;
      std::size_t open = at + kind.size();
      if (open + 1 < message.size() && message[open] == ' ' &&
          (message[open + 1] == '[' || message[open + 1] == '\'')) {
        const char close = message[open + 1] == '[' ? ']' : '\'';
        const std::size_t end = message.find(close, open + 2);
        if (end != std::string_view::npos) {
          return std::make_pair(std::string(kind),
                                std::string(message.substr(open + 2, end - open - 2)));
        }
      }
      from = at + 1;
    }
  }
  return std::nullopt;
}

void Loader::report_urdfdom_failure(const std::vector<std::string>& messages) const {
  std::string element = "<robot>";
  for (const std::string& message : messages) {
    if (auto named = named_element(message)) {
      element =
          named->first == "joint" ? joint_element(named->second) : link_element(named->second);
      break;
    }
  }
  std::string what = "urdfdom rejected the model";
  if (messages.empty()) {
    what += " without saying why";
  } else {
    what += ": ";
    for (std::size_t i = 0; i < messages.size() && i < kMaxReportedMessages; ++i) {
      if (i > 0) what += "; ";
      std::string message = messages[i];
      while (!message.empty() && (message.back() == '\n' || message.back() == ' ')) {
        message.pop_back();
      }
      if (message.size() > kMaxMessageChars) message = message.substr(0, kMaxMessageChars) + "...";
      what += message;
    }
    if (messages.size() > kMaxReportedMessages) {
      what += "; (" + std::to_string(messages.size() - kMaxReportedMessages) + " more)";
    }
  }
  fail(element, what);
}

::urdf::ModelInterfaceSharedPtr Loader::parse_with_urdfdom(std::string_view xml) {
  ::urdf::ModelInterfaceSharedPtr model;
  std::vector<std::string> messages;
  std::string exception_text;
  {
    detail::ConsoleCapture capture;
    try {
      model = ::urdf::parseURDF(std::string(xml));
    } catch (const std::exception& error) {
      exception_text = error.what();
      model.reset();
    } catch (...) {
      exception_text = "an exception of unknown type";
      model.reset();
    }
    messages = capture.errors();
  }
  if (!exception_text.empty()) messages.push_back("urdfdom threw: " + exception_text);
  // urdfdom sometimes logs an error and carries on (a link whose <inertial> it cannot read comes
  // back without one): any error it reports fails the load.
  if (model == nullptr || !messages.empty()) report_urdfdom_failure(messages);
  return model;
}

// ---- the graph ----------------------------------------------------------------------------------

void Loader::build_graph(const ::urdf::ModelInterface& model) {
  for (const auto& [name, link] : model.links_) {
    if (link == nullptr) fail(link_element(name), "urdfdom returned an empty link record");
    node_index_.emplace(name, static_cast<int>(nodes_.size()));
    nodes_.push_back(Node{name, link.get(), -1, {}});
  }
  if (nodes_.empty()) fail("<robot>", "the robot has no links");
  for (const auto& [name, joint] : model.joints_) {
    if (joint == nullptr) fail(joint_element(name), "urdfdom returned an empty joint record");
    Edge edge;
    edge.name = name;
    edge.joint = joint.get();
    const auto parent = node_index_.find(joint->parent_link_name);
    const auto child = node_index_.find(joint->child_link_name);
    if (parent == node_index_.end()) {
      fail(joint_element(name), "parent link " + in_quotes(joint->parent_link_name) + " not found");
    }
    if (child == node_index_.end()) {
      fail(joint_element(name), "child link " + in_quotes(joint->child_link_name) + " not found");
    }
    edge.parent = parent->second;
    edge.child = child->second;
    if (edge.parent == edge.child) {
      fail(joint_element(name),
           "connects link " + in_quotes(joint->parent_link_name) + " to itself");
    }
    const int index = static_cast<int>(edges_.size());
    Node& child_node = nodes_[static_cast<std::size_t>(edge.child)];
    if (child_node.parent_joint >= 0) {
      fail(link_element(child_node.name),
           "is the child of two joints, " +
               in_quotes(edges_[static_cast<std::size_t>(child_node.parent_joint)].name) + " and " +
               in_quotes(name) + ": a URDF must be a tree");
    }
    child_node.parent_joint = index;
    nodes_[static_cast<std::size_t>(edge.parent)].child_joints.push_back(index);
    edge_index_.emplace(name, index);
    edges_.push_back(std::move(edge));
  }
  // Children in the order the file lists the joints, so that frames come out in file order.
  for (Node& node : nodes_) {
    std::sort(node.child_joints.begin(), node.child_joints.end(), [&](int a, int b) {
      const auto line = [&](int e) {
        const auto it = lines_.joints.find(edges_[static_cast<std::size_t>(e)].name);
        return it == lines_.joints.end() ? std::numeric_limits<int>::max() : it->second;
      };
      return std::make_pair(line(a), a) < std::make_pair(line(b), b);
    });
  }
}

// With at most one parent per link (checked above), a cycle is a loop of parent pointers: walk up
// from every link, and meeting a link of the walk in progress again closes a loop.
void Loader::check_structure() const {
  enum class State : unsigned char { unvisited, on_walk, done };
  std::vector<State> state(nodes_.size(), State::unvisited);
  std::vector<std::size_t> walk;
  for (std::size_t start = 0; start < nodes_.size(); ++start) {
    walk.clear();
    std::size_t at = start;
    while (state[at] != State::done) {
      if (state[at] == State::on_walk) {
        const Edge& edge = edges_[static_cast<std::size_t>(nodes_[at].parent_joint)];
        fail(link_element(nodes_[at].name), "lies on a cycle of joints (through joint " +
                                                in_quotes(edge.name) + "): a URDF must be a tree");
      }
      state[at] = State::on_walk;
      walk.push_back(at);
      const int up = nodes_[at].parent_joint;
      if (up < 0) break;
      at = static_cast<std::size_t>(edges_[static_cast<std::size_t>(up)].parent);
    }
    for (const std::size_t w : walk) state[w] = State::done;
  }
}

int Loader::find_link(std::string_view name) const {
  const auto it = node_index_.find(name);
  return it == node_index_.end() ? -1 : it->second;
}

void Loader::apply_options() {
  for (const auto& [name, value] : options_.lock_joints) {
    const auto it = edge_index_.find(name);
    if (it == edge_index_.end()) {
      fail("option lock_joints", "the URDF has no joint named " + in_quotes(name));
    }
    Edge& edge = edges_[static_cast<std::size_t>(it->second)];
    const int type = edge.joint->type;
    if (type != ::urdf::Joint::REVOLUTE && type != ::urdf::Joint::CONTINUOUS &&
        type != ::urdf::Joint::PRISMATIC) {
      fail("option lock_joints",
           joint_element(name) + " is not a revolute, continuous or prismatic joint");
    }
    if (!std::isfinite(value)) {
      fail("option lock_joints", "value for " + joint_element(name) + " is not finite");
    }
    const JointDescription::Limits limits = limits_of(edge);
    if (value < limits.lower || value > limits.upper) {
      fail("option lock_joints", "value " + number(value) + " for " + joint_element(name) +
                                     " is outside its limits [" + number(limits.lower) + ", " +
                                     number(limits.upper) + "]");
    }
    edge.locked = true;
    edge.locked_value = value;
  }
  // Followers of locked leaders are locked too; a chain of mimics settles in at most one pass per
  // joint.
  for (std::size_t pass = 0; pass < edges_.size(); ++pass) {
    bool changed = false;
    for (Edge& edge : edges_) {
      const auto& mimic = edge.joint->mimic;
      if (edge.locked || mimic == nullptr) continue;
      const auto leader = edge_index_.find(mimic->joint_name);
      if (leader == edge_index_.end()) continue;
      const Edge& lead = edges_[static_cast<std::size_t>(leader->second)];
      if (!lead.locked) continue;
      const double value = mimic->multiplier * lead.locked_value + mimic->offset;
      if (!std::isfinite(value)) {
        fail(joint_element(edge.name),
             "mimic of locked " + joint_element(lead.name) + " gives a non-finite position");
      }
      // The follower is held where its mimic puts it, so that position must be one it can take.
      const JointDescription::Limits limits = limits_of(edge);
      if (value < limits.lower || value > limits.upper) {
        fail(joint_element(edge.name), "mimic of locked " + joint_element(lead.name) +
                                           " puts it at " + number(value) +
                                           ", outside its limits [" + number(limits.lower) + ", " +
                                           number(limits.upper) + "]");
      }
      edge.locked = true;
      edge.locked_value = value;
      changed = true;
    }
    if (!changed) break;
  }
  for (const std::string& name : options_.exclude_links) {
    if (find_link(name) < 0) {
      fail("option exclude_links", "the URDF has no link named " + in_quotes(name));
    }
  }
}

int Loader::choose_root() const {
  if (!options_.root_link.empty()) {
    const int root = find_link(options_.root_link);
    if (root < 0)
      fail("option root_link", "the URDF has no link named " + in_quotes(options_.root_link));
    return root;
  }
  std::vector<int> roots;
  for (std::size_t i = 0; i < nodes_.size(); ++i) {
    if (nodes_[i].parent_joint < 0) roots.push_back(static_cast<int>(i));
  }
  if (roots.size() == 1) return roots.front();
  if (roots.empty()) fail("<robot>", "every link has a parent joint: the joints form a cycle");
  std::string names;
  for (std::size_t i = 0; i < roots.size() && i < 8; ++i) {
    names += (i > 0 ? ", " : "") + in_quotes(nodes_[static_cast<std::size_t>(roots[i])].name);
  }
  fail("<robot>", "several links have no parent (" + names + "): name the root link");
}

bool excluded(const LoadOptions& options, std::string_view name) {
  return options.exclude_links.find(name) != options.exclude_links.end();
}

int Loader::choose_tip(int root) const {
  if (!options_.tip_link.empty()) {
    const int tip = find_link(options_.tip_link);
    if (tip < 0)
      fail("option tip_link", "the URDF has no link named " + in_quotes(options_.tip_link));
    return tip;
  }
  std::vector<int> leaves;
  std::vector<int> stack{root};
  while (!stack.empty()) {
    const int at = stack.back();
    stack.pop_back();
    const Node& node = nodes_[static_cast<std::size_t>(at)];
    bool has_child = false;
    for (const int e : node.child_joints) {
      const int child = edges_[static_cast<std::size_t>(e)].child;
      if (excluded(options_, nodes_[static_cast<std::size_t>(child)].name)) continue;
      has_child = true;
      stack.push_back(child);
    }
    if (!has_child) leaves.push_back(at);
  }
  if (leaves.size() == 1) return leaves.front();
  std::sort(leaves.begin(), leaves.end(), [&](int a, int b) {
    return nodes_[static_cast<std::size_t>(a)].name < nodes_[static_cast<std::size_t>(b)].name;
  });
  std::string names;
  for (std::size_t i = 0; i < leaves.size() && i < 8; ++i) {
    names += (i > 0 ? ", " : "") + in_quotes(nodes_[static_cast<std::size_t>(leaves[i])].name);
  }
  if (leaves.size() > 8) names += ", ...";
  fail("option tip_link", "not given, and the tree below " +
                              link_element(nodes_[static_cast<std::size_t>(root)].name) + " has " +
                              std::to_string(leaves.size()) + " leaves (" + names +
                              "): name the tip link");
}

// Joints from root down to tip, or a LoadError when tip is not below root.
std::vector<int> Loader::path_joints(int root, int tip) const {
  std::vector<int> path;
  int at = tip;
  while (at != root) {
    const int up = nodes_[static_cast<std::size_t>(at)].parent_joint;
    if (up < 0 || path.size() > edges_.size()) {
      fail("option tip_link",
           "no path from root " + link_element(nodes_[static_cast<std::size_t>(root)].name) +
               " down to tip " + link_element(nodes_[static_cast<std::size_t>(tip)].name) +
               ": the tip is not below the root");
    }
    path.push_back(up);
    at = edges_[static_cast<std::size_t>(up)].parent;
  }
  std::reverse(path.begin(), path.end());
  return path;
}

// ---- reading one joint or link ------------------------------------------------------------------

Eigen::Isometry3d Loader::origin_of(const Edge& edge) const {
  const ::urdf::Pose& pose = edge.joint->parent_to_joint_origin_transform;
  const Eigen::Vector3d position(pose.position.x, pose.position.y, pose.position.z);
  const Eigen::Vector4d quaternion(pose.rotation.w, pose.rotation.x, pose.rotation.y,
                                   pose.rotation.z);
  if (!position.allFinite() || !quaternion.allFinite()) {
    fail(joint_element(edge.name), "<origin> is not finite");
  }
  if (quaternion.norm() < 0.5) fail(joint_element(edge.name), "<origin> has no valid rotation");
  Eigen::Isometry3d origin = Eigen::Isometry3d::Identity();
  origin.linear() = Eigen::Quaterniond(quaternion[0], quaternion[1], quaternion[2], quaternion[3])
                        .normalized()
                        .toRotationMatrix();
  origin.translation() = position;
  return origin;
}

Eigen::Vector3d Loader::axis_of(const Edge& edge) const {
  const ::urdf::Vector3& a = edge.joint->axis;
  const Eigen::Vector3d axis(a.x, a.y, a.z);
  if (!axis.allFinite()) fail(joint_element(edge.name), "<axis> is not finite");
  // stableNorm scales before squaring: norm() overflowed for "1e308 1e308 0", and the axis
  // became (0, 0, 0) without a word.
  const double length = axis.stableNorm();
  if (!(length > 1e-12)) {
    fail(joint_element(edge.name), "<axis> is the zero vector: the joint has no direction");
  }
  if (!std::isfinite(length)) fail(joint_element(edge.name), "<axis> is too long");
  const Eigen::Vector3d unit = axis / length;
  if (!(std::abs(unit.norm() - 1.0) <= 1e-12)) {
    fail(joint_element(edge.name), "<axis> cannot be normalised");
  }
  return unit;
}

Eigen::Isometry3d Loader::locked_motion(const Edge& edge) const {
  Eigen::Isometry3d motion = Eigen::Isometry3d::Identity();
  if (!edge.locked || edge.locked_value == 0.0) return motion;
  const Eigen::Vector3d axis = axis_of(edge);
  if (edge.joint->type == ::urdf::Joint::PRISMATIC) {
    motion.translation() = edge.locked_value * axis;
  } else {
    motion.linear() = Eigen::AngleAxisd(edge.locked_value, axis).toRotationMatrix();
  }
  return motion;
}

JointDescription::Limits Loader::limits_of(const Edge& edge) const {
  JointDescription::Limits limits;
  const auto& urdf_limits = edge.joint->limits;
  const int type = edge.joint->type;
  if (urdf_limits != nullptr) {
    if (!std::isfinite(urdf_limits->velocity) || !std::isfinite(urdf_limits->effort)) {
      fail(joint_element(edge.name), "<limit> velocity or effort is not finite");
    }
    if (urdf_limits->velocity < 0.0) {
      fail(joint_element(edge.name),
           "<limit> has a negative velocity " + number(urdf_limits->velocity));
    }
    if (urdf_limits->effort < 0.0) {
      fail(joint_element(edge.name),
           "<limit> has a negative effort " + number(urdf_limits->effort));
    }
    limits.velocity = urdf_limits->velocity;
    limits.effort = urdf_limits->effort;
    if (type == ::urdf::Joint::REVOLUTE || type == ::urdf::Joint::PRISMATIC) {
      if (!std::isfinite(urdf_limits->lower) || !std::isfinite(urdf_limits->upper)) {
        fail(joint_element(edge.name), "<limit> lower or upper is not finite");
      }
      if (urdf_limits->lower > urdf_limits->upper) {
        fail(joint_element(edge.name), "<limit> lower " + number(urdf_limits->lower) +
                                           " is above upper " + number(urdf_limits->upper));
      }
      limits.lower = urdf_limits->lower;
      limits.upper = urdf_limits->upper;
    }
  } else if (type == ::urdf::Joint::REVOLUTE || type == ::urdf::Joint::PRISMATIC) {
    // urdfdom insists on <limit> for these; keep the guard in case that ever changes.
    fail(joint_element(edge.name), "a revolute or prismatic joint needs a <limit> element");
  }
  return limits;  // continuous: position stays (−∞, +∞)
}

std::optional<detail::MassProperties> Loader::inertial_of(const Node& node) const {
  const auto& inertial = node.link->inertial;
  if (inertial == nullptr) return std::nullopt;
  detail::MassProperties body;
  body.mass = inertial->mass;
  body.inertia << inertial->ixx, inertial->ixy, inertial->ixz,  //
      inertial->ixy, inertial->iyy, inertial->iyz,              //
      inertial->ixz, inertial->iyz, inertial->izz;
  if (const auto why = detail::physical_inconsistency(body)) {
    fail(link_element(node.name), "<inertial>: " + *why);
  }
  const ::urdf::Pose& pose = inertial->origin;
  const Eigen::Vector3d position(pose.position.x, pose.position.y, pose.position.z);
  const Eigen::Vector4d quaternion(pose.rotation.w, pose.rotation.x, pose.rotation.y,
                                   pose.rotation.z);
  if (!position.allFinite() || !quaternion.allFinite() || quaternion.norm() < 0.5) {
    fail(link_element(node.name), "<inertial> <origin> is not a finite pose");
  }
  // The inertial frame sits at the centre of mass, its axes possibly turned (rpy); the tensor is
  // given in those axes. Express it in the link frame's axes, still about the centre of mass.
  Eigen::Isometry3d inertial_frame = Eigen::Isometry3d::Identity();
  inertial_frame.linear() =
      Eigen::Quaterniond(quaternion[0], quaternion[1], quaternion[2], quaternion[3])
          .normalized()
          .toRotationMatrix();
  inertial_frame.translation() = position;
  body.com = Eigen::Vector3d::Zero();
  return detail::transformed(body, inertial_frame);
}

// ---- the walk -----------------------------------------------------------------------------------

BodyInertia to_link_inertia(const detail::MassProperties& body, std::vector<std::string> links) {
  BodyInertia out;
  out.mass = body.mass;
  out.com = body.com;
  out.inertia = body.inertia;
  out.links = std::move(links);
  return out;
}

ChainDescription Loader::walk(int root, int tip, const std::vector<int>& path) {
  ChainDescription chain;
  chain.source = source_;
  chain.root_link = nodes_[static_cast<std::size_t>(root)].name;
  chain.tip_link = nodes_[static_cast<std::size_t>(tip)].name;

  // Which joints of the path move, and their index in the chain.
  std::vector<int> chain_index(edges_.size(), -1);
  for (const int e : path) {
    const Edge& edge = edges_[static_cast<std::size_t>(e)];
    const int type = edge.joint->type;
    if (excluded(options_, nodes_[static_cast<std::size_t>(edge.child)].name)) {
      fail("option exclude_links", link_element(nodes_[static_cast<std::size_t>(edge.child)].name) +
                                       " is on the path from root to tip");
    }
    if (type == ::urdf::Joint::FIXED || edge.locked) continue;
    if (type == ::urdf::Joint::FLOATING || type == ::urdf::Joint::PLANAR) {
      fail(joint_element(edge.name),
           std::string("is a ") + (type == ::urdf::Joint::FLOATING ? "floating" : "planar") +
               " joint on the path from root to tip; conga chains hold revolute, continuous and "
               "prismatic joints only");
    }
    if (type != ::urdf::Joint::REVOLUTE && type != ::urdf::Joint::CONTINUOUS &&
        type != ::urdf::Joint::PRISMATIC) {
      fail(joint_element(edge.name), "has a joint type conga does not know");
    }
    if (edge.joint->mimic != nullptr) {
      fail(joint_element(edge.name),
           "mimics joint " + in_quotes(edge.joint->mimic->joint_name) +
               " and lies on the path from root to tip; a chain has independent joints only "
               "(lock it, or its leader, with LoadOptions::lock_joints)");
    }
    chain_index[static_cast<std::size_t>(e)] = static_cast<int>(chain.joints.size());
    JointDescription joint;
    joint.name = edge.name;
    joint.type = type == ::urdf::Joint::REVOLUTE     ? JointDescription::Type::revolute
                 : type == ::urdf::Joint::CONTINUOUS ? JointDescription::Type::continuous
                                                     : JointDescription::Type::prismatic;
    joint.parent_link = nodes_[static_cast<std::size_t>(edge.parent)].name;
    joint.child_link = nodes_[static_cast<std::size_t>(edge.child)].name;
    joint.axis = axis_of(edge);
    joint.limits = limits_of(edge);
    chain.joints.push_back(std::move(joint));
  }

  // Walk the tree below the root. Every link either rides on a body (the base, −1, or the body of
  // a chain joint) at a fixed offset, or is unmodelled. Mass is merged as links are reached.
  const std::size_t body_count = chain.joints.size() + 1;  // slot 0 is the base body
  std::vector<detail::MassProperties> mass(body_count);
  std::vector<std::vector<std::string>> carried(body_count);

  struct Visit {
    int link;
    int body;  // −1 for the base, else chain joint index; unused when unmodelled
    Eigen::Isometry3d offset;
    bool modelled;
  };
  std::vector<Visit> stack{{root, -1, Eigen::Isometry3d::Identity(), true}};
  std::size_t visits = 0;
  while (!stack.empty()) {
    const Visit visit = stack.back();
    stack.pop_back();
    if (++visits > nodes_.size()) fail("<robot>", "the joint graph is not a tree");
    const Node& node = nodes_[static_cast<std::size_t>(visit.link)];
    if (!visit.modelled) {
      chain.unmodelled_links.push_back(node.name);
    } else {
      if (!visit.offset.matrix().allFinite()) {
        fail(link_element(node.name),
             "its pose overflows when the fixed joints above it are "
             "composed");
      }
      chain.frames.push_back(FrameDescription{node.name, visit.body, visit.offset});
      const std::size_t slot = static_cast<std::size_t>(visit.body + 1);
      carried[slot].push_back(node.name);
      if (const auto inertial = inertial_of(node)) {
        mass[slot] = detail::merged(mass[slot], detail::transformed(*inertial, visit.offset));
      }
    }
    // Push children in reverse so that they pop in file order.
    for (auto it = node.child_joints.rbegin(); it != node.child_joints.rend(); ++it) {
      const Edge& edge = edges_[static_cast<std::size_t>(*it)];
      const Node& child = nodes_[static_cast<std::size_t>(edge.child)];
      if (!visit.modelled || excluded(options_, child.name)) {
        stack.push_back({edge.child, -1, Eigen::Isometry3d::Identity(), false});
        continue;
      }
      const int index = chain_index[static_cast<std::size_t>(*it)];
      if (index >= 0) {
        // A chain joint: its origin is relative to the previous body (or, for the first joint,
        // to its own parent link, the rest going into `base`).
        JointDescription& joint = chain.joints[static_cast<std::size_t>(index)];
        const Eigen::Isometry3d origin = origin_of(edge);
        if (index == 0) {
          chain.base = visit.offset;
          joint.origin = origin;
        } else {
          joint.origin = visit.offset * origin;
        }
        stack.push_back({edge.child, index, Eigen::Isometry3d::Identity(), true});
        continue;
      }
      const int type = edge.joint->type;
      if (type == ::urdf::Joint::FIXED || edge.locked) {
        stack.push_back(
            {edge.child, visit.body, visit.offset * origin_of(edge) * locked_motion(edge), true});
      } else {
        // A movable joint off the path (an unlocked finger, a second arm): what hangs on it
        // moves on its own, and the chain cannot carry it.
        stack.push_back({edge.child, -1, Eigen::Isometry3d::Identity(), false});
      }
    }
  }

  // The tool: the tip's offset on the last body; with no movable joint, everything is `base`.
  const FrameDescription* tip_frame = chain.find_frame(chain.tip_link);
  if (tip_frame == nullptr) fail("option tip_link", "the tip link is not carried by the chain");
  if (chain.joints.empty()) {
    chain.base = tip_frame->offset;
  } else {
    chain.tool = tip_frame->offset;
  }

  for (std::size_t slot = 0; slot < body_count; ++slot) {
    const detail::MassProperties& body = mass[slot];
    const std::string owner =
        slot == 0 ? link_element(chain.root_link) : joint_element(chain.joints[slot - 1].name);
    if (!std::isfinite(body.mass) || !body.com.allFinite() || !body.inertia.allFinite()) {
      fail(owner, "the merged mass properties of its body overflow");
    }
    BodyInertia merged = to_link_inertia(body, std::move(carried[slot]));
    if (slot == 0) {
      chain.base_body = std::move(merged);
    } else {
      chain.joints[slot - 1].body = std::move(merged);
    }
  }
  for (const JointDescription& joint : chain.joints) {
    if (!joint.origin.matrix().allFinite()) {
      fail(joint_element(joint.name), "its origin overflows when fixed joints are folded in");
    }
  }
  if (!chain.base.matrix().allFinite() || !chain.tool.matrix().allFinite()) {
    fail("<robot>", "the base or tool transform overflows when fixed joints are folded in");
  }
  return chain;
}

// Drops urdfdom's parent → child pointers once we have our own graph, so that no reference cycle
// can outlive the load even if urdfdom ever built one the raw cycle check did not foresee.
struct UnlinkOnExit {
  const ::urdf::ModelInterfaceSharedPtr& model;
  ~UnlinkOnExit() {
    for (auto& [name, link] : model->links_) {
      if (link == nullptr) continue;
      link->child_links.clear();
      link->child_joints.clear();
      link->parent_joint.reset();
    }
  }
};

ChainDescription Loader::load(std::string_view xml) {
  precheck_and_index(xml);
  const ::urdf::ModelInterfaceSharedPtr model = parse_with_urdfdom(xml);
  const UnlinkOnExit unlink{model};
  build_graph(*model);
  check_structure();
  apply_options();
  const int root = choose_root();
  if (excluded(options_, nodes_[static_cast<std::size_t>(root)].name)) {
    fail("option exclude_links",
         "excludes the root link " + link_element(nodes_[static_cast<std::size_t>(root)].name));
  }
  const int tip = choose_tip(root);
  const std::vector<int> path = path_joints(root, tip);
  ChainDescription chain = walk(root, tip, path);
  chain.robot_name = model->getName();
  return chain;
}

std::string read_file(const std::filesystem::path& file) {
  const std::string source = file.string();
  std::error_code error;
  const auto status = std::filesystem::status(file, error);
  if (error || !std::filesystem::exists(status)) {
    throw LoadError(source, "file", "does not exist");
  }
  if (std::filesystem::is_directory(status)) throw LoadError(source, "file", "is a directory");
  // Opening a FIFO blocks until a writer appears, and a device may never end: only regular files.
  if (!std::filesystem::is_regular_file(status)) {
    throw LoadError(source, "file", "is not a regular file (a FIFO, socket or device)");
  }
  std::ifstream in(file, std::ios::binary);
  if (!in) throw LoadError(source, "file", "cannot be opened for reading");
  std::string text;
  char buffer[1 << 16];
  while (in.read(buffer, sizeof buffer) || in.gcount() > 0) {
    text.append(buffer, static_cast<std::size_t>(in.gcount()));
    if (text.size() > kMaxInputBytes) {
      throw LoadError(
          source, "file",
          "is larger than the " + std::to_string(kMaxInputBytes >> 20) + " MiB the loader accepts");
    }
  }
  if (in.bad()) throw LoadError(source, "file", "could not be read");
  return text;
}

// Anything that escapes the loader other than LoadError is a bug or an exhausted resource; it
// still leaves as a LoadError, so that callers need one catch clause.
template <class Body>
ChainDescription guarded(const std::string& source, Body&& body) {
  try {
    return body();
  } catch (const LoadError&) {
    throw;
  } catch (const std::bad_alloc&) {
    throw LoadError(source, "<robot>", "out of memory while loading");
  } catch (const std::exception& error) {
    throw LoadError(source, "<robot>", std::string("unexpected error: ") + error.what());
  } catch (...) {
    throw LoadError(source, "<robot>", "unexpected error of unknown type");
  }
}

}  // namespace

ChainDescription load_chain_description(const std::filesystem::path& file,
                                        const LoadOptions& options) {
  const std::string source = file.string();
  return guarded(source, [&] {
    const std::string text = read_file(file);
    return Loader(source, options).load(text);
  });
}

ChainDescription load_chain_description_from_string(std::string_view urdf_xml,
                                                    const LoadOptions& options,
                                                    std::string_view source_name) {
  const std::string source(source_name);
  return guarded(source, [&] { return Loader(source, options).load(urdf_xml); });
}

}  // namespace conga::urdf
