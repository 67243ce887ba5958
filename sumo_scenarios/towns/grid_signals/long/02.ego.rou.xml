<routes>
  <vType id="ego_type" vClass="passenger" length="4.5" accel="2.6" decel="4.5" emergencyDecel="9" maxSpeed="8.3" sigma="0" color="1,0,0"/>
  <vehicle id="ego" type="ego_type" depart="111.4" departLane="best" departSpeed="0">
    <route edges="E2E3 E3D3 D3C3 C3B3 B3B2 B2B1 B1B0"/>
  </vehicle>
</routes>
