<routes>
  <vType id="ego_type" vClass="passenger" length="4.5" accel="2.6" decel="4.5" emergencyDecel="9" maxSpeed="8.3" sigma="0" color="1,0,0"/>
  <vehicle id="ego" type="ego_type" depart="91.8" departLane="best" departSpeed="0">
    <route edges="m0_m1 m1_m2 m2_m3 m3_m4 m4_m5 m5_m6 m6_m7 m7_m8 m8_m9 m9_m10"/>
  </vehicle>
</routes>
