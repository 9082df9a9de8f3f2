# gain_margins: the Routh test and the linear loop machinery on textbook loops with known
# answers, the point-mass force loop against a direct time simulation, margins against the
# eigenvalue boundary, the robot linearisation against closed forms, and the program end to end
# (smoke run, byte-identical output across thread counts, bad input); the three sensor readings
# (point mass against the physical state space and the Routh closed forms, the robot model against
# the simulator's linearisation and a simulator run, the reading taken from the scenario).
puma_add_analysis_test(PROGRAM gain_margins
  SOURCES test_routh_and_loops.cpp test_robot_linearisation.cpp test_gain_margins_program.cpp
          test_sensor_readings.cpp test_robot_sensor_readings.cpp)
