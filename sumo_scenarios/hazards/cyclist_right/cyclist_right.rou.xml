<?xml version='1.0' encoding='UTF-8'?>
<routes>
  <vType id="ego_type" vClass="passenger" length="4.5" accel="2.6" decel="4.5" emergencyDecel="9" maxSpeed="8.3" sigma="0" color="1,0,0" />
  <vType id="bike_t" vClass="bicycle" maxSpeed="4.0" sigma="0" length="1.6" width="0.65" />
  <vehicle id="cyclist" type="bike_t" depart="0" departPos="60" departSpeed="max">
    <route edges="WM ME" />
  </vehicle>
  <vehicle id="ego" type="ego_type" depart="1.0" departLane="best" departSpeed="0">
    <route edges="WM ME" />
  </vehicle>
</routes>