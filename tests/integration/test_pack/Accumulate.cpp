// @members
std::int64_t sum_ = 0;  // of every frame number seen so far: only history can tell it
std::vector<std::int64_t> history_;

// @process
sum_ += frame.current;
history_.push_back(frame.current);
out.sum = sum_;
out.history = history_;

// @save
archive.write(sum_);
archive.write(history_);

// @load
archive.read(sum_);
archive.read(history_);
