// What flows along the edges of a pipeline graph. Every port has a DataKind; the runtime checks
// that each edge connects an output and an input of the same kind before anything runs.
// Payloads are immutable and shared: one message may reach many consumers without copies.
#pragma once
#include <memory>
#include <string>
#include <variant>
#include <vector>

#include "rslam/types.hpp"
#include "rslam/version.hpp"

namespace rslam {

enum class DataKind { RadarCloud, PolarScan, Imu, GroundTruth, Pose, Keyframe, Descriptor, Loop, LoopCandidate };

inline const char* toString(DataKind k) {
  switch (k) {
    case DataKind::RadarCloud:
      return "radar_cloud";
    case DataKind::PolarScan:
      return "polar_scan";
    case DataKind::Imu:
      return "imu";
    case DataKind::GroundTruth:
      return "ground_truth";
    case DataKind::Pose:
      return "pose";
    case DataKind::Keyframe:
      return "keyframe";
    case DataKind::Descriptor:
      return "descriptor";
    case DataKind::Loop:
      return "loop";
    case DataKind::LoopCandidate:
      return "loop_candidate";
  }
  return "?";
}

using Payload =
    std::variant<std::shared_ptr<const RadarCloud>, std::shared_ptr<const PolarScan>, std::shared_ptr<const ImuSample>,
                 std::shared_ptr<const GroundTruthPose>, std::shared_ptr<const PoseEstimate>,
                 std::shared_ptr<const Keyframe>, std::shared_ptr<const PlaceDescriptor>,
                 std::shared_ptr<const LoopConstraint>, std::shared_ptr<const LoopCandidate>>;

// The variant's alternative order follows DataKind, so index() maps 1:1.
inline DataKind kindOf(const Payload& p) { return static_cast<DataKind>(p.index()); }

struct Message {
  StampNs stamp_ns = 0;
  Payload payload;

  DataKind kind() const { return kindOf(payload); }
  // Typed access; returns nullptr when the message holds another kind.
  template <typename T>
  const T* get() const {
    auto p = std::get_if<std::shared_ptr<const T>>(&payload);
    return p ? p->get() : nullptr;
  }
  template <typename T>
  std::shared_ptr<const T> share() const {
    auto p = std::get_if<std::shared_ptr<const T>>(&payload);
    return p ? *p : nullptr;
  }
};

template <typename T>
Message makeMessage(StampNs stamp_ns, std::shared_ptr<const T> data) {
  return Message{stamp_ns, Payload(std::move(data))};
}
template <typename T>
Message makeMessage(StampNs stamp_ns, T data) {
  return Message{stamp_ns, Payload(std::shared_ptr<const T>(std::make_shared<T>(std::move(data))))};
}

struct PortSpec {
  std::string name;
  DataKind kind;
  std::string description;
  bool optional = false;  // inputs only: the pipeline may leave it unconnected
  // inputs only: several producers may feed it (fan-in, e.g. the loops of two loop detectors into
  // one optimizer); messages arrive in the executor's deterministic order.
  bool many = false;
};

// Where a node puts its results: emit(output_port_index, message). The executor delivers the
// message to every consumer before emit returns (depth-first), which keeps runs deterministic.
class RSLAM_API Emitter {
 public:
  virtual ~Emitter() = default;
  virtual void emit(std::size_t output_port, Message msg) = 0;
};

}  // namespace rslam
