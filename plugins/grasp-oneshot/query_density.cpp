#include "plugins/grasp-oneshot/query_density.h"

#include "core/common/error.h"
#include "plugins/grasp-oneshot/surface_frame.h"

#include <algorithm>
#include <cmath>

namespace gaze::oneshot {

namespace {

constexpr double kPi = 3.14159265358979323846;

std::vector<Eigen::Vector3d> positions_of(const std::vector<PoseSample> &samples) {
   std::vector<Eigen::Vector3d> out;
   out.reserve(samples.size());
   for (const PoseSample &s : samples) out.push_back(s.position);
   return out;
}

} // namespace

QueryDensity::QueryDensity(std::vector<PoseSample> samples, const DensityOptions &options)
    : samples_(std::move(samples)), options_(options) {
   if (!(options.position_bandwidth > 0) || !(options.rotation_bandwidth > 0) || !(options.feature_bandwidth > 0))
      fail(GAZE_ERROR_CONFIG, "density bandwidths must be > 0");
   double total = 0.0;
   for (const PoseSample &s : samples_) {
      if (!(s.weight >= 0) || !std::isfinite(s.weight)) fail(GAZE_ERROR_INVALID_ARGUMENT, "pose sample weight is negative or not finite");
      total += s.weight;
   }
   if (!samples_.empty() && !(total > 0)) fail(GAZE_ERROR_INVALID_ARGUMENT, "pose sample weights sum to 0");
   double running = 0.0;
   for (PoseSample &s : samples_) {
      s.weight /= total;
      s.orientation.normalize();
      running += s.weight;
      cumulative_.push_back(running);
   }
   grid_ = PointGrid(positions_of(samples_), 3 * options.position_bandwidth);
   ordered_.reserve(samples_.size());
   for (const uint32_t i : grid_.order()) ordered_.push_back(samples_[i]);
}

QueryDensity QueryDensity::build(const ContactModel &model, const std::vector<FeaturePoint> &cloud,
                                 const DensityOptions &options, std::mt19937_64 &rng, bool gravity_signed_kernels) {
   std::vector<PoseSample> samples;
   if (cloud.empty() || model.kernels.empty()) return QueryDensity(std::move(samples), options);
   samples.reserve(options.samples);
   std::uniform_int_distribution<size_t> pick_point(0, cloud.size() - 1);
   std::uniform_real_distribution<double> unit(0.0, 1.0);
   const double inv2s2 = 1.0 / (2 * options.feature_bandwidth * options.feature_bandwidth);
   std::vector<double> match(model.kernels.size());
   const uint64_t max_draws = 4ull * options.samples;
   for (uint64_t draw = 0; draw < max_draws && samples.size() < options.samples; ++draw) {
      const FeaturePoint &p = cloud[pick_point(rng)];
      double total = 0.0;
      for (size_t k = 0; k < model.kernels.size(); ++k) {
         const ContactKernel &kernel = model.kernels[k];
         const double d2 = (p.k1 - kernel.k1) * (p.k1 - kernel.k1) + (p.k2 - kernel.k2) * (p.k2 - kernel.k2);
         total += kernel.weight * std::exp(-d2 * inv2s2);
         match[k] = total;
      }
      if (!(total > 1e-300)) continue;
      const double u = unit(rng) * total;
      const size_t k = static_cast<size_t>(std::lower_bound(match.begin(), match.end(), u) - match.begin());
      const ContactKernel &kernel = model.kernels[std::min(k, match.size() - 1)];
      // The k1 direction has no sign (0 or π) unless gravity gives it one (surface_frame.h); without a
      // reliable direction any angle is as good. One draw either way keeps the stream's use fixed.
      const bool directional = p.from_curvature && p.k1 - p.k2 >= options.isotropic_curvature;
      const bool signed_frame = gravity_signed_kernels && gravity_signed(p.frame.linear());
      const double turn = unit(rng);
      const double angle = directional ? (signed_frame || turn < 0.5 ? 0.0 : kPi) : 2 * kPi * turn;
      Eigen::Isometry3d relative = Eigen::Isometry3d::Identity();
      relative.linear() = kernel.orientation.toRotationMatrix();
      relative.translation() = kernel.position;
      const Eigen::Isometry3d pose = p.frame * Eigen::AngleAxisd(angle, Eigen::Vector3d::UnitZ()) * relative;
      PoseSample s;
      s.position = pose.translation();
      s.orientation = Eigen::Quaterniond(pose.linear()).normalized();
      s.weight = total;
      samples.push_back(s);
   }
   return QueryDensity(std::move(samples), options);
}

double QueryDensity::value(const Eigen::Isometry3d &link_pose) const {
   const Eigen::Vector3d t = link_pose.translation();
   const Eigen::Quaterniond q(link_pose.linear());
   const double reach = grid_.cell();
   const double inv2s2 = 1.0 / (2 * options_.position_bandwidth * options_.position_bandwidth);
   const double kappa = 4.0 / (options_.rotation_bandwidth * options_.rotation_bandwidth);
   const double reach2 = reach * reach;
   double sum = 0.0;
   grid_.for_each_run_in_box(t.array() - reach, t.array() + reach, [&](uint32_t begin, uint32_t end) {
      for (const PoseSample *s = ordered_.data() + begin, *last = ordered_.data() + end; s != last; ++s) {
         const double d2 = (s->position - t).squaredNorm();
         if (d2 > reach2) continue;
         const double dot = std::fabs(s->orientation.dot(q));
         sum += s->weight * std::exp(-d2 * inv2s2 + kappa * (std::min(dot, 1.0) - 1.0));
      }
   });
   return sum;
}

const PoseSample &QueryDensity::draw(std::mt19937_64 &rng) const {
   const double u = std::uniform_real_distribution<double>(0.0, 1.0)(rng);
   const size_t i = static_cast<size_t>(std::lower_bound(cumulative_.begin(), cumulative_.end(), u) - cumulative_.begin());
   return samples_[std::min(i, samples_.size() - 1)];
}

} // namespace gaze::oneshot
