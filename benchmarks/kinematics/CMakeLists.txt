# Forward kinematics and Jacobians of the Panda: conga beside Orocos KDL and Pinocchio (when
# found), in one program so that the numbers share a run.
set(kinematics_peers "")
if(TARGET conga_peer_kdl)
  list(APPEND kinematics_peers conga_peer_kdl)
endif()
if(TARGET conga_peer_pinocchio)
  list(APPEND kinematics_peers conga_peer_pinocchio)
endif()
conga_add_benchmark(kinematics_bench SOURCES kinematics_bench.cpp LIBS ${kinematics_peers})
