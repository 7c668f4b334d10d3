# Installs headers, libgaze.so, the plugins, a CMake package and gaze.pc.
