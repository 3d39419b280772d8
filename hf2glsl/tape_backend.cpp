#include "hf2glsl/tape_backend.hpp"

#include <algorithm>
#include <utility>

namespace hf {

TapeBackend::TapeBackend(std::shared_ptr<const tape::Tape> tape)
    : whole_(std::move(tape)), points_(*whole_), boxes_(*whole_) {}

double TapeBackend::value(const glm::dvec3& p, const char*& error) {
    const double result = points_.value(p);
    error = points_.last_error();
    return result;
}

void TapeBackend::values(std::span<const glm::dvec3> points, std::span<double> out) {
    constexpr std::size_t batch = tape::PointEvaluator::k_batch;
    for (std::size_t first = 0; first < points.size(); first += batch) {
        const std::size_t n = std::min(batch, points.size() - first);
        points_.values(points.subspan(first, n), out.subspan(first, n));
    }
}

Interval TapeBackend::interval(const glm::dvec3& lo, const glm::dvec3& hi) {
    return boxes_.interval(lo, hi);
}

void TapeBackend::focus(const tape::Tape& shorter) {
    if (&shorter == whole_.get()) {
        focused_ = nullptr;
        return;
    }
    if (focused_ && focused_->tape == &shorter) {
        return;
    }
    for (const std::unique_ptr<Focused>& kept : kept_) {
        if (kept->tape == &shorter) {
            focused_ = kept.get();
            return;
        }
    }
    auto fresh = std::make_unique<Focused>(shorter);
    focused_ = fresh.get();
    if (kept_.size() < k_kept_focuses) {
        kept_.push_back(std::move(fresh));
    } else {
        kept_[next_replaced_] = std::move(fresh);
        next_replaced_ = (next_replaced_ + 1) % k_kept_focuses;
    }
}

void TapeBackend::unfocus() {
    focused_ = nullptr;
    kept_.clear();
    next_replaced_ = 0;
}

double TapeBackend::sign_value(const glm::dvec3& p) {
    return focused_ ? focused_->points.value(p) : points_.value(p);
}

Interval TapeBackend::sign_interval(const glm::dvec3& lo, const glm::dvec3& hi) {
    return focused_ ? focused_->boxes.interval(lo, hi) : boxes_.interval(lo, hi);
}

} // namespace hf
