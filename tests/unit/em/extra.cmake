# The EM tests start our device executables as real child processes.
add_dependencies(unit_${name} indigolog-simulator indigolog-elevator)
