# the uavtrack program
