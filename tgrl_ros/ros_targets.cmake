# catkin part 2: node targets (none yet).
