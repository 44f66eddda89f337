// SPDX-License-Identifier: BSD-3-Clause
#pragma once
/// @brief The body force of a scene's `perturbation:` (ibm_scene.hpp) as a face field: the acceleration's d
/// component on every interior d-face whose position lies in the box, zero elsewhere. As a momentum source it adds
/// dt f to the steps that start at start <= t < end.
#include <petscvec.h>

#include "clumpflow/ibm/ibm_scene.hpp"
#include "clumpflow/flow/momentum_source.hpp"
#include "clumpflow/flow/staggered_layout.hpp"

namespace clumpflow::ibm {

class WakePerturbation final : public flow::MomentumSource {
 public:
  WakePerturbation(const flow::StaggeredLayout& layout, const WakePerturbationSpec& spec);
  ~WakePerturbation() override;
  WakePerturbation(const WakePerturbation&) = delete;
  WakePerturbation& operator=(const WakePerturbation&) = delete;

  /// Force per unit mass on the faces (U^2/d_V).
  [[nodiscard]] Vec acceleration() const { return field_; }
  [[nodiscard]] double start() const { return start_; }
  [[nodiscard]] double end() const { return end_; }  ///< it acts while start <= t < end
  /// Faces it acts on, over all ranks (0: the box holds no interior face of the grid).
  [[nodiscard]] long faces() const { return faces_; }

  void add_to_rhs(Vec rhs, double dt, double time) override;

 private:
  Vec field_ = nullptr;
  double start_, end_;
  long faces_ = 0;
};

}  // namespace clumpflow::ibm
