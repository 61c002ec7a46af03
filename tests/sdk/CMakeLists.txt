# filled by the world-file work
