// The regular sea the WaveField tests share.
#pragma once

#include "sea/sea_params.h"

namespace heavesim::testing_sea {

// the paper's literal use of Formula (1)'s a as the amplitude keeps the tests' numbers
// those in docs/paper-notes.md; the default reading (a = height) is tested on its own
inline SeaParams RegularSea() {
  SeaParams p;
  p.model = SeaModel::kRegular;
  p.ramp_s = 0.0;
  p.formula1_a = Formula1Reading::kAmplitude;
  return p;
}

}  // namespace heavesim::testing_sea
