out.value = frame.current * param.scale;
out.seen.push_back(frame.current);
