// @members
long long frame_ = -1;

// @process
if (frame.current != frame_) {
  frame_ = frame.current;
  out.count = 0;
}
++out.count;
