<routes>
  <vType id="ego_type" vClass="passenger" length="4.5" accel="2.6" decel="4.5" emergencyDecel="9" maxSpeed="8.3" sigma="0" color="1,0,0"/>
  <vehicle id="ego" type="ego_type" depart="102.5" departLane="best" departSpeed="0">
    <route edges="a7_n7 n7_n6 n6_n5 n5_n4 n4_n3 n3_n2 n2_n1 n1_n0 n0_a0 a0_a1"/>
  </vehicle>
</routes>
