# aquasim_require_package(<Name> <debian-package> <CONFIG|MODULE> [COMPONENTS ...])
# find_package that stops configuration with the Debian package to install.
macro(aquasim_require_package name debian mode)
  find_package(${name} ${mode} QUIET ${ARGN})
  if(NOT ${name}_FOUND)
    message(FATAL_ERROR
      "aquasim needs ${name}, which was not found. Install the Debian package "
      "'${debian}' (apt-get install ${debian}), or run scripts/bootstrap.sh, "
      "which installs every missing dependency.")
  endif()
endmacro()
