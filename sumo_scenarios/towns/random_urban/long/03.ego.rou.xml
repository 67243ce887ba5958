<routes>
  <vType id="ego_type" vClass="passenger" length="4.5" accel="2.6" decel="4.5" emergencyDecel="9" maxSpeed="8.3" sigma="0" color="1,0,0"/>
  <vehicle id="ego" type="ego_type" depart="125.4" departLane="best" departSpeed="0">
    <route edges="-1105 -927 -701 -422 -17 5 22 30 -1222 1230 3934 3982 5608"/>
  </vehicle>
</routes>
