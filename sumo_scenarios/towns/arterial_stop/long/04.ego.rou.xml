<routes>
  <vType id="ego_type" vClass="passenger" length="4.5" accel="2.6" decel="4.5" emergencyDecel="9" maxSpeed="8.3" sigma="0" color="1,0,0"/>
  <vehicle id="ego" type="ego_type" depart="119.3" departLane="best" departSpeed="0">
    <route edges="n8_a8 a8_a7 a7_a6 a6_a5 a5_a4 a4_n4 n4_n3 n3_n2 n2_n1 n1_nn1"/>
  </vehicle>
</routes>
