out.twice = 2 * in.value;
out.extra_size = static_cast<std::int64_t>(in.extra.size());
