(void)context.gmap();
