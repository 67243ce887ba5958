<routes>
  <vType id="ego_type" vClass="passenger" length="4.5" accel="2.6" decel="4.5" emergencyDecel="9" maxSpeed="8.3" sigma="0" color="1,0,0"/>
  <vehicle id="ego" type="ego_type" depart="91.0" departLane="best" departSpeed="0">
    <route edges="B1A1 A1A2 A2A3 A3B3 B3C3 C3D3 D3E3 E3E4 E4D4"/>
  </vehicle>
</routes>
