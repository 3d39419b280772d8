#include "host/tool/progress_line.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <ostream>

namespace hf::tool {

namespace {

/// Moves to the start of the line and erases it (ANSI "erase to end of line"): written only to
/// terminals.
constexpr const char* k_clear_line = "\r\x1b[K";

} // namespace

std::string duration_text(double seconds) {
    char text[48];
    if (!(seconds < 59.95)) {
        const long long total = std::llround(std::isfinite(seconds) ? seconds : 0.0);
        if (total < 3600) {
            std::snprintf(text, sizeof text, "%lld min %02lld s", total / 60, total % 60);
        } else {
            std::snprintf(text, sizeof text, "%lld h %02lld min", total / 3600, total % 3600 / 60);
        }
        return text;
    }
    std::snprintf(text, sizeof text, "%.1f s", std::max(seconds, 0.0));
    return text;
}

ProgressLine::ProgressLine(std::ostream& out, std::string prefix, int frames,
                           ProgressSettings settings, SecondsClock clock)
    : out_(out), prefix_(std::move(prefix)), frames_(frames), settings_(settings),
      clock_(std::move(clock)), start_(clock_()) {}

bool ProgressLine::due_locked(double now) const {
    if (!settings_.terminal || settings_.quiet) {
        return false;
    }
    return settings_.from_start || !shown_.empty() || now - start_ >= k_progress_delay_seconds;
}

void ProgressLine::draw_locked() {
    const double now = clock_();
    if (!due_locked(now)) {
        return;
    }
    const double elapsed = now - start_;
    // One picture has no frames to count.
    std::string text = frames_ == 1
                           ? prefix_ + "rendering, " + duration_text(elapsed)
                           : prefix_ + std::to_string(done_) + "/" + std::to_string(frames_) +
                                 " frames, " + duration_text(elapsed);
    if (done_ > 0 && done_ < frames_) {
        text += ", about " + duration_text(elapsed / done_ * (frames_ - done_)) + " left";
    }
    if (text != shown_) {
        out_ << k_clear_line << text << std::flush;
        shown_ = text;
    }
}

void ProgressLine::update() {
    const std::lock_guard lock(mutex_);
    draw_locked();
}

void ProgressLine::frame_done() {
    const std::lock_guard lock(mutex_);
    ++done_;
    draw_locked();
}

void ProgressLine::message(const std::string& line) {
    const std::lock_guard lock(mutex_);
    if (!shown_.empty()) {
        out_ << k_clear_line;
    }
    out_ << line << "\n";
    if (!shown_.empty()) {
        shown_.clear();
        draw_locked();
    }
}

void ProgressLine::finish() {
    const std::lock_guard lock(mutex_);
    if (shown_.empty()) {
        return;
    }
    const std::string what =
        frames_ == 1 ? "rendered"
                     : std::to_string(done_) + "/" + std::to_string(frames_) + " frames";
    out_ << k_clear_line << prefix_ << what << " in " << duration_text(clock_() - start_) << "\n"
         << std::flush;
    shown_.clear();
}

void ProgressLine::clear() {
    const std::lock_guard lock(mutex_);
    if (!shown_.empty()) {
        out_ << k_clear_line << std::flush;
        shown_.clear();
    }
}

} // namespace hf::tool
