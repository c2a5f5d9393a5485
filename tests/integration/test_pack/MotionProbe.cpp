out.points = motion.points();
out.x0 = motion.frame(static_cast<std::uint32_t>(frame.current))[0].x;
