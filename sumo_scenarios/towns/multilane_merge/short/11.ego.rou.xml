<routes>
  <vType id="ego_type" vClass="passenger" length="4.5" accel="2.6" decel="4.5" emergencyDecel="9" maxSpeed="8.3" sigma="0" color="1,0,0"/>
  <vehicle id="ego" type="ego_type" depart="124.6" departLane="best" departSpeed="0">
    <route edges="cBN1_m9 m9_m10"/>
  </vehicle>
</routes>
