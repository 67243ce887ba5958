<?xml version='1.0' encoding='UTF-8'?>
<routes>
  <vType id="ego_type" vClass="passenger" length="4.5" accel="2.6" decel="4.5" emergencyDecel="9" maxSpeed="8.3" sigma="0" color="1,0,0" />
  <vType id="cutter_t" vClass="passenger" accel="3.0" decel="4.5" maxSpeed="10" sigma="0" lcAssertive="5" lcCooperative="0" lcSpeedGain="0" />
  <vehicle id="cutter" type="cutter_t" depart="1" departLane="1" departPos="5" departSpeed="0">
    <route edges="WM ME" />
    <stop lane="ME_0" endPos="60" duration="20" />
  </vehicle>
  <vehicle id="ego" type="ego_type" depart="1.0" departLane="0" departSpeed="0">
    <route edges="WM ME" />
  </vehicle>
</routes>