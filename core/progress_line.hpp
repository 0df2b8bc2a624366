#pragma once
// A progress line on stderr, rewritten in place at most 5 times a second
// (the caller formats the text), ended with a newline by done(). Off: does
// nothing. The one implementation behind the progress of run, render and
// batch.
#include <chrono>
#include <cstdio>
#include <string>

namespace skyherd {

class ProgressLine {
 public:
  explicit ProgressLine(bool on) : on_(on) {}
  // Whether a line is due now (always when `force`); call show() if so.
  bool due(bool force = false) {
    if (!on_) return false;
    const auto now = std::chrono::steady_clock::now();
    if (!force && now - last_ < std::chrono::milliseconds(200)) return false;
    last_ = now;
    return true;
  }
  void show(const std::string& text) {
    if (on_) std::fprintf(stderr, "\r%s   ", text.c_str());
    shown_ = true;
  }
  void done() {
    if (on_ && shown_) std::fprintf(stderr, "\n");
    shown_ = false;
  }

 private:
  bool on_;
  bool shown_ = false;
  std::chrono::steady_clock::time_point last_{};
};

}  // namespace skyherd
