<?xml version='1.0' encoding='UTF-8'?>
<routes>
  <vType id="ego_type" vClass="passenger" length="4.5" accel="2.6" decel="4.5" emergencyDecel="9" maxSpeed="8.3" sigma="0" color="1,0,0" />
  <vType id="leader_t" vClass="passenger" accel="2.6" decel="8" emergencyDecel="9" maxSpeed="8.3" sigma="0" />
  <vehicle id="leader" type="leader_t" depart="1" departPos="25" departSpeed="0">
    <route edges="WM ME" />
    <stop lane="WM_0" endPos="260" duration="4" />
  </vehicle>
  <vehicle id="ego" type="ego_type" depart="1.0" departLane="best" departSpeed="0">
    <route edges="WM ME" />
  </vehicle>
</routes>