#pragma once
// The progress line of `hfsketch render` on standard error: frames done, time so far and time
// left, rewritten in place with '\r'. Shown only on a terminal and not with --quiet; a single
// picture shows it once it has taken k_progress_delay_seconds, a turntable from the start.

#include <functional>
#include <iosfwd>
#include <mutex>
#include <string>

namespace hf::tool {

/// A render that takes longer than this many seconds shows progress (turntables always do).
inline constexpr double k_progress_delay_seconds = 1.0;

/// Seconds on a steady clock, from any origin. Injected so that tests need not sleep.
using SecondsClock = std::function<double()>;

/// Whether and when the progress line is shown.
struct ProgressSettings {
    /// Standard error is a terminal (isatty): otherwise nothing is ever printed.
    bool terminal = false;
    /// --quiet: nothing is ever printed.
    bool quiet = false;
    /// Shown from the start (turntables); otherwise after k_progress_delay_seconds.
    bool from_start = false;
};

/// "0.4 s", "12.3 s", "2 min 05 s", "1 h 02 min": a duration of `seconds` for people.
std::string duration_text(double seconds);

/// The progress of a run of `frames` frames, written to `out`. Every member may be called from
/// any thread (the ticker redraws while the main thread renders).
class ProgressLine {
  public:
    /// Starts the clock. `prefix` begins every line ("hfsketch render: ").
    ProgressLine(std::ostream& out, std::string prefix, int frames, ProgressSettings settings,
                 SecondsClock clock);

    /// Redraws the line when it is due and its text changed: "PREFIX 2/6 frames, 1.3 s, about
    /// 2.6 s left" (no estimate before the first frame is done), "PREFIX rendering, 1.3 s" for
    /// one frame.
    void update();

    /// One more frame is done; redraws.
    void frame_done();

    /// Writes `line` and a newline on a line of its own (the progress line cleared first and
    /// drawn again below it), shown or not.
    void message(const std::string& line);

    /// The run is over: the progress line, when shown, becomes "PREFIX 6/6 frames in 3.9 s"
    /// ("PREFIX rendered in 3.9 s" for one frame) and a newline.
    void finish();

    /// The run failed: the progress line, when shown, is cleared, so that the error that
    /// follows starts its own line.
    void clear();

  private:
    /// update() with the mutex held.
    void draw_locked();
    /// Whether the line is to be drawn now.
    bool due_locked(double now) const;

    std::mutex mutex_;
    std::ostream& out_;
    std::string prefix_;
    int frames_;
    ProgressSettings settings_;
    SecondsClock clock_;
    double start_;
    int done_ = 0;
    /// The text on the terminal's current line; empty when nothing is shown.
    std::string shown_;
};

} // namespace hf::tool
