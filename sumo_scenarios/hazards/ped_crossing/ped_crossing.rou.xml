<?xml version='1.0' encoding='UTF-8'?>
<routes>
  <vType id="ego_type" vClass="passenger" length="4.5" accel="2.6" decel="4.5" emergencyDecel="9" maxSpeed="8.3" sigma="0" color="1,0,0" />
  <vehicle id="ego" type="ego_type" depart="1.0" departLane="best" departSpeed="0">
    <route edges="WM ME" />
  </vehicle>
  <person id="ped" depart="27" departPos="247">
    <walk from="WM" to="MW" arrivalPos="240" />
  </person>
  <person id="ped2" depart="29" departPos="197">
    <walk from="EM" to="ME" arrivalPos="10" />
  </person>
</routes>