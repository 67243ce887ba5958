<routes>
  <vType id="ego_type" vClass="passenger" length="4.5" accel="2.6" decel="4.5" emergencyDecel="9" maxSpeed="8.3" sigma="0" color="1,0,0"/>
  <vehicle id="ego" type="ego_type" depart="93.8" departLane="best" departSpeed="0">
    <route edges="s2_s1 s1_a1 a1_a2 a2_a3 a3_a4 a4_a5 a5_n5 n5_n6 n6_n7 n7_n8 n8_a8"/>
  </vehicle>
</routes>
