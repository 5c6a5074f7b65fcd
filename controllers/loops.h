#pragma once

// The six control loops of docs/model.md section 4, in the order of the 18-gain layout.

namespace quadtune {

enum Loop : int { kLoopX = 0, kLoopY, kLoopZ, kLoopPhi, kLoopTheta, kLoopPsi, kLoopCount };

inline const char* loop_name(int loop) {
  static const char* const names[kLoopCount] = {"x", "y", "z", "phi", "theta", "psi"};
  return names[loop];
}

}  // namespace quadtune
