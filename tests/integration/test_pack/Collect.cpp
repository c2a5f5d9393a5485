out.all.push_back(in.value);
