# The world simulator of devices/wumpus, tested without sockets.
target_link_libraries(unit_${name} PRIVATE wumpus_world)
