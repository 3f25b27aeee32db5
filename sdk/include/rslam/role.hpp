// The roles a plugin can play (see roles.hpp for their interfaces).
#pragma once

namespace rslam {

// Sink: consumes messages and writes or learns from them (bag writers, classifier trainers).
enum class Role {
  Source,
  Odometry,
  Features,
  Descriptor,
  Registration,
  Quality,
  Classifier,
  LoopDetector,
  Optimizer,
  Sink
};

inline const char* toString(Role r) {
  switch (r) {
    case Role::Source:
      return "source";
    case Role::Odometry:
      return "odometry";
    case Role::Features:
      return "features";
    case Role::Descriptor:
      return "descriptor";
    case Role::Registration:
      return "registration";
    case Role::Quality:
      return "quality";
    case Role::Classifier:
      return "classifier";
    case Role::LoopDetector:
      return "loop";
    case Role::Optimizer:
      return "optimizer";
    case Role::Sink:
      return "sink";
  }
  return "?";
}
inline bool isStreamingRole(Role r) {
  return r == Role::Source || r == Role::Odometry || r == Role::Features || r == Role::LoopDetector ||
         r == Role::Optimizer || r == Role::Sink;
}

}  // namespace rslam
