// Planted for the header-name test: sources may share names, only headers collide.
