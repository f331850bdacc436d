#include "tag_servo/pad_board.h"

#include "tag_servo/frames.h"

namespace tag_servo {

vpHomogeneousMatrix tagToPad(const PadBoard& board, const PadTag& tag) {
  return toVisp(board.tagToPad(tag));
}

}  // namespace tag_servo
