out.length = static_cast<std::int64_t>(in.blob.text.size()) + in.blob.frame;
