<routes>
  <vType id="ego_type" vClass="passenger" length="4.5" accel="2.6" decel="4.5" emergencyDecel="9" maxSpeed="8.3" sigma="0" color="1,0,0"/>
  <vehicle id="ego" type="ego_type" depart="113.9" departLane="best" departSpeed="0">
    <route edges="left0A0 A0A1 A1A2 A2B2 B2C2 C2C3 C3B3"/>
  </vehicle>
</routes>
