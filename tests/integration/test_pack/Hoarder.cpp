// @members
int seen_ = 0;  // kept between frames, and no @save / @load / @stateless: cannot be checkpointed

// @process
++seen_;
