<routes>
  <vType id="ego_type" vClass="passenger" length="4.5" accel="2.6" decel="4.5" emergencyDecel="9" maxSpeed="8.3" sigma="0" color="1,0,0"/>
  <vehicle id="ego" type="ego_type" depart="135.3" departLane="best" departSpeed="0">
    <route edges="D2D1 D1C1 C1B1 B1B2 B2B3 B3B4 B4A4 A4A3"/>
  </vehicle>
</routes>
