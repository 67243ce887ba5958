<routes>
  <vType id="ego_type" vClass="passenger" length="4.5" accel="2.6" decel="4.5" emergencyDecel="9" maxSpeed="8.3" sigma="0" color="1,0,0"/>
  <vehicle id="ego" type="ego_type" depart="97.0" departLane="best" departSpeed="0">
    <route edges="-3392 -3128 -2779 -2777 1472 1612 1942 -934 928 1485 -1502 1504 -2367 2373 2510 4892 5352 5611 -3538"/>
  </vehicle>
</routes>
