const long long since = frame.current - frame.first;
out.now = frame.current == frame.last || (since >= 0 && since % param.period == 0);
