<routes>
  <vType id="ego_type" vClass="passenger" length="4.5" accel="2.6" decel="4.5" emergencyDecel="9" maxSpeed="8.3" sigma="0" color="1,0,0"/>
  <vehicle id="ego" type="ego_type" depart="120.5" departLane="best" departSpeed="0">
    <route edges="2261 -1733 -40 -22 159 -144 411 1468 1504 -3404 -3402 -1502 -1468"/>
  </vehicle>
</routes>
