// The annotator window's input: keys and mouse events in one queue, in the order they came, and
// (with VMRD_QT_KEYS) the Qt event filter that takes every key press from Qt itself (window.cpp
// says why). Private to the window.
#pragma once

#include <deque>
#include <mutex>
#include <optional>

#if defined(VMRD_QT_KEYS)
#include <QtCore/QEvent>
#include <QtCore/QObject>
#include <QtGui/QKeyEvent>
#endif

namespace vmrd::annotator::window_detail {

// Input as it arrived: keys (keymap.hpp codes) and mouse events, in one queue so that "w, then
// drag" is handled in that order however fast it comes.
struct Input {
  int key = -1;  // a key, or -1 for a mouse event
  int event = 0, x = 0, y = 0;
};

class InputQueue {
 public:
  void push(const Input& input) {
    std::lock_guard<std::mutex> lock(mutex_);
    inputs_.push_back(input);
  }
  std::optional<Input> pop() {
    std::lock_guard<std::mutex> lock(mutex_);
    if (inputs_.empty()) return std::nullopt;
    const Input i = inputs_.front();
    inputs_.pop_front();
    return i;
  }

 private:
  std::mutex mutex_;
  std::deque<Input> inputs_;
};

#if defined(VMRD_QT_KEYS)
// Every key press of the application, in order, as keymap.hpp codes. Installed on the
// QApplication that OpenCV creates; it takes the event at its first receiver (the QWindow), so
// each press is seen once and OpenCV does not see it.
class KeyCapture : public QObject {
 public:
  explicit KeyCapture(InputQueue& queue) : queue_(queue) {}

  bool eventFilter(QObject* receiver, QEvent* event) override {
    if (event->type() != QEvent::KeyPress || !receiver->isWindowType()) {
      return QObject::eventFilter(receiver, event);
    }
    const int code = code_of(*static_cast<QKeyEvent*>(event));
    if (code >= 0) queue_.push(Input{code});
    return true;
  }

 private:
  // The keymap.hpp code of a key press, or -1 for a key alone that is not one (Shift, ...).
  static int code_of(const QKeyEvent& e);

  InputQueue& queue_;
};
#endif

}  // namespace vmrd::annotator::window_detail
