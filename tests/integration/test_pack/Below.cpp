out.yes = in.value < param.limit;
