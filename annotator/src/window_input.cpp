// The window's key capture from Qt: key presses as keymap.hpp codes (window_input.hpp).
#include "window_input.hpp"

#include "vmrd/annotator/keymap.hpp"

namespace vmrd::annotator::window_detail {

#if defined(VMRD_QT_KEYS)
int KeyCapture::code_of(const QKeyEvent& e) {
  const int key = e.key();
  if ((e.modifiers() & Qt::ControlModifier) && key >= Qt::Key_A && key <= Qt::Key_Z) {
    return kCtrl | ('a' + (key - Qt::Key_A));
  }
  const int shift = (e.modifiers() & Qt::ShiftModifier) ? kShift : 0;
  switch (key) {
    case Qt::Key_Escape:
      return keys::escape;
    case Qt::Key_Return:
    case Qt::Key_Enter:
      return keys::enter;
    case Qt::Key_Backspace:
      return keys::backspace;
    case Qt::Key_Tab:
      return keys::tab;
    case Qt::Key_Delete:
      return keys::delete_key;
    case Qt::Key_Left:
      return shift | keys::left;
    case Qt::Key_Right:
      return shift | keys::right;
    case Qt::Key_Up:
      return shift | keys::up;
    case Qt::Key_Down:
      return shift | keys::down;
    case Qt::Key_PageUp:
      return keys::page_up;
    case Qt::Key_PageDown:
      return keys::page_down;
    case Qt::Key_Shift:
    case Qt::Key_Control:
    case Qt::Key_Alt:
    case Qt::Key_Meta:
    case Qt::Key_CapsLock:
    case Qt::Key_NumLock:
    case Qt::Key_AltGr:
      return -1;
    default:
      break;
  }
  const QString text = e.text();
  if (text.size() == 1 && text[0].unicode() >= 32 && text[0].unicode() < 127) {
    return text[0].unicode();
  }
  const auto native = static_cast<int>(e.nativeVirtualKey());
  return native > 0 ? native : -1;
}
#endif

}  // namespace vmrd::annotator::window_detail
