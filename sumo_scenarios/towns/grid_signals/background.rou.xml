<?xml version='1.0' encoding='UTF-8'?>
<routes>
    <vType id="car" vClass="passenger" />
    <vType id="bus_bus" vClass="bus" />
    <vType id="truck_truck" vClass="truck" />
    <vType id="moto_motorcycle" vClass="motorcycle" />
    <vehicle id="car0" type="car" depart="0.00" departLane="best" departSpeed="max">
        <route edges="left2A2 A2A1 A1A0 A0bottom0" />
    </vehicle>
    <vehicle id="bus0" type="bus_bus" depart="0.00" departLane="best" departSpeed="max">
        <route edges="A2A3 A3A4 A4B4 B4C4 C4D4 D4D3" />
    </vehicle>
    <vehicle id="truck0" type="truck_truck" depart="0.00" departLane="best" departSpeed="max">
        <route edges="E2E1 E1D1 D1D2 D2D3 D3D4 D4C4 C4C3" />
    </vehicle>
    <vehicle id="moto0" type="moto_motorcycle" depart="0.00" departLane="best" departSpeed="max">
        <route edges="C4D4 D4D3 D3D2 D2C2 C2C1 C1D1" />
    </vehicle>
    <vehicle id="car1" type="car" depart="0.60" departLane="best" departSpeed="max">
        <route edges="D0C0 C0B0 B0A0 A0A1 A1A2 A2A3 A3A4 A4left4" />
    </vehicle>
    <vehicle id="car2" type="car" depart="1.20" departLane="best" departSpeed="max">
        <route edges="right0E0 E0E1 E1E2 E2E3 E3D3 D3D2" />
    </vehicle>
    <vehicle id="car3" type="car" depart="1.80" departLane="best" departSpeed="max">
        <route edges="top1B4 B4B3 B3B2 B2B1 B1A1 A1left1" />
    </vehicle>
    <vehicle id="car4" type="car" depart="2.40" departLane="best" departSpeed="max">
        <route edges="E3D3 D3C3 C3B3 B3A3 A3A2 A2A1 A1A0 A0bottom0" />
    </vehicle>
    <vehicle id="car5" type="car" depart="3.00" departLane="best" departSpeed="max">
        <route edges="A1B1 B1B2 B2B3 B3A3 A3left3" />
    </vehicle>
    <vehicle id="car6" type="car" depart="3.60" departLane="best" departSpeed="max">
        <route edges="left2A2 A2B2 B2C2 C2C3 C3C4 C4D4" />
    </vehicle>
    <vehicle id="car7" type="car" depart="4.20" departLane="best" departSpeed="max">
        <route edges="C2C1 C1C0 C0D0 D0E0" />
    </vehicle>
    <vehicle id="car8" type="car" depart="4.80" departLane="best" departSpeed="max">
        <route edges="right3E3 E3D3 D3C3 C3B3 B3A3 A3A2 A2A1 A1A0 A0B0" />
    </vehicle>
    <vehicle id="car9" type="car" depart="5.40" departLane="best" departSpeed="max">
        <route edges="right3E3 E3E4 E4D4 D4D3" />
    </vehicle>
    <vehicle id="car10" type="car" depart="6.00" departLane="best" departSpeed="max">
        <route edges="D3D2 D2C2 C2B2 B2A2 A2left2" />
    </vehicle>
    <vehicle id="car11" type="car" depart="6.60" departLane="best" departSpeed="max">
        <route edges="top3D4 D4D3 D3D2 D2C2 C2B2 B2A2" />
    </vehicle>
    <vehicle id="car12" type="car" depart="7.20" departLane="best" departSpeed="max">
        <route edges="B1A1 A1left1" />
    </vehicle>
    <vehicle id="car13" type="car" depart="7.80" departLane="best" departSpeed="max">
        <route edges="right4E4 E4D4 D4D3 D3D2 D2D1 D1D0 D0bottom3" />
    </vehicle>
    <vehicle id="car14" type="car" depart="8.40" departLane="best" departSpeed="max">
        <route edges="right3E3 E3D3 D3D4 D4top3" />
    </vehicle>
    <vehicle id="car15" type="car" depart="9.00" departLane="best" departSpeed="max">
        <route edges="bottom3D0 D0D1 D1D2 D2D3 D3D4 D4E4 E4top4" />
    </vehicle>
    <vehicle id="truck1" type="truck_truck" depart="9.00" departLane="best" departSpeed="max">
        <route edges="top0A4 A4A3 A3left3" />
    </vehicle>
    <vehicle id="moto1" type="moto_motorcycle" depart="9.00" departLane="best" departSpeed="max">
        <route edges="B0B1 B1B2 B2A2" />
    </vehicle>
    <vehicle id="car16" type="car" depart="9.60" departLane="best" departSpeed="max">
        <route edges="E0E1 E1E2 E2E3 E3E4 E4D4 D4C4 C4top2" />
    </vehicle>
    <vehicle id="car17" type="car" depart="10.20" departLane="best" departSpeed="max">
        <route edges="right3E3 E3D3 D3D2 D2D1 D1D0 D0bottom3" />
    </vehicle>
    <vehicle id="car18" type="car" depart="10.80" departLane="best" departSpeed="max">
        <route edges="top0A4 A4B4 B4C4 C4top2" />
    </vehicle>
    <vehicle id="car19" type="car" depart="11.40" departLane="best" departSpeed="max">
        <route edges="left4A4 A4A3 A3A2 A2A1 A1A0 A0left0" />
    </vehicle>
    <vehicle id="car20" type="car" depart="12.00" departLane="best" departSpeed="max">
        <route edges="C2D2 D2D1 D1D0 D0C0 C0B0 B0bottom1" />
    </vehicle>
    <vehicle id="car21" type="car" depart="12.60" departLane="best" departSpeed="max">
        <route edges="B0B1 B1B2 B2B3 B3B4 B4A4 A4left4" />
    </vehicle>
    <vehicle id="car22" type="car" depart="13.20" departLane="best" departSpeed="max">
        <route edges="left1A1 A1A2 A2A3 A3B3 B3B2" />
    </vehicle>
    <vehicle id="car23" type="car" depart="13.80" departLane="best" departSpeed="max">
        <route edges="D4E4 E4E3 E3D3 D3C3 C3B3 B3A3 A3A4 A4B4" />
    </vehicle>
    <vehicle id="car24" type="car" depart="14.40" departLane="best" departSpeed="max">
        <route edges="left2A2 A2B2 B2C2 C2D2 D2D1 D1D0 D0bottom3" />
    </vehicle>
    <vehicle id="car25" type="car" depart="15.00" departLane="best" departSpeed="max">
        <route edges="B4C4 C4D4 D4top3" />
    </vehicle>
    <vehicle id="bus1" type="bus_bus" depart="15.00" departLane="best" departSpeed="max">
        <route edges="B3B2 B2B1 B1B0 B0C0 C0bottom2" />
    </vehicle>
    <vehicle id="car26" type="car" depart="15.60" departLane="best" departSpeed="max">
        <route edges="top4E4 E4E3 E3E2 E2D2 D2D1 D1E1" />
    </vehicle>
    <vehicle id="car27" type="car" depart="16.20" departLane="best" departSpeed="max">
        <route edges="bottom4E0 E0E1 E1E2 E2D2 D2D3 D3E3" />
    </vehicle>
    <vehicle id="car28" type="car" depart="16.80" departLane="best" departSpeed="max">
        <route edges="right4E4 E4E3 E3E2 E2E1 E1E0 E0right0" />
    </vehicle>
    <vehicle id="car29" type="car" depart="17.40" departLane="best" departSpeed="max">
        <route edges="C2D2 D2D1 D1D0 D0C0 C0B0 B0A0 A0bottom0" />
    </vehicle>
    <vehicle id="car30" type="car" depart="18.00" departLane="best" departSpeed="max">
        <route edges="D2C2 C2B2 B2B1 B1B0 B0A0" />
    </vehicle>
    <vehicle id="truck2" type="truck_truck" depart="18.00" departLane="best" departSpeed="max">
        <route edges="C2C3 C3B3 B3A3 A3A2 A2A1 A1A0 A0bottom0" />
    </vehicle>
    <vehicle id="moto2" type="moto_motorcycle" depart="18.00" departLane="best" departSpeed="max">
        <route edges="D0E0 E0E1 E1E2 E2D2 D2C2 C2B2 B2A2 A2A3" />
    </vehicle>
    <vehicle id="car31" type="car" depart="18.60" departLane="best" departSpeed="max">
        <route edges="C1D1 D1D2 D2D3 D3D4 D4E4 E4E3" />
    </vehicle>
    <vehicle id="car32" type="car" depart="19.20" departLane="best" departSpeed="max">
        <route edges="top0A4 A4A3 A3A2 A2B2 B2B1 B1A1" />
    </vehicle>
    <vehicle id="car33" type="car" depart="19.80" departLane="best" departSpeed="max">
        <route edges="left2A2 A2B2 B2B3 B3B4 B4top1" />
    </vehicle>
    <vehicle id="car34" type="car" depart="20.40" departLane="best" departSpeed="max">
        <route edges="top1B4 B4B3 B3B2 B2B1 B1B0 B0C0 C0bottom2" />
    </vehicle>
    <vehicle id="car35" type="car" depart="21.00" departLane="best" departSpeed="max">
        <route edges="C4C3 C3B3 B3A3 A3A4 A4top0" />
    </vehicle>
    <vehicle id="car36" type="car" depart="21.60" departLane="best" departSpeed="max">
        <route edges="bottom4E0 E0E1 E1E2 E2E3 E3E4 E4D4 D4C4 C4B4 B4A4 A4top0" />
    </vehicle>
    <vehicle id="car37" type="car" depart="22.20" departLane="best" departSpeed="max">
        <route edges="left0A0 A0B0 B0C0 C0D0 D0D1 D1D2 D2D3 D3E3 E3E2" />
    </vehicle>
    <vehicle id="car38" type="car" depart="22.80" departLane="best" departSpeed="max">
        <route edges="E1E2 E2E3 E3E4 E4D4 D4C4 C4B4 B4A4 A4left4" />
    </vehicle>
    <vehicle id="car39" type="car" depart="23.40" departLane="best" departSpeed="max">
        <route edges="top4E4 E4E3 E3D3 D3C3 C3C2 C2D2" />
    </vehicle>
    <vehicle id="car40" type="car" depart="24.00" departLane="best" departSpeed="max">
        <route edges="B1A1 A1A0 A0left0" />
    </vehicle>
    <vehicle id="car41" type="car" depart="24.60" departLane="best" departSpeed="max">
        <route edges="right2E2 E2D2 D2C2 C2B2 B2B3 B3B4 B4top1" />
    </vehicle>
    <vehicle id="car42" type="car" depart="25.20" departLane="best" departSpeed="max">
        <route edges="top4E4 E4D4 D4C4 C4C3 C3D3" />
    </vehicle>
    <vehicle id="car43" type="car" depart="25.80" departLane="best" departSpeed="max">
        <route edges="top3D4 D4D3 D3D2 D2E2 E2E3" />
    </vehicle>
    <vehicle id="car44" type="car" depart="26.40" departLane="best" departSpeed="max">
        <route edges="A1A0 A0B0 B0C0 C0D0 D0D1 D1D2 D2D3 D3D4 D4top3" />
    </vehicle>
    <vehicle id="car45" type="car" depart="27.00" departLane="best" departSpeed="max">
        <route edges="left3A3 A3B3 B3C3 C3C4 C4B4" />
    </vehicle>
    <vehicle id="truck3" type="truck_truck" depart="27.00" departLane="best" departSpeed="max">
        <route edges="B2A2 A2A1 A1A0 A0B0" />
    </vehicle>
    <vehicle id="moto3" type="moto_motorcycle" depart="27.00" departLane="best" departSpeed="max">
        <route edges="A2A3 A3B3 B3C3 C3D3 D3D2 D2D1 D1C1" />
    </vehicle>
    <vehicle id="car46" type="car" depart="27.60" departLane="best" departSpeed="max">
        <route edges="C4D4 D4D3 D3D2 D2D1 D1E1" />
    </vehicle>
    <vehicle id="car47" type="car" depart="28.20" departLane="best" departSpeed="max">
        <route edges="B2A2 A2A1 A1A0 A0B0 B0C0 C0D0" />
    </vehicle>
    <vehicle id="car48" type="car" depart="28.80" departLane="best" departSpeed="max">
        <route edges="bottom0A0 A0A1 A1A2 A2A3 A3A4 A4B4 B4C4 C4D4 D4E4 E4right4" />
    </vehicle>
    <vehicle id="car49" type="car" depart="29.40" departLane="best" departSpeed="max">
        <route edges="bottom2C0 C0C1 C1C2 C2C3 C3B3 B3A3 A3left3" />
    </vehicle>
    <vehicle id="car50" type="car" depart="30.00" departLane="best" departSpeed="max">
        <route edges="top1B4 B4B3 B3B2 B2C2 C2D2 D2E2 E2right2" />
    </vehicle>
    <vehicle id="bus2" type="bus_bus" depart="30.00" departLane="best" departSpeed="max">
        <route edges="left3A3 A3B3 B3C3 C3D3 D3E3 E3E2 E2E1 E1E0 E0right0" />
    </vehicle>
    <vehicle id="car51" type="car" depart="30.60" departLane="best" departSpeed="max">
        <route edges="left0A0 A0A1 A1A2 A2left2" />
    </vehicle>
    <vehicle id="car52" type="car" depart="31.20" departLane="best" departSpeed="max">
        <route edges="right1E1 E1D1 D1D2 D2D3 D3D4 D4C4 C4C3" />
    </vehicle>
    <vehicle id="car53" type="car" depart="31.80" departLane="best" departSpeed="max">
        <route edges="right2E2 E2D2 D2C2 C2C3 C3D3" />
    </vehicle>
    <vehicle id="car54" type="car" depart="32.40" departLane="best" departSpeed="max">
        <route edges="A0A1 A1B1 B1B2" />
    </vehicle>
    <vehicle id="car55" type="car" depart="33.00" departLane="best" departSpeed="max">
        <route edges="A1A2 A2A3 A3B3 B3C3 C3D3 D3E3 E3right3" />
    </vehicle>
    <vehicle id="car56" type="car" depart="33.60" departLane="best" departSpeed="max">
        <route edges="top0A4 A4A3 A3A2 A2A1 A1B1 B1C1 C1D1 D1E1 E1right1" />
    </vehicle>
    <vehicle id="car57" type="car" depart="34.20" departLane="best" departSpeed="max">
        <route edges="D1E1 E1E0 E0D0 D0C0 C0B0 B0A0 A0left0" />
    </vehicle>
    <vehicle id="car58" type="car" depart="34.80" departLane="best" departSpeed="max">
        <route edges="top0A4 A4B4 B4C4 C4D4 D4E4 E4right4" />
    </vehicle>
    <vehicle id="car59" type="car" depart="35.40" departLane="best" departSpeed="max">
        <route edges="B0C0 C0C1 C1D1" />
    </vehicle>
    <vehicle id="car60" type="car" depart="36.00" departLane="best" departSpeed="max">
        <route edges="A4B4 B4C4 C4D4 D4E4 E4E3 E3E2 E2E1 E1E0 E0bottom4" />
    </vehicle>
    <vehicle id="truck4" type="truck_truck" depart="36.00" departLane="best" departSpeed="max">
        <route edges="top4E4 E4D4 D4C4" />
    </vehicle>
    <vehicle id="moto4" type="moto_motorcycle" depart="36.00" departLane="best" departSpeed="max">
        <route edges="B3A3 A3A2 A2A1 A1A0 A0B0 B0C0 C0D0 D0E0 E0right0" />
    </vehicle>
    <vehicle id="car61" type="car" depart="36.60" departLane="best" departSpeed="max">
        <route edges="right1E1 E1D1 D1C1 C1B1 B1A1 A1A2 A2left2" />
    </vehicle>
    <vehicle id="car62" type="car" depart="37.20" departLane="best" departSpeed="max">
        <route edges="bottom1B0 B0B1 B1B2 B2B3 B3B4 B4C4 C4D4" />
    </vehicle>
    <vehicle id="car63" type="car" depart="37.80" departLane="best" departSpeed="max">
        <route edges="C4C3 C3C2 C2D2 D2E2 E2right2" />
    </vehicle>
    <vehicle id="car64" type="car" depart="38.40" departLane="best" departSpeed="max">
        <route edges="E3E2 E2D2 D2C2 C2B2 B2A2 A2A3 A3A4 A4left4" />
    </vehicle>
    <vehicle id="car65" type="car" depart="39.00" departLane="best" departSpeed="max">
        <route edges="bottom3D0 D0D1 D1D2 D2D3 D3D4 D4top3" />
    </vehicle>
    <vehicle id="car66" type="car" depart="39.60" departLane="best" departSpeed="max">
        <route edges="C1C2 C2B2 B2B1 B1A1" />
    </vehicle>
    <vehicle id="car67" type="car" depart="40.20" departLane="best" departSpeed="max">
        <route edges="top4E4 E4E3 E3E2 E2D2 D2C2" />
    </vehicle>
    <vehicle id="car68" type="car" depart="40.80" departLane="best" departSpeed="max">
        <route edges="E4D4 D4C4 C4C3 C3C2" />
    </vehicle>
    <vehicle id="car69" type="car" depart="41.40" departLane="best" departSpeed="max">
        <route edges="B2B1 B1A1 A1A2 A2A3 A3A4 A4left4" />
    </vehicle>
    <vehicle id="car70" type="car" depart="42.00" departLane="best" departSpeed="max">
        <route edges="D3C3 C3C2 C2C1 C1C0 C0D0 D0D1" />
    </vehicle>
    <vehicle id="car71" type="car" depart="42.60" departLane="best" departSpeed="max">
        <route edges="C2D2 D2D3 D3D4 D4C4 C4B4 B4A4 A4left4" />
    </vehicle>
    <vehicle id="car72" type="car" depart="43.20" departLane="best" departSpeed="max">
        <route edges="A4B4 B4C4 C4D4 D4D3 D3D2 D2D1 D1D0" />
    </vehicle>
    <vehicle id="car73" type="car" depart="43.80" departLane="best" departSpeed="max">
        <route edges="C2D2 D2E2 E2E3 E3E4" />
    </vehicle>
    <vehicle id="car74" type="car" depart="44.40" departLane="best" departSpeed="max">
        <route edges="right4E4 E4D4 D4C4 C4B4 B4A4 A4A3 A3A2 A2A1 A1A0" />
    </vehicle>
    <vehicle id="car75" type="car" depart="45.00" departLane="best" departSpeed="max">
        <route edges="C2B2 B2A2 A2left2" />
    </vehicle>
    <vehicle id="bus3" type="bus_bus" depart="45.00" departLane="best" departSpeed="max">
        <route edges="bottom0A0 A0A1 A1A2 A2B2 B2C2 C2C1" />
    </vehicle>
    <vehicle id="truck5" type="truck_truck" depart="45.00" departLane="best" departSpeed="max">
        <route edges="E0E1 E1E2 E2E3 E3E4 E4D4 D4C4 C4B4 B4top1" />
    </vehicle>
    <vehicle id="moto5" type="moto_motorcycle" depart="45.00" departLane="best" departSpeed="max">
        <route edges="right0E0 E0D0 D0C0 C0B0 B0A0 A0A1 A1A2 A2A3 A3A4 A4B4" />
    </vehicle>
    <vehicle id="car76" type="car" depart="45.60" departLane="best" departSpeed="max">
        <route edges="bottom1B0 B0C0 C0D0 D0E0 E0right0" />
    </vehicle>
    <vehicle id="car77" type="car" depart="46.20" departLane="best" departSpeed="max">
        <route edges="right3E3 E3D3 D3C3 C3B3 B3A3 A3left3" />
    </vehicle>
    <vehicle id="car78" type="car" depart="46.80" departLane="best" departSpeed="max">
        <route edges="E3E2 E2E1 E1D1 D1C1 C1B1" />
    </vehicle>
    <vehicle id="car79" type="car" depart="47.40" departLane="best" departSpeed="max">
        <route edges="right0E0 E0E1 E1E2 E2E3 E3D3 D3D2" />
    </vehicle>
    <vehicle id="car80" type="car" depart="48.00" departLane="best" departSpeed="max">
        <route edges="top4E4 E4E3 E3E2 E2E1 E1D1 D1C1 C1B1 B1A1 A1left1" />
    </vehicle>
    <vehicle id="car81" type="car" depart="48.60" departLane="best" departSpeed="max">
        <route edges="E2D2 D2C2 C2B2 B2B1" />
    </vehicle>
    <vehicle id="car82" type="car" depart="49.20" departLane="best" departSpeed="max">
        <route edges="C1B1 B1B0 B0C0 C0bottom2" />
    </vehicle>
    <vehicle id="car83" type="car" depart="49.80" departLane="best" departSpeed="max">
        <route edges="E3D3 D3C3 C3B3 B3B2 B2B1 B1B0 B0C0" />
    </vehicle>
    <vehicle id="car84" type="car" depart="50.40" departLane="best" departSpeed="max">
        <route edges="C3C4 C4D4 D4E4 E4E3 E3right3" />
    </vehicle>
    <vehicle id="car85" type="car" depart="51.00" departLane="best" departSpeed="max">
        <route edges="E4E3 E3E2 E2right2" />
    </vehicle>
    <vehicle id="car86" type="car" depart="51.60" departLane="best" departSpeed="max">
        <route edges="bottom3D0 D0C0 C0B0 B0A0 A0left0" />
    </vehicle>
    <vehicle id="car87" type="car" depart="52.20" departLane="best" departSpeed="max">
        <route edges="top4E4 E4E3 E3E2 E2E1 E1right1" />
    </vehicle>
    <vehicle id="car88" type="car" depart="52.80" departLane="best" departSpeed="max">
        <route edges="top3D4 D4D3 D3E3 E3right3" />
    </vehicle>
    <vehicle id="car89" type="car" depart="53.40" departLane="best" departSpeed="max">
        <route edges="right4E4 E4D4 D4C4 C4B4 B4B3 B3A3 A3A4" />
    </vehicle>
    <vehicle id="car90" type="car" depart="54.00" departLane="best" departSpeed="max">
        <route edges="bottom1B0 B0B1 B1B2 B2B3 B3B4 B4A4 A4left4" />
    </vehicle>
    <vehicle id="truck6" type="truck_truck" depart="54.00" departLane="best" departSpeed="max">
        <route edges="left3A3 A3A2 A2A1 A1B1 B1B2" />
    </vehicle>
    <vehicle id="moto6" type="moto_motorcycle" depart="54.00" departLane="best" departSpeed="max">
        <route edges="right4E4 E4D4 D4top3" />
    </vehicle>
    <vehicle id="car91" type="car" depart="54.60" departLane="best" departSpeed="max">
        <route edges="E2D2 D2C2 C2B2 B2A2 A2A1 A1A0 A0left0" />
    </vehicle>
    <vehicle id="car92" type="car" depart="55.20" departLane="best" departSpeed="max">
        <route edges="E0E1 E1E2 E2E3 E3E4 E4top4" />
    </vehicle>
    <vehicle id="car93" type="car" depart="55.80" departLane="best" departSpeed="max">
        <route edges="C4C3 C3C2 C2C1 C1C0 C0D0 D0E0 E0right0" />
    </vehicle>
    <vehicle id="car94" type="car" depart="56.40" departLane="best" departSpeed="max">
        <route edges="bottom4E0 E0E1 E1E2 E2E3 E3E4 E4D4 D4top3" />
    </vehicle>
    <vehicle id="car95" type="car" depart="57.00" departLane="best" departSpeed="max">
        <route edges="B3C3 C3C2 C2C1 C1C0 C0B0 B0bottom1" />
    </vehicle>
    <vehicle id="car96" type="car" depart="57.60" departLane="best" departSpeed="max">
        <route edges="top3D4 D4D3 D3D2 D2D1 D1D0 D0C0" />
    </vehicle>
    <vehicle id="car97" type="car" depart="58.20" departLane="best" departSpeed="max">
        <route edges="A3B3 B3C3 C3C2 C2C1 C1C0 C0D0 D0D1" />
    </vehicle>
    <vehicle id="car98" type="car" depart="58.80" departLane="best" departSpeed="max">
        <route edges="bottom2C0 C0C1 C1C2 C2D2 D2E2 E2E1" />
    </vehicle>
    <vehicle id="car99" type="car" depart="59.40" departLane="best" departSpeed="max">
        <route edges="B4A4 A4A3 A3B3 B3C3 C3D3 D3E3 E3E4 E4right4" />
    </vehicle>
    <vehicle id="car100" type="car" depart="60.00" departLane="best" departSpeed="max">
        <route edges="B0B1 B1B2 B2B3 B3A3 A3left3" />
    </vehicle>
    <vehicle id="bus4" type="bus_bus" depart="60.00" departLane="best" departSpeed="max">
        <route edges="A1A2 A2B2 B2B1 B1B0 B0C0 C0C1" />
    </vehicle>
    <vehicle id="car101" type="car" depart="60.60" departLane="best" departSpeed="max">
        <route edges="left0A0 A0B0 B0C0 C0C1 C1C2 C2C3 C3D3 D3D2" />
    </vehicle>
    <vehicle id="car102" type="car" depart="61.20" departLane="best" departSpeed="max">
        <route edges="C3B3 B3B2 B2A2 A2A3" />
    </vehicle>
    <vehicle id="car103" type="car" depart="61.80" departLane="best" departSpeed="max">
        <route edges="left0A0 A0B0 B0C0 C0D0 D0bottom3" />
    </vehicle>
    <vehicle id="car104" type="car" depart="62.40" departLane="best" departSpeed="max">
        <route edges="E3D3 D3D2 D2D1 D1E1 E1E0 E0D0 D0D1" />
    </vehicle>
    <vehicle id="car105" type="car" depart="63.00" departLane="best" departSpeed="max">
        <route edges="bottom2C0 C0C1 C1C2 C2C3 C3D3 D3E3 E3E4 E4D4" />
    </vehicle>
    <vehicle id="truck7" type="truck_truck" depart="63.00" departLane="best" departSpeed="max">
        <route edges="B0A0 A0A1 A1B1 B1C1 C1D1 D1E1 E1right1" />
    </vehicle>
    <vehicle id="moto7" type="moto_motorcycle" depart="63.00" departLane="best" departSpeed="max">
        <route edges="B0A0 A0A1 A1A2 A2A3 A3A4 A4B4 B4top1" />
    </vehicle>
    <vehicle id="car106" type="car" depart="63.60" departLane="best" departSpeed="max">
        <route edges="C1C2 C2C3 C3C4 C4D4 D4top3" />
    </vehicle>
    <vehicle id="car107" type="car" depart="64.20" departLane="best" departSpeed="max">
        <route edges="C3B3 B3B4 B4top1" />
    </vehicle>
    <vehicle id="car108" type="car" depart="64.80" departLane="best" departSpeed="max">
        <route edges="left3A3 A3B3 B3B2 B2B1 B1B0 B0bottom1" />
    </vehicle>
    <vehicle id="car109" type="car" depart="65.40" departLane="best" departSpeed="max">
        <route edges="D2C2 C2C1 C1C0 C0D0 D0E0 E0bottom4" />
    </vehicle>
    <vehicle id="car110" type="car" depart="66.00" departLane="best" departSpeed="max">
        <route edges="B0A0 A0A1 A1A2 A2A3 A3A4 A4left4" />
    </vehicle>
    <vehicle id="car111" type="car" depart="66.60" departLane="best" departSpeed="max">
        <route edges="C4C3 C3D3 D3E3 E3right3" />
    </vehicle>
    <vehicle id="car112" type="car" depart="67.20" departLane="best" departSpeed="max">
        <route edges="top0A4 A4A3 A3A2 A2B2 B2C2 C2D2 D2E2 E2right2" />
    </vehicle>
    <vehicle id="car113" type="car" depart="67.80" departLane="best" departSpeed="max">
        <route edges="D4E4 E4E3 E3D3 D3C3 C3B3 B3A3 A3A2" />
    </vehicle>
    <vehicle id="car114" type="car" depart="68.40" departLane="best" departSpeed="max">
        <route edges="left1A1 A1B1 B1C1 C1D1 D1E1 E1E2 E2E3 E3E4 E4top4" />
    </vehicle>
    <vehicle id="car115" type="car" depart="69.00" departLane="best" departSpeed="max">
        <route edges="left2A2 A2A1 A1A0 A0B0" />
    </vehicle>
    <vehicle id="car116" type="car" depart="69.60" departLane="best" departSpeed="max">
        <route edges="right3E3 E3D3 D3C3 C3B3 B3B2 B2B1 B1B0 B0bottom1" />
    </vehicle>
    <vehicle id="car117" type="car" depart="70.20" departLane="best" departSpeed="max">
        <route edges="left2A2 A2B2 B2C2 C2D2 D2D3 D3D4 D4E4 E4E3" />
    </vehicle>
    <vehicle id="car118" type="car" depart="70.80" departLane="best" departSpeed="max">
        <route edges="B3A3 A3A2 A2A1" />
    </vehicle>
    <vehicle id="car119" type="car" depart="71.40" departLane="best" departSpeed="max">
        <route edges="B1C1 C1C2 C2C3 C3C4 C4top2" />
    </vehicle>
    <vehicle id="car120" type="car" depart="72.00" departLane="best" departSpeed="max">
        <route edges="left1A1 A1A2 A2A3 A3A4 A4top0" />
    </vehicle>
    <vehicle id="truck8" type="truck_truck" depart="72.00" departLane="best" departSpeed="max">
        <route edges="A4B4 B4B3 B3B2 B2B1 B1A1 A1left1" />
    </vehicle>
    <vehicle id="moto8" type="moto_motorcycle" depart="72.00" departLane="best" departSpeed="max">
        <route edges="left4A4 A4B4 B4C4 C4D4 D4E4 E4E3 E3right3" />
    </vehicle>
    <vehicle id="car121" type="car" depart="72.60" departLane="best" departSpeed="max">
        <route edges="bottom1B0 B0B1 B1B2 B2B3 B3C3 C3D3 D3E3 E3E4" />
    </vehicle>
    <vehicle id="car122" type="car" depart="73.20" departLane="best" departSpeed="max">
        <route edges="right4E4 E4D4 D4C4 C4B4 B4A4 A4A3 A3A2 A2A1 A1left1" />
    </vehicle>
    <vehicle id="car123" type="car" depart="73.80" departLane="best" departSpeed="max">
        <route edges="E3E2 E2E1 E1E0 E0D0 D0C0 C0B0 B0B1" />
    </vehicle>
    <vehicle id="car124" type="car" depart="74.40" departLane="best" departSpeed="max">
        <route edges="A0A1 A1B1 B1C1 C1D1 D1E1 E1E0 E0bottom4" />
    </vehicle>
    <vehicle id="car125" type="car" depart="75.00" departLane="best" departSpeed="max">
        <route edges="left1A1 A1A2 A2A3 A3A4 A4top0" />
    </vehicle>
    <vehicle id="bus5" type="bus_bus" depart="75.00" departLane="best" departSpeed="max">
        <route edges="E4D4 D4C4 C4B4 B4A4 A4A3 A3left3" />
    </vehicle>
    <vehicle id="car126" type="car" depart="75.60" departLane="best" departSpeed="max">
        <route edges="right0E0 E0D0 D0C0 C0C1 C1C2 C2C3 C3C4 C4top2" />
    </vehicle>
    <vehicle id="car127" type="car" depart="76.20" departLane="best" departSpeed="max">
        <route edges="E3E2 E2E1 E1D1 D1C1 C1B1 B1A1 A1A0 A0B0" />
    </vehicle>
    <vehicle id="car128" type="car" depart="76.80" departLane="best" departSpeed="max">
        <route edges="B0A0 A0A1 A1A2 A2B2 B2C2 C2D2 D2E2 E2right2" />
    </vehicle>
    <vehicle id="car129" type="car" depart="77.40" departLane="best" departSpeed="max">
        <route edges="top1B4 B4C4 C4D4" />
    </vehicle>
    <vehicle id="car130" type="car" depart="78.00" departLane="best" departSpeed="max">
        <route edges="right4E4 E4D4 D4D3 D3D2 D2D1 D1D0 D0C0" />
    </vehicle>
    <vehicle id="car131" type="car" depart="78.60" departLane="best" departSpeed="max">
        <route edges="C3C4 C4B4 B4A4 A4A3 A3A2 A2A1 A1left1" />
    </vehicle>
    <vehicle id="car132" type="car" depart="79.20" departLane="best" departSpeed="max">
        <route edges="E2E1 E1E0 E0D0 D0bottom3" />
    </vehicle>
    <vehicle id="car133" type="car" depart="79.80" departLane="best" departSpeed="max">
        <route edges="B3C3 C3D3 D3E3 E3right3" />
    </vehicle>
    <vehicle id="car134" type="car" depart="80.40" departLane="best" departSpeed="max">
        <route edges="top0A4 A4B4 B4C4 C4D4 D4E4 E4top4" />
    </vehicle>
    <vehicle id="car135" type="car" depart="81.00" departLane="best" departSpeed="max">
        <route edges="A1B1 B1C1 C1D1 D1E1 E1E0 E0D0" />
    </vehicle>
    <vehicle id="truck9" type="truck_truck" depart="81.00" departLane="best" departSpeed="max">
        <route edges="top3D4 D4D3 D3D2 D2D1 D1C1 C1B1 B1A1 A1left1" />
    </vehicle>
    <vehicle id="moto9" type="moto_motorcycle" depart="81.00" departLane="best" departSpeed="max">
        <route edges="right1E1 E1E2 E2E3 E3E4 E4right4" />
    </vehicle>
    <vehicle id="car136" type="car" depart="81.60" departLane="best" departSpeed="max">
        <route edges="D2E2 E2E3 E3right3" />
    </vehicle>
    <vehicle id="car137" type="car" depart="82.20" departLane="best" departSpeed="max">
        <route edges="right3E3 E3D3 D3C3 C3B3 B3B2 B2B1 B1B0 B0A0" />
    </vehicle>
    <vehicle id="car138" type="car" depart="82.80" departLane="best" departSpeed="max">
        <route edges="right2E2 E2D2 D2C2 C2B2 B2A2 A2A1 A1left1" />
    </vehicle>
    <vehicle id="car139" type="car" depart="83.40" departLane="best" departSpeed="max">
        <route edges="top0A4 A4A3 A3A2 A2B2 B2C2 C2D2 D2E2 E2E3" />
    </vehicle>
    <vehicle id="car140" type="car" depart="84.00" departLane="best" departSpeed="max">
        <route edges="C2C3 C3D3 D3D2 D2D1 D1E1 E1E2" />
    </vehicle>
    <vehicle id="car141" type="car" depart="84.60" departLane="best" departSpeed="max">
        <route edges="right2E2 E2D2 D2C2 C2B2 B2A2 A2A3 A3A4 A4left4" />
    </vehicle>
    <vehicle id="car142" type="car" depart="85.20" departLane="best" departSpeed="max">
        <route edges="A1B1 B1B2 B2B3 B3A3 A3left3" />
    </vehicle>
    <vehicle id="car143" type="car" depart="85.80" departLane="best" departSpeed="max">
        <route edges="D2E2 E2right2" />
    </vehicle>
    <vehicle id="car144" type="car" depart="86.40" departLane="best" departSpeed="max">
        <route edges="top3D4 D4D3 D3D2 D2D1 D1C1 C1B1 B1B0 B0C0" />
    </vehicle>
    <vehicle id="car145" type="car" depart="87.00" departLane="best" departSpeed="max">
        <route edges="left2A2 A2B2 B2B3 B3B4 B4top1" />
    </vehicle>
    <vehicle id="car146" type="car" depart="87.60" departLane="best" departSpeed="max">
        <route edges="top4E4 E4D4 D4C4 C4B4" />
    </vehicle>
    <vehicle id="car147" type="car" depart="88.20" departLane="best" departSpeed="max">
        <route edges="top2C4 C4C3 C3C2 C2B2 B2A2 A2A1" />
    </vehicle>
    <vehicle id="car148" type="car" depart="88.80" departLane="best" departSpeed="max">
        <route edges="top3D4 D4D3 D3C3 C3B3 B3A3 A3left3" />
    </vehicle>
    <vehicle id="car149" type="car" depart="89.40" departLane="best" departSpeed="max">
        <route edges="top3D4 D4C4 C4B4 B4A4 A4top0" />
    </vehicle>
    <vehicle id="car150" type="car" depart="90.00" departLane="best" departSpeed="max">
        <route edges="B1C1 C1C0 C0D0" />
    </vehicle>
    <vehicle id="bus6" type="bus_bus" depart="90.00" departLane="best" departSpeed="max">
        <route edges="right4E4 E4E3 E3E2 E2E1 E1right1" />
    </vehicle>
    <vehicle id="truck10" type="truck_truck" depart="90.00" departLane="best" departSpeed="max">
        <route edges="left1A1 A1B1 B1C1 C1D1 D1E1 E1E2 E2E3 E3E4 E4right4" />
    </vehicle>
    <vehicle id="moto10" type="moto_motorcycle" depart="90.00" departLane="best" departSpeed="max">
        <route edges="B1A1 A1left1" />
    </vehicle>
    <vehicle id="car151" type="car" depart="90.60" departLane="best" departSpeed="max">
        <route edges="right0E0 E0D0 D0C0 C0B0 B0B1 B1A1" />
    </vehicle>
    <vehicle id="car152" type="car" depart="91.20" departLane="best" departSpeed="max">
        <route edges="left0A0 A0B0 B0C0 C0C1 C1C2 C2C3 C3B3" />
    </vehicle>
    <vehicle id="car153" type="car" depart="91.80" departLane="best" departSpeed="max">
        <route edges="E1D1 D1C1 C1C2 C2C3 C3C4 C4top2" />
    </vehicle>
    <vehicle id="car154" type="car" depart="92.40" departLane="best" departSpeed="max">
        <route edges="C3D3 D3D4 D4top3" />
    </vehicle>
    <vehicle id="car155" type="car" depart="93.00" departLane="best" departSpeed="max">
        <route edges="A0A1 A1A2 A2A3 A3B3 B3C3 C3D3 D3E3 E3right3" />
    </vehicle>
    <vehicle id="car156" type="car" depart="93.60" departLane="best" departSpeed="max">
        <route edges="bottom3D0 D0D1 D1D2 D2D3 D3D4 D4top3" />
    </vehicle>
    <vehicle id="car157" type="car" depart="94.20" departLane="best" departSpeed="max">
        <route edges="right0E0 E0D0 D0D1 D1D2 D2D3 D3C3" />
    </vehicle>
    <vehicle id="car158" type="car" depart="94.80" departLane="best" departSpeed="max">
        <route edges="D4D3 D3D2 D2D1 D1C1 C1B1 B1A1 A1A0" />
    </vehicle>
    <vehicle id="car159" type="car" depart="95.40" departLane="best" departSpeed="max">
        <route edges="left2A2 A2B2 B2B1 B1C1" />
    </vehicle>
    <vehicle id="car160" type="car" depart="96.00" departLane="best" departSpeed="max">
        <route edges="left4A4 A4B4 B4B3 B3B2 B2B1 B1B0 B0bottom1" />
    </vehicle>
    <vehicle id="car161" type="car" depart="96.60" departLane="best" departSpeed="max">
        <route edges="D1E1 E1E2 E2E3 E3E4 E4D4 D4C4 C4B4 B4top1" />
    </vehicle>
    <vehicle id="car162" type="car" depart="97.20" departLane="best" departSpeed="max">
        <route edges="E2D2 D2C2 C2B2 B2B1 B1B0 B0bottom1" />
    </vehicle>
    <vehicle id="car163" type="car" depart="97.80" departLane="best" departSpeed="max">
        <route edges="B2B3 B3B4 B4top1" />
    </vehicle>
    <vehicle id="car164" type="car" depart="98.40" departLane="best" departSpeed="max">
        <route edges="top2C4 C4D4 D4D3 D3D2" />
    </vehicle>
    <vehicle id="car165" type="car" depart="99.00" departLane="best" departSpeed="max">
        <route edges="top1B4 B4B3 B3B2 B2B1 B1B0 B0C0 C0D0 D0bottom3" />
    </vehicle>
    <vehicle id="truck11" type="truck_truck" depart="99.00" departLane="best" departSpeed="max">
        <route edges="bottom1B0 B0B1 B1B2 B2B3 B3C3 C3D3 D3E3 E3right3" />
    </vehicle>
    <vehicle id="moto11" type="moto_motorcycle" depart="99.00" departLane="best" departSpeed="max">
        <route edges="right1E1 E1D1 D1C1 C1B1 B1B0" />
    </vehicle>
    <vehicle id="car166" type="car" depart="99.60" departLane="best" departSpeed="max">
        <route edges="D1D2 D2D3 D3C3 C3C4 C4D4" />
    </vehicle>
    <vehicle id="car167" type="car" depart="100.20" departLane="best" departSpeed="max">
        <route edges="E3E4 E4D4 D4D3 D3D2 D2D1 D1D0 D0C0" />
    </vehicle>
    <vehicle id="car168" type="car" depart="100.80" departLane="best" departSpeed="max">
        <route edges="left2A2 A2B2 B2C2 C2C1 C1C0 C0bottom2" />
    </vehicle>
    <vehicle id="car169" type="car" depart="101.40" departLane="best" departSpeed="max">
        <route edges="E4E3 E3D3 D3C3 C3B3 B3A3 A3A4 A4left4" />
    </vehicle>
    <vehicle id="car170" type="car" depart="102.00" departLane="best" departSpeed="max">
        <route edges="bottom1B0 B0B1 B1B2 B2B3 B3C3 C3D3 D3E3 E3E4" />
    </vehicle>
    <vehicle id="car171" type="car" depart="102.60" departLane="best" departSpeed="max">
        <route edges="right2E2 E2D2 D2C2 C2B2 B2A2 A2A3 A3B3" />
    </vehicle>
    <vehicle id="car172" type="car" depart="103.20" departLane="best" departSpeed="max">
        <route edges="B0C0 C0C1 C1C2 C2C3 C3B3" />
    </vehicle>
    <vehicle id="car173" type="car" depart="103.80" departLane="best" departSpeed="max">
        <route edges="right3E3 E3E2 E2E1 E1E0 E0bottom4" />
    </vehicle>
    <vehicle id="car174" type="car" depart="104.40" departLane="best" departSpeed="max">
        <route edges="C1C0 C0B0 B0A0 A0bottom0" />
    </vehicle>
    <vehicle id="car175" type="car" depart="105.00" departLane="best" departSpeed="max">
        <route edges="C3C4 C4D4 D4D3 D3D2 D2D1 D1C1 C1C0" />
    </vehicle>
    <vehicle id="bus7" type="bus_bus" depart="105.00" departLane="best" departSpeed="max">
        <route edges="E0D0 D0C0 C0B0 B0A0 A0A1 A1left1" />
    </vehicle>
    <vehicle id="car176" type="car" depart="105.60" departLane="best" departSpeed="max">
        <route edges="right4E4 E4D4 D4C4 C4B4 B4B3 B3B2 B2B1 B1A1 A1A2" />
    </vehicle>
    <vehicle id="car177" type="car" depart="106.20" departLane="best" departSpeed="max">
        <route edges="E2E3 E3D3 D3D2 D2D1 D1D0" />
    </vehicle>
    <vehicle id="car178" type="car" depart="106.80" departLane="best" departSpeed="max">
        <route edges="C1B1 B1B2 B2B3 B3B4 B4C4 C4D4 D4D3" />
    </vehicle>
    <vehicle id="car179" type="car" depart="107.40" departLane="best" departSpeed="max">
        <route edges="bottom1B0 B0B1 B1B2 B2B3 B3B4 B4A4 A4top0" />
    </vehicle>
    <vehicle id="car180" type="car" depart="108.00" departLane="best" departSpeed="max">
        <route edges="right1E1 E1E0 E0bottom4" />
    </vehicle>
    <vehicle id="truck12" type="truck_truck" depart="108.00" departLane="best" departSpeed="max">
        <route edges="C0D0 D0D1 D1D2 D2D3 D3D4 D4C4 C4B4 B4A4 A4top0" />
    </vehicle>
    <vehicle id="moto12" type="moto_motorcycle" depart="108.00" departLane="best" departSpeed="max">
        <route edges="right0E0 E0D0 D0D1 D1D2 D2D3" />
    </vehicle>
    <vehicle id="car181" type="car" depart="108.60" departLane="best" departSpeed="max">
        <route edges="C0B0 B0B1 B1B2 B2B3 B3B4 B4C4 C4D4 D4E4 E4right4" />
    </vehicle>
    <vehicle id="car182" type="car" depart="109.20" departLane="best" departSpeed="max">
        <route edges="bottom2C0 C0B0 B0A0 A0left0" />
    </vehicle>
    <vehicle id="car183" type="car" depart="109.80" departLane="best" departSpeed="max">
        <route edges="bottom0A0 A0B0 B0C0 C0D0 D0E0 E0E1 E1D1" />
    </vehicle>
    <vehicle id="car184" type="car" depart="110.40" departLane="best" departSpeed="max">
        <route edges="left3A3 A3B3 B3C3 C3D3 D3E3 E3E4 E4top4" />
    </vehicle>
    <vehicle id="car185" type="car" depart="111.00" departLane="best" departSpeed="max">
        <route edges="left0A0 A0B0 B0C0 C0D0 D0E0 E0E1 E1E2 E2E3 E3E4 E4right4" />
    </vehicle>
    <vehicle id="car186" type="car" depart="111.60" departLane="best" departSpeed="max">
        <route edges="top1B4 B4B3 B3B2 B2B1 B1B0 B0C0 C0D0 D0bottom3" />
    </vehicle>
    <vehicle id="car187" type="car" depart="112.20" departLane="best" departSpeed="max">
        <route edges="left4A4 A4B4 B4B3 B3B2 B2C2 C2C3" />
    </vehicle>
    <vehicle id="car188" type="car" depart="112.80" departLane="best" departSpeed="max">
        <route edges="right3E3 E3D3 D3C3 C3C4 C4D4" />
    </vehicle>
    <vehicle id="car189" type="car" depart="113.40" departLane="best" departSpeed="max">
        <route edges="top1B4 B4B3 B3B2 B2B1 B1B0 B0C0 C0D0 D0E0 E0E1" />
    </vehicle>
    <vehicle id="car190" type="car" depart="114.00" departLane="best" departSpeed="max">
        <route edges="bottom1B0 B0B1 B1B2 B2B3 B3B4 B4A4 A4top0" />
    </vehicle>
    <vehicle id="car191" type="car" depart="114.60" departLane="best" departSpeed="max">
        <route edges="right1E1 E1D1 D1D2 D2D3 D3C3 C3C2" />
    </vehicle>
    <vehicle id="car192" type="car" depart="115.20" departLane="best" departSpeed="max">
        <route edges="left1A1 A1A0 A0B0 B0B1" />
    </vehicle>
    <vehicle id="car193" type="car" depart="115.80" departLane="best" departSpeed="max">
        <route edges="C4D4 D4D3 D3D2 D2D1 D1C1 C1B1 B1B0" />
    </vehicle>
    <vehicle id="car194" type="car" depart="116.40" departLane="best" departSpeed="max">
        <route edges="bottom3D0 D0D1 D1D2 D2C2 C2B2 B2A2 A2left2" />
    </vehicle>
    <vehicle id="car195" type="car" depart="117.00" departLane="best" departSpeed="max">
        <route edges="C2D2 D2D3 D3D4 D4C4" />
    </vehicle>
    <vehicle id="truck13" type="truck_truck" depart="117.00" departLane="best" departSpeed="max">
        <route edges="C3C4 C4B4 B4A4 A4A3 A3A2 A2A1 A1A0 A0left0" />
    </vehicle>
    <vehicle id="moto13" type="moto_motorcycle" depart="117.00" departLane="best" departSpeed="max">
        <route edges="top0A4 A4B4 B4C4 C4D4 D4top3" />
    </vehicle>
    <vehicle id="car196" type="car" depart="117.60" departLane="best" departSpeed="max">
        <route edges="left4A4 A4A3 A3A2 A2A1 A1A0 A0left0" />
    </vehicle>
    <vehicle id="car197" type="car" depart="118.20" departLane="best" departSpeed="max">
        <route edges="E2E1 E1D1 D1D2 D2D3 D3D4 D4C4 C4C3" />
    </vehicle>
    <vehicle id="car198" type="car" depart="118.80" departLane="best" departSpeed="max">
        <route edges="E2E3 E3D3 D3C3 C3B3 B3A3 A3A4 A4B4" />
    </vehicle>
    <vehicle id="car199" type="car" depart="119.40" departLane="best" departSpeed="max">
        <route edges="left0A0 A0B0 B0C0 C0C1 C1C2 C2C3 C3C4 C4D4 D4D3" />
    </vehicle>
    <vehicle id="car200" type="car" depart="120.00" departLane="best" departSpeed="max">
        <route edges="right4E4 E4E3 E3E2 E2E1 E1E0 E0bottom4" />
    </vehicle>
    <vehicle id="bus8" type="bus_bus" depart="120.00" departLane="best" departSpeed="max">
        <route edges="bottom2C0 C0B0 B0B1 B1B2 B2C2 C2C1" />
    </vehicle>
    <vehicle id="car201" type="car" depart="120.60" departLane="best" departSpeed="max">
        <route edges="E0E1 E1D1 D1C1 C1B1 B1A1 A1A0 A0B0" />
    </vehicle>
    <vehicle id="car202" type="car" depart="121.20" departLane="best" departSpeed="max">
        <route edges="D3E3 E3E2 E2E1 E1E0 E0bottom4" />
    </vehicle>
    <vehicle id="car203" type="car" depart="121.80" departLane="best" departSpeed="max">
        <route edges="E3D3 D3D2 D2D1 D1D0 D0E0 E0bottom4" />
    </vehicle>
    <vehicle id="car204" type="car" depart="122.40" departLane="best" departSpeed="max">
        <route edges="C2C1 C1B1 B1A1 A1A2 A2A3 A3A4 A4left4" />
    </vehicle>
    <vehicle id="car205" type="car" depart="123.00" departLane="best" departSpeed="max">
        <route edges="E4D4 D4C4 C4B4 B4A4 A4A3 A3A2 A2A1 A1A0 A0bottom0" />
    </vehicle>
    <vehicle id="car206" type="car" depart="123.60" departLane="best" departSpeed="max">
        <route edges="E2D2 D2C2 C2B2 B2A2 A2A3 A3A4" />
    </vehicle>
    <vehicle id="car207" type="car" depart="124.20" departLane="best" departSpeed="max">
        <route edges="bottom0A0 A0A1 A1A2 A2B2" />
    </vehicle>
    <vehicle id="car208" type="car" depart="124.80" departLane="best" departSpeed="max">
        <route edges="left1A1 A1A0 A0bottom0" />
    </vehicle>
    <vehicle id="car209" type="car" depart="125.40" departLane="best" departSpeed="max">
        <route edges="E1E0 E0D0 D0C0 C0C1 C1C2 C2C3 C3C4 C4top2" />
    </vehicle>
    <vehicle id="car210" type="car" depart="126.00" departLane="best" departSpeed="max">
        <route edges="A1B1 B1C1 C1D1 D1E1" />
    </vehicle>
    <vehicle id="truck14" type="truck_truck" depart="126.00" departLane="best" departSpeed="max">
        <route edges="left3A3 A3B3 B3C3 C3D3 D3E3 E3E2 E2E1 E1right1" />
    </vehicle>
    <vehicle id="moto14" type="moto_motorcycle" depart="126.00" departLane="best" departSpeed="max">
        <route edges="right3E3 E3D3 D3D2 D2D1 D1E1" />
    </vehicle>
    <vehicle id="car211" type="car" depart="126.60" departLane="best" departSpeed="max">
        <route edges="B3A3 A3A2 A2A1 A1A0 A0B0 B0C0 C0bottom2" />
    </vehicle>
    <vehicle id="car212" type="car" depart="127.20" departLane="best" departSpeed="max">
        <route edges="right1E1 E1D1 D1C1 C1B1 B1B2 B2B3 B3B4 B4A4" />
    </vehicle>
    <vehicle id="car213" type="car" depart="127.80" departLane="best" departSpeed="max">
        <route edges="C3D3 D3D2 D2C2 C2B2 B2A2 A2A1 A1B1" />
    </vehicle>
    <vehicle id="car214" type="car" depart="128.40" departLane="best" departSpeed="max">
        <route edges="A1A2 A2A3 A3A4 A4B4 B4C4 C4C3" />
    </vehicle>
    <vehicle id="car215" type="car" depart="129.00" departLane="best" departSpeed="max">
        <route edges="top4E4 E4E3 E3E2 E2D2 D2C2 C2B2 B2B3" />
    </vehicle>
    <vehicle id="car216" type="car" depart="129.60" departLane="best" departSpeed="max">
        <route edges="left2A2 A2B2 B2C2 C2D2 D2E2 E2E1 E1E0 E0right0" />
    </vehicle>
    <vehicle id="car217" type="car" depart="130.20" departLane="best" departSpeed="max">
        <route edges="left2A2 A2B2 B2C2 C2D2 D2E2 E2E1 E1E0 E0bottom4" />
    </vehicle>
    <vehicle id="car218" type="car" depart="130.80" departLane="best" departSpeed="max">
        <route edges="top3D4 D4D3 D3C3 C3B3 B3A3 A3left3" />
    </vehicle>
    <vehicle id="car219" type="car" depart="131.40" departLane="best" departSpeed="max">
        <route edges="bottom4E0 E0E1 E1E2 E2E3 E3E4 E4D4 D4C4 C4B4 B4A4 A4left4" />
    </vehicle>
    <vehicle id="car220" type="car" depart="132.00" departLane="best" departSpeed="max">
        <route edges="left4A4 A4B4 B4C4 C4D4 D4E4 E4E3 E3E2 E2E1 E1E0 E0bottom4" />
    </vehicle>
    <vehicle id="car221" type="car" depart="132.60" departLane="best" departSpeed="max">
        <route edges="B4C4 C4D4 D4D3 D3D2 D2D1 D1D0 D0bottom3" />
    </vehicle>
    <vehicle id="car222" type="car" depart="133.20" departLane="best" departSpeed="max">
        <route edges="right0E0 E0D0 D0C0 C0B0 B0B1 B1B2 B2A2 A2A1" />
    </vehicle>
    <vehicle id="car223" type="car" depart="133.80" departLane="best" departSpeed="max">
        <route edges="B1C1 C1C0 C0B0 B0A0 A0bottom0" />
    </vehicle>
    <vehicle id="car224" type="car" depart="134.40" departLane="best" departSpeed="max">
        <route edges="top3D4 D4C4 C4B4 B4top1" />
    </vehicle>
    <vehicle id="car225" type="car" depart="135.00" departLane="best" departSpeed="max">
        <route edges="left4A4 A4B4 B4B3 B3B2 B2B1 B1A1 A1A2" />
    </vehicle>
    <vehicle id="bus9" type="bus_bus" depart="135.00" departLane="best" departSpeed="max">
        <route edges="right1E1 E1D1 D1D0 D0bottom3" />
    </vehicle>
    <vehicle id="truck15" type="truck_truck" depart="135.00" departLane="best" departSpeed="max">
        <route edges="E4D4 D4C4 C4B4 B4A4 A4A3 A3A2 A2A1 A1A0 A0bottom0" />
    </vehicle>
    <vehicle id="moto15" type="moto_motorcycle" depart="135.00" departLane="best" departSpeed="max">
        <route edges="top1B4 B4B3 B3C3 C3D3 D3E3 E3right3" />
    </vehicle>
    <vehicle id="car226" type="car" depart="135.60" departLane="best" departSpeed="max">
        <route edges="left3A3 A3B3 B3C3 C3D3 D3D2 D2D1 D1C1" />
    </vehicle>
    <vehicle id="car227" type="car" depart="136.20" departLane="best" departSpeed="max">
        <route edges="B1B2 B2C2 C2D2 D2E2 E2E1 E1E0 E0right0" />
    </vehicle>
    <vehicle id="car228" type="car" depart="136.80" departLane="best" departSpeed="max">
        <route edges="right4E4 E4D4 D4D3 D3D2 D2D1 D1D0 D0bottom3" />
    </vehicle>
    <vehicle id="car229" type="car" depart="137.40" departLane="best" departSpeed="max">
        <route edges="B2B1 B1C1 C1D1 D1E1 E1E2 E2E3 E3E4 E4top4" />
    </vehicle>
    <vehicle id="car230" type="car" depart="138.00" departLane="best" departSpeed="max">
        <route edges="right2E2 E2D2 D2C2 C2B2 B2B3" />
    </vehicle>
    <vehicle id="car231" type="car" depart="138.60" departLane="best" departSpeed="max">
        <route edges="E3E4 E4D4 D4C4 C4C3 C3B3 B3B4" />
    </vehicle>
    <vehicle id="car232" type="car" depart="139.20" departLane="best" departSpeed="max">
        <route edges="bottom2C0 C0C1 C1C2 C2B2 B2B1" />
    </vehicle>
    <vehicle id="car233" type="car" depart="139.80" departLane="best" departSpeed="max">
        <route edges="right4E4 E4E3 E3E2 E2E1 E1right1" />
    </vehicle>
    <vehicle id="car234" type="car" depart="140.40" departLane="best" departSpeed="max">
        <route edges="B1B2 B2B3 B3B4 B4C4 C4D4 D4E4 E4right4" />
    </vehicle>
    <vehicle id="car235" type="car" depart="141.00" departLane="best" departSpeed="max">
        <route edges="left1A1 A1B1 B1C1 C1D1 D1E1 E1right1" />
    </vehicle>
    <vehicle id="car236" type="car" depart="141.60" departLane="best" departSpeed="max">
        <route edges="left4A4 A4B4 B4C4 C4C3 C3C2 C2C1 C1C0 C0D0" />
    </vehicle>
    <vehicle id="car237" type="car" depart="142.20" departLane="best" departSpeed="max">
        <route edges="right0E0 E0E1 E1E2 E2E3 E3E4 E4right4" />
    </vehicle>
    <vehicle id="car238" type="car" depart="142.80" departLane="best" departSpeed="max">
        <route edges="C4D4 D4E4 E4E3 E3E2 E2E1 E1E0" />
    </vehicle>
    <vehicle id="car239" type="car" depart="143.40" departLane="best" departSpeed="max">
        <route edges="bottom3D0 D0C0 C0C1 C1D1" />
    </vehicle>
    <vehicle id="car240" type="car" depart="144.00" departLane="best" departSpeed="max">
        <route edges="C4D4 D4E4 E4E3 E3E2 E2E1" />
    </vehicle>
    <vehicle id="truck16" type="truck_truck" depart="144.00" departLane="best" departSpeed="max">
        <route edges="left4A4 A4B4 B4C4 C4D4 D4E4 E4E3 E3E2 E2E1 E1E0 E0D0" />
    </vehicle>
    <vehicle id="moto16" type="moto_motorcycle" depart="144.00" departLane="best" departSpeed="max">
        <route edges="D3E3 E3E2 E2E1 E1D1 D1C1" />
    </vehicle>
    <vehicle id="car241" type="car" depart="144.60" departLane="best" departSpeed="max">
        <route edges="right3E3 E3D3 D3C3 C3B3 B3A3 A3A2 A2A1 A1left1" />
    </vehicle>
    <vehicle id="car242" type="car" depart="145.20" departLane="best" departSpeed="max">
        <route edges="bottom0A0 A0B0 B0C0 C0D0 D0bottom3" />
    </vehicle>
    <vehicle id="car243" type="car" depart="145.80" departLane="best" departSpeed="max">
        <route edges="E0E1 E1D1 D1C1 C1B1 B1A1 A1A0 A0bottom0" />
    </vehicle>
    <vehicle id="car244" type="car" depart="146.40" departLane="best" departSpeed="max">
        <route edges="right4E4 E4D4 D4C4 C4B4 B4A4 A4A3 A3left3" />
    </vehicle>
    <vehicle id="car245" type="car" depart="147.00" departLane="best" departSpeed="max">
        <route edges="C2B2 B2B1 B1B0 B0C0 C0D0 D0E0 E0right0" />
    </vehicle>
    <vehicle id="car246" type="car" depart="147.60" departLane="best" departSpeed="max">
        <route edges="D3D2 D2E2 E2right2" />
    </vehicle>
    <vehicle id="car247" type="car" depart="148.20" departLane="best" departSpeed="max">
        <route edges="left4A4 A4A3 A3A2 A2A1 A1A0 A0B0 B0B1" />
    </vehicle>
    <vehicle id="car248" type="car" depart="148.80" departLane="best" departSpeed="max">
        <route edges="A0B0 B0C0 C0D0 D0E0 E0E1 E1E2 E2E3 E3E4 E4right4" />
    </vehicle>
    <vehicle id="car249" type="car" depart="149.40" departLane="best" departSpeed="max">
        <route edges="B0C0 C0D0 D0D1 D1D2 D2D3 D3D4 D4top3" />
    </vehicle>
    <vehicle id="car250" type="car" depart="150.00" departLane="best" departSpeed="max">
        <route edges="bottom1B0 B0C0 C0D0 D0E0 E0bottom4" />
    </vehicle>
    <vehicle id="bus10" type="bus_bus" depart="150.00" departLane="best" departSpeed="max">
        <route edges="bottom2C0 C0C1 C1C2 C2C3 C3C4 C4top2" />
    </vehicle>
    <vehicle id="car251" type="car" depart="150.60" departLane="best" departSpeed="max">
        <route edges="left3A3 A3B3 B3C3 C3D3 D3D2 D2C2" />
    </vehicle>
    <vehicle id="car252" type="car" depart="151.20" departLane="best" departSpeed="max">
        <route edges="bottom1B0 B0C0 C0D0 D0E0 E0right0" />
    </vehicle>
    <vehicle id="car253" type="car" depart="151.80" departLane="best" departSpeed="max">
        <route edges="B1A1 A1A2 A2A3 A3A4 A4left4" />
    </vehicle>
    <vehicle id="car254" type="car" depart="152.40" departLane="best" departSpeed="max">
        <route edges="left3A3 A3B3 B3B2 B2B1 B1B0 B0bottom1" />
    </vehicle>
    <vehicle id="car255" type="car" depart="153.00" departLane="best" departSpeed="max">
        <route edges="bottom4E0 E0E1 E1D1 D1C1 C1C0" />
    </vehicle>
    <vehicle id="truck17" type="truck_truck" depart="153.00" departLane="best" departSpeed="max">
        <route edges="left2A2 A2B2 B2B1 B1C1" />
    </vehicle>
    <vehicle id="moto17" type="moto_motorcycle" depart="153.00" departLane="best" departSpeed="max">
        <route edges="A1A2 A2B2 B2C2 C2C1" />
    </vehicle>
    <vehicle id="car256" type="car" depart="153.60" departLane="best" departSpeed="max">
        <route edges="bottom3D0 D0C0 C0B0" />
    </vehicle>
    <vehicle id="car257" type="car" depart="154.20" departLane="best" departSpeed="max">
        <route edges="right0E0 E0D0 D0C0 C0B0 B0B1 B1C1" />
    </vehicle>
    <vehicle id="car258" type="car" depart="154.80" departLane="best" departSpeed="max">
        <route edges="left4A4 A4B4 B4B3 B3B2 B2B1 B1B0 B0A0" />
    </vehicle>
    <vehicle id="car259" type="car" depart="155.40" departLane="best" departSpeed="max">
        <route edges="C3D3 D3D2 D2C2 C2B2 B2A2 A2A3" />
    </vehicle>
    <vehicle id="car260" type="car" depart="156.00" departLane="best" departSpeed="max">
        <route edges="C1B1 B1A1 A1A2 A2A3" />
    </vehicle>
    <vehicle id="car261" type="car" depart="156.60" departLane="best" departSpeed="max">
        <route edges="C0D0 D0D1 D1D2 D2D3 D3D4 D4C4 C4B4 B4A4 A4left4" />
    </vehicle>
    <vehicle id="car262" type="car" depart="157.20" departLane="best" departSpeed="max">
        <route edges="bottom1B0 B0B1 B1B2 B2B3 B3B4 B4C4 C4D4 D4top3" />
    </vehicle>
    <vehicle id="car263" type="car" depart="157.80" departLane="best" departSpeed="max">
        <route edges="top4E4 E4E3 E3D3 D3C3 C3C4" />
    </vehicle>
    <vehicle id="car264" type="car" depart="158.40" departLane="best" departSpeed="max">
        <route edges="D0D1 D1C1 C1B1 B1A1 A1left1" />
    </vehicle>
    <vehicle id="car265" type="car" depart="159.00" departLane="best" departSpeed="max">
        <route edges="C1B1 B1A1 A1A2 A2A3 A3A4 A4left4" />
    </vehicle>
    <vehicle id="car266" type="car" depart="159.60" departLane="best" departSpeed="max">
        <route edges="C0C1 C1B1 B1A1 A1A0 A0bottom0" />
    </vehicle>
    <vehicle id="car267" type="car" depart="160.20" departLane="best" departSpeed="max">
        <route edges="bottom3D0 D0C0 C0B0 B0B1" />
    </vehicle>
    <vehicle id="car268" type="car" depart="160.80" departLane="best" departSpeed="max">
        <route edges="top4E4 E4D4 D4C4 C4top2" />
    </vehicle>
    <vehicle id="car269" type="car" depart="161.40" departLane="best" departSpeed="max">
        <route edges="left4A4 A4A3 A3A2 A2B2" />
    </vehicle>
    <vehicle id="car270" type="car" depart="162.00" departLane="best" departSpeed="max">
        <route edges="top0A4 A4B4 B4C4 C4C3 C3C2 C2B2" />
    </vehicle>
    <vehicle id="truck18" type="truck_truck" depart="162.00" departLane="best" departSpeed="max">
        <route edges="right3E3 E3D3 D3D2 D2D1 D1D0" />
    </vehicle>
    <vehicle id="moto18" type="moto_motorcycle" depart="162.00" departLane="best" departSpeed="max">
        <route edges="left1A1 A1B1 B1B0 B0bottom1" />
    </vehicle>
    <vehicle id="car271" type="car" depart="162.60" departLane="best" departSpeed="max">
        <route edges="top0A4 A4B4 B4C4 C4top2" />
    </vehicle>
    <vehicle id="car272" type="car" depart="163.20" departLane="best" departSpeed="max">
        <route edges="bottom0A0 A0B0 B0C0 C0bottom2" />
    </vehicle>
    <vehicle id="car273" type="car" depart="163.80" departLane="best" departSpeed="max">
        <route edges="C0D0 D0D1 D1C1 C1B1 B1A1 A1A0 A0left0" />
    </vehicle>
    <vehicle id="car274" type="car" depart="164.40" departLane="best" departSpeed="max">
        <route edges="top2C4 C4C3 C3C2 C2C1 C1C0" />
    </vehicle>
    <vehicle id="car275" type="car" depart="165.00" departLane="best" departSpeed="max">
        <route edges="right3E3 E3D3 D3C3 C3B3 B3B4 B4top1" />
    </vehicle>
    <vehicle id="bus11" type="bus_bus" depart="165.00" departLane="best" departSpeed="max">
        <route edges="E0D0 D0C0 C0B0 B0A0 A0left0" />
    </vehicle>
    <vehicle id="car276" type="car" depart="165.60" departLane="best" departSpeed="max">
        <route edges="B0A0 A0A1 A1B1 B1C1 C1D1 D1D0" />
    </vehicle>
    <vehicle id="car277" type="car" depart="166.20" departLane="best" departSpeed="max">
        <route edges="bottom4E0 E0D0 D0C0 C0B0 B0bottom1" />
    </vehicle>
    <vehicle id="car278" type="car" depart="166.80" departLane="best" departSpeed="max">
        <route edges="top4E4 E4E3 E3E2 E2D2 D2C2 C2B2 B2A2 A2A3" />
    </vehicle>
    <vehicle id="car279" type="car" depart="167.40" departLane="best" departSpeed="max">
        <route edges="right1E1 E1D1 D1D0 D0bottom3" />
    </vehicle>
    <vehicle id="car280" type="car" depart="168.00" departLane="best" departSpeed="max">
        <route edges="right2E2 E2D2 D2C2 C2B2 B2A2 A2A3 A3A4 A4left4" />
    </vehicle>
    <vehicle id="car281" type="car" depart="168.60" departLane="best" departSpeed="max">
        <route edges="top4E4 E4E3 E3E2 E2E1 E1E0 E0D0 D0C0 C0B0 B0bottom1" />
    </vehicle>
    <vehicle id="car282" type="car" depart="169.20" departLane="best" departSpeed="max">
        <route edges="left1A1 A1B1 B1C1 C1D1 D1D0 D0bottom3" />
    </vehicle>
    <vehicle id="car283" type="car" depart="169.80" departLane="best" departSpeed="max">
        <route edges="right0E0 E0E1 E1E2 E2E3 E3E4 E4right4" />
    </vehicle>
    <vehicle id="car284" type="car" depart="170.40" departLane="best" departSpeed="max">
        <route edges="C1D1 D1D2 D2D3 D3C3 C3B3 B3A3 A3A4 A4B4" />
    </vehicle>
    <vehicle id="car285" type="car" depart="171.00" departLane="best" departSpeed="max">
        <route edges="C0B0 B0A0 A0A1 A1A2" />
    </vehicle>
    <vehicle id="truck19" type="truck_truck" depart="171.00" departLane="best" departSpeed="max">
        <route edges="left0A0 A0B0 B0B1 B1B2 B2B3 B3B4 B4C4 C4C3" />
    </vehicle>
    <vehicle id="moto19" type="moto_motorcycle" depart="171.00" departLane="best" departSpeed="max">
        <route edges="B3B2 B2B1 B1B0 B0C0 C0bottom2" />
    </vehicle>
    <vehicle id="car286" type="car" depart="171.60" departLane="best" departSpeed="max">
        <route edges="A0A1 A1B1 B1C1 C1C0 C0bottom2" />
    </vehicle>
    <vehicle id="car287" type="car" depart="172.20" departLane="best" departSpeed="max">
        <route edges="left0A0 A0B0 B0bottom1" />
    </vehicle>
    <vehicle id="car288" type="car" depart="172.80" departLane="best" departSpeed="max">
        <route edges="C2D2 D2D3 D3D4 D4top3" />
    </vehicle>
    <vehicle id="car289" type="car" depart="173.40" departLane="best" departSpeed="max">
        <route edges="left4A4 A4B4 B4C4 C4C3 C3C2 C2C1 C1C0 C0bottom2" />
    </vehicle>
    <vehicle id="car290" type="car" depart="174.00" departLane="best" departSpeed="max">
        <route edges="left3A3 A3B3 B3C3 C3D3 D3E3 E3right3" />
    </vehicle>
    <vehicle id="car291" type="car" depart="174.60" departLane="best" departSpeed="max">
        <route edges="right2E2 E2E1 E1D1 D1C1" />
    </vehicle>
    <vehicle id="car292" type="car" depart="175.20" departLane="best" departSpeed="max">
        <route edges="left2A2 A2B2 B2C2 C2D2 D2E2 E2E3 E3E4 E4D4" />
    </vehicle>
    <vehicle id="car293" type="car" depart="175.80" departLane="best" departSpeed="max">
        <route edges="left2A2 A2B2 B2C2 C2D2 D2E2 E2E3 E3right3" />
    </vehicle>
    <vehicle id="car294" type="car" depart="176.40" departLane="best" departSpeed="max">
        <route edges="right3E3 E3D3 D3C3 C3B3 B3A3 A3A2 A2A1 A1A0" />
    </vehicle>
    <vehicle id="car295" type="car" depart="177.00" departLane="best" departSpeed="max">
        <route edges="B4B3 B3B2 B2B1 B1B0 B0bottom1" />
    </vehicle>
    <vehicle id="car296" type="car" depart="177.60" departLane="best" departSpeed="max">
        <route edges="right0E0 E0D0 D0C0 C0C1 C1C2 C2C3 C3C4 C4top2" />
    </vehicle>
    <vehicle id="car297" type="car" depart="178.20" departLane="best" departSpeed="max">
        <route edges="D0E0 E0E1 E1D1 D1C1 C1B1 B1A1 A1A2 A2B2" />
    </vehicle>
    <vehicle id="car298" type="car" depart="178.80" departLane="best" departSpeed="max">
        <route edges="left3A3 A3B3 B3C3 C3C4 C4D4 D4D3" />
    </vehicle>
    <vehicle id="car299" type="car" depart="179.40" departLane="best" departSpeed="max">
        <route edges="top2C4 C4D4 D4D3 D3D2 D2C2 C2C3" />
    </vehicle>
    <vehicle id="car300" type="car" depart="180.00" departLane="best" departSpeed="max">
        <route edges="bottom1B0 B0A0 A0A1 A1B1" />
    </vehicle>
    <vehicle id="bus12" type="bus_bus" depart="180.00" departLane="best" departSpeed="max">
        <route edges="A4A3 A3B3 B3C3 C3D3 D3D4 D4E4 E4E3" />
    </vehicle>
    <vehicle id="truck20" type="truck_truck" depart="180.00" departLane="best" departSpeed="max">
        <route edges="C2D2 D2D1 D1D0 D0C0 C0bottom2" />
    </vehicle>
    <vehicle id="moto20" type="moto_motorcycle" depart="180.00" departLane="best" departSpeed="max">
        <route edges="B0C0 C0C1 C1C2 C2C3 C3C4 C4B4 B4B3" />
    </vehicle>
    <vehicle id="car301" type="car" depart="180.60" departLane="best" departSpeed="max">
        <route edges="A2B2 B2B1 B1B0 B0C0 C0C1" />
    </vehicle>
    <vehicle id="car302" type="car" depart="181.20" departLane="best" departSpeed="max">
        <route edges="D2D3 D3D4 D4C4 C4B4 B4A4 A4top0" />
    </vehicle>
    <vehicle id="car303" type="car" depart="181.80" departLane="best" departSpeed="max">
        <route edges="B1A1 A1A2 A2A3 A3A4 A4B4 B4C4 C4D4 D4E4 E4right4" />
    </vehicle>
    <vehicle id="car304" type="car" depart="182.40" departLane="best" departSpeed="max">
        <route edges="right4E4 E4D4 D4C4 C4top2" />
    </vehicle>
    <vehicle id="car305" type="car" depart="183.00" departLane="best" departSpeed="max">
        <route edges="left3A3 A3B3 B3B2 B2B1 B1B0 B0A0" />
    </vehicle>
    <vehicle id="car306" type="car" depart="183.60" departLane="best" departSpeed="max">
        <route edges="A2B2 B2C2 C2D2 D2E2 E2E1 E1E0 E0bottom4" />
    </vehicle>
    <vehicle id="car307" type="car" depart="184.20" departLane="best" departSpeed="max">
        <route edges="bottom0A0 A0A1 A1A2 A2B2 B2C2 C2D2 D2D1" />
    </vehicle>
    <vehicle id="car308" type="car" depart="184.80" departLane="best" departSpeed="max">
        <route edges="top1B4 B4B3 B3A3 A3left3" />
    </vehicle>
    <vehicle id="car309" type="car" depart="185.40" departLane="best" departSpeed="max">
        <route edges="left0A0 A0B0 B0C0 C0D0 D0D1 D1D2" />
    </vehicle>
    <vehicle id="car310" type="car" depart="186.00" departLane="best" departSpeed="max">
        <route edges="bottom1B0 B0B1 B1A1 A1left1" />
    </vehicle>
    <vehicle id="car311" type="car" depart="186.60" departLane="best" departSpeed="max">
        <route edges="D3D4 D4C4 C4B4 B4B3 B3B2 B2B1 B1C1" />
    </vehicle>
    <vehicle id="car312" type="car" depart="187.20" departLane="best" departSpeed="max">
        <route edges="left3A3 A3B3 B3C3 C3D3 D3D2 D2E2 E2E3" />
    </vehicle>
    <vehicle id="car313" type="car" depart="187.80" departLane="best" departSpeed="max">
        <route edges="D2E2 E2E3 E3E4 E4D4 D4C4" />
    </vehicle>
    <vehicle id="car314" type="car" depart="188.40" departLane="best" departSpeed="max">
        <route edges="D0E0 E0E1 E1E2 E2E3 E3E4 E4right4" />
    </vehicle>
    <vehicle id="car315" type="car" depart="189.00" departLane="best" departSpeed="max">
        <route edges="right3E3 E3D3 D3C3 C3C4 C4top2" />
    </vehicle>
    <vehicle id="truck21" type="truck_truck" depart="189.00" departLane="best" departSpeed="max">
        <route edges="D3D4 D4E4 E4E3 E3E2 E2E1 E1right1" />
    </vehicle>
    <vehicle id="moto21" type="moto_motorcycle" depart="189.00" departLane="best" departSpeed="max">
        <route edges="top0A4 A4A3 A3A2 A2A1 A1A0 A0B0 B0C0 C0D0 D0bottom3" />
    </vehicle>
    <vehicle id="car316" type="car" depart="189.60" departLane="best" departSpeed="max">
        <route edges="bottom0A0 A0B0 B0B1 B1A1" />
    </vehicle>
    <vehicle id="car317" type="car" depart="190.20" departLane="best" departSpeed="max">
        <route edges="D2D3 D3D4 D4E4 E4right4" />
    </vehicle>
    <vehicle id="car318" type="car" depart="190.80" departLane="best" departSpeed="max">
        <route edges="E2D2 D2C2 C2C3 C3B3" />
    </vehicle>
    <vehicle id="car319" type="car" depart="191.40" departLane="best" departSpeed="max">
        <route edges="top4E4 E4E3 E3E2 E2D2 D2D3" />
    </vehicle>
    <vehicle id="car320" type="car" depart="192.00" departLane="best" departSpeed="max">
        <route edges="bottom3D0 D0D1 D1D2 D2D3 D3D4 D4C4 C4B4 B4top1" />
    </vehicle>
    <vehicle id="car321" type="car" depart="192.60" departLane="best" departSpeed="max">
        <route edges="C0D0 D0D1 D1D2 D2D3 D3C3 C3B3 B3B2" />
    </vehicle>
    <vehicle id="car322" type="car" depart="193.20" departLane="best" departSpeed="max">
        <route edges="right1E1 E1D1 D1C1" />
    </vehicle>
    <vehicle id="car323" type="car" depart="193.80" departLane="best" departSpeed="max">
        <route edges="right1E1 E1D1 D1C1 C1B1 B1B2 B2B3 B3B4 B4A4 A4A3" />
    </vehicle>
    <vehicle id="car324" type="car" depart="194.40" departLane="best" departSpeed="max">
        <route edges="bottom3D0 D0D1 D1D2 D2D3 D3E3 E3right3" />
    </vehicle>
    <vehicle id="car325" type="car" depart="195.00" departLane="best" departSpeed="max">
        <route edges="B2B1 B1C1 C1D1 D1E1 E1E2 E2E3 E3E4 E4top4" />
    </vehicle>
    <vehicle id="bus13" type="bus_bus" depart="195.00" departLane="best" departSpeed="max">
        <route edges="right4E4 E4D4 D4C4 C4B4 B4B3 B3B2 B2B1 B1B0 B0bottom1" />
    </vehicle>
    <vehicle id="car326" type="car" depart="195.60" departLane="best" departSpeed="max">
        <route edges="left0A0 A0A1 A1A2 A2A3 A3A4 A4top0" />
    </vehicle>
    <vehicle id="car327" type="car" depart="196.20" departLane="best" departSpeed="max">
        <route edges="bottom3D0 D0D1 D1C1 C1B1 B1A1 A1left1" />
    </vehicle>
    <vehicle id="car328" type="car" depart="196.80" departLane="best" departSpeed="max">
        <route edges="top4E4 E4E3 E3right3" />
    </vehicle>
    <vehicle id="car329" type="car" depart="197.40" departLane="best" departSpeed="max">
        <route edges="bottom0A0 A0A1 A1A2 A2A3" />
    </vehicle>
    <vehicle id="car330" type="car" depart="198.00" departLane="best" departSpeed="max">
        <route edges="right3E3 E3D3 D3C3 C3C2 C2C1" />
    </vehicle>
    <vehicle id="truck22" type="truck_truck" depart="198.00" departLane="best" departSpeed="max">
        <route edges="right4E4 E4D4 D4C4 C4B4 B4A4 A4A3 A3A2 A2A1 A1A0 A0left0" />
    </vehicle>
    <vehicle id="moto22" type="moto_motorcycle" depart="198.00" departLane="best" departSpeed="max">
        <route edges="A2A1 A1B1 B1C1 C1D1 D1E1 E1E2 E2E3" />
    </vehicle>
    <vehicle id="car331" type="car" depart="198.60" departLane="best" departSpeed="max">
        <route edges="left4A4 A4B4 B4C4 C4C3 C3C2 C2D2" />
    </vehicle>
    <vehicle id="car332" type="car" depart="199.20" departLane="best" departSpeed="max">
        <route edges="D0C0 C0C1 C1D1 D1E1 E1right1" />
    </vehicle>
    <vehicle id="car333" type="car" depart="199.80" departLane="best" departSpeed="max">
        <route edges="top4E4 E4D4 D4C4 C4B4 B4A4 A4top0" />
    </vehicle>
    <vehicle id="car334" type="car" depart="200.40" departLane="best" departSpeed="max">
        <route edges="bottom3D0 D0D1 D1D2 D2D3 D3D4 D4C4 C4B4 B4B3" />
    </vehicle>
    <vehicle id="car335" type="car" depart="201.00" departLane="best" departSpeed="max">
        <route edges="top2C4 C4C3 C3C2 C2D2" />
    </vehicle>
    <vehicle id="car336" type="car" depart="201.60" departLane="best" departSpeed="max">
        <route edges="top0A4 A4A3 A3A2 A2B2 B2C2 C2D2 D2E2 E2right2" />
    </vehicle>
    <vehicle id="car337" type="car" depart="202.20" departLane="best" departSpeed="max">
        <route edges="D0C0 C0C1 C1D1 D1E1 E1E0 E0right0" />
    </vehicle>
    <vehicle id="car338" type="car" depart="202.80" departLane="best" departSpeed="max">
        <route edges="E2E3 E3E4 E4D4" />
    </vehicle>
    <vehicle id="car339" type="car" depart="203.40" departLane="best" departSpeed="max">
        <route edges="bottom2C0 C0C1 C1D1 D1E1 E1right1" />
    </vehicle>
    <vehicle id="car340" type="car" depart="204.00" departLane="best" departSpeed="max">
        <route edges="D0D1 D1C1 C1B1 B1B0 B0bottom1" />
    </vehicle>
    <vehicle id="car341" type="car" depart="204.60" departLane="best" departSpeed="max">
        <route edges="left0A0 A0B0 B0C0 C0D0 D0E0 E0E1 E1E2 E2E3 E3E4 E4top4" />
    </vehicle>
    <vehicle id="car342" type="car" depart="205.20" departLane="best" departSpeed="max">
        <route edges="bottom1B0 B0B1 B1B2 B2A2 A2left2" />
    </vehicle>
    <vehicle id="car343" type="car" depart="205.80" departLane="best" departSpeed="max">
        <route edges="bottom3D0 D0D1 D1D2 D2C2 C2B2 B2B3" />
    </vehicle>
    <vehicle id="car344" type="car" depart="206.40" departLane="best" departSpeed="max">
        <route edges="bottom3D0 D0D1 D1D2 D2D3 D3D4 D4C4 C4C3" />
    </vehicle>
    <vehicle id="car345" type="car" depart="207.00" departLane="best" departSpeed="max">
        <route edges="C0D0 D0D1 D1D2 D2D3 D3C3 C3C4 C4D4 D4D3" />
    </vehicle>
    <vehicle id="truck23" type="truck_truck" depart="207.00" departLane="best" departSpeed="max">
        <route edges="B4A4 A4left4" />
    </vehicle>
    <vehicle id="moto23" type="moto_motorcycle" depart="207.00" departLane="best" departSpeed="max">
        <route edges="left2A2 A2A3 A3B3 B3C3 C3C2" />
    </vehicle>
    <vehicle id="car346" type="car" depart="207.60" departLane="best" departSpeed="max">
        <route edges="bottom4E0 E0E1 E1E2 E2E3 E3E4 E4D4 D4C4 C4B4 B4A4 A4left4" />
    </vehicle>
    <vehicle id="car347" type="car" depart="208.20" departLane="best" departSpeed="max">
        <route edges="right1E1 E1D1 D1C1 C1B1 B1A1 A1A0 A0left0" />
    </vehicle>
    <vehicle id="car348" type="car" depart="208.80" departLane="best" departSpeed="max">
        <route edges="right0E0 E0D0 D0D1 D1D2 D2D3 D3D4 D4E4" />
    </vehicle>
    <vehicle id="car349" type="car" depart="209.40" departLane="best" departSpeed="max">
        <route edges="right3E3 E3D3 D3C3 C3C4 C4B4 B4B3" />
    </vehicle>
    <vehicle id="car350" type="car" depart="210.00" departLane="best" departSpeed="max">
        <route edges="left2A2 A2B2 B2C2 C2D2 D2E2 E2E1 E1right1" />
    </vehicle>
    <vehicle id="bus14" type="bus_bus" depart="210.00" departLane="best" departSpeed="max">
        <route edges="top0A4 A4A3 A3B3 B3C3 C3C4" />
    </vehicle>
    <vehicle id="car351" type="car" depart="210.60" departLane="best" departSpeed="max">
        <route edges="top4E4 E4E3 E3E2 E2D2 D2C2 C2C1" />
    </vehicle>
    <vehicle id="car352" type="car" depart="211.20" departLane="best" departSpeed="max">
        <route edges="A2A3 A3B3 B3B2 B2C2 C2C3" />
    </vehicle>
    <vehicle id="car353" type="car" depart="211.80" departLane="best" departSpeed="max">
        <route edges="left0A0 A0B0 B0C0 C0D0 D0E0 E0E1 E1E2 E2right2" />
    </vehicle>
    <vehicle id="car354" type="car" depart="212.40" departLane="best" departSpeed="max">
        <route edges="top0A4 A4A3 A3A2 A2A1 A1A0 A0B0 B0C0 C0bottom2" />
    </vehicle>
    <vehicle id="car355" type="car" depart="213.00" departLane="best" departSpeed="max">
        <route edges="right0E0 E0D0 D0C0 C0B0 B0B1 B1B2 B2B3 B3B4 B4top1" />
    </vehicle>
    <vehicle id="car356" type="car" depart="213.60" departLane="best" departSpeed="max">
        <route edges="bottom0A0 A0A1 A1A2 A2A3 A3A4 A4B4 B4C4 C4D4 D4E4 E4right4" />
    </vehicle>
    <vehicle id="car357" type="car" depart="214.20" departLane="best" departSpeed="max">
        <route edges="left2A2 A2B2 B2C2 C2D2 D2E2 E2E1" />
    </vehicle>
    <vehicle id="car358" type="car" depart="214.80" departLane="best" departSpeed="max">
        <route edges="E0E1 E1D1 D1C1 C1B1 B1A1" />
    </vehicle>
    <vehicle id="car359" type="car" depart="215.40" departLane="best" departSpeed="max">
        <route edges="left4A4 A4B4 B4C4 C4D4 D4E4 E4E3 E3E2 E2E1 E1E0 E0bottom4" />
    </vehicle>
    <vehicle id="car360" type="car" depart="216.00" departLane="best" departSpeed="max">
        <route edges="top0A4 A4A3 A3A2 A2A1 A1A0 A0bottom0" />
    </vehicle>
    <vehicle id="truck24" type="truck_truck" depart="216.00" departLane="best" departSpeed="max">
        <route edges="A1A0 A0B0 B0C0 C0D0 D0E0 E0bottom4" />
    </vehicle>
    <vehicle id="moto24" type="moto_motorcycle" depart="216.00" departLane="best" departSpeed="max">
        <route edges="D0E0 E0E1 E1D1 D1C1 C1B1 B1B0 B0bottom1" />
    </vehicle>
    <vehicle id="car361" type="car" depart="216.60" departLane="best" departSpeed="max">
        <route edges="A4B4 B4C4 C4D4 D4D3 D3D2 D2D1 D1D0" />
    </vehicle>
    <vehicle id="car362" type="car" depart="217.20" departLane="best" departSpeed="max">
        <route edges="top2C4 C4D4 D4E4 E4top4" />
    </vehicle>
    <vehicle id="car363" type="car" depart="217.80" departLane="best" departSpeed="max">
        <route edges="right0E0 E0D0 D0D1 D1C1 C1C0 C0D0" />
    </vehicle>
    <vehicle id="car364" type="car" depart="218.40" departLane="best" departSpeed="max">
        <route edges="B1B0 B0C0 C0D0 D0D1 D1D2" />
    </vehicle>
    <vehicle id="car365" type="car" depart="219.00" departLane="best" departSpeed="max">
        <route edges="top0A4 A4A3 A3A2 A2A1 A1A0 A0B0 B0C0 C0bottom2" />
    </vehicle>
    <vehicle id="car366" type="car" depart="219.60" departLane="best" departSpeed="max">
        <route edges="left3A3 A3B3 B3C3 C3D3 D3E3 E3E4" />
    </vehicle>
    <vehicle id="car367" type="car" depart="220.20" departLane="best" departSpeed="max">
        <route edges="A3A2 A2A1 A1A0 A0B0 B0C0 C0D0 D0E0 E0right0" />
    </vehicle>
    <vehicle id="car368" type="car" depart="220.80" departLane="best" departSpeed="max">
        <route edges="D1C1 C1B1 B1B2 B2B3 B3C3" />
    </vehicle>
    <vehicle id="car369" type="car" depart="221.40" departLane="best" departSpeed="max">
        <route edges="B3B4 B4C4 C4C3 C3D3" />
    </vehicle>
    <vehicle id="car370" type="car" depart="222.00" departLane="best" departSpeed="max">
        <route edges="B4C4 C4C3 C3C2 C2B2 B2A2 A2A1 A1B1" />
    </vehicle>
    <vehicle id="car371" type="car" depart="222.60" departLane="best" departSpeed="max">
        <route edges="top0A4 A4A3 A3A2 A2A1 A1A0 A0B0 B0C0 C0D0 D0bottom3" />
    </vehicle>
    <vehicle id="car372" type="car" depart="223.20" departLane="best" departSpeed="max">
        <route edges="C3C2 C2D2 D2E2 E2E3 E3right3" />
    </vehicle>
    <vehicle id="car373" type="car" depart="223.80" departLane="best" departSpeed="max">
        <route edges="B3B2 B2B1 B1B0 B0C0 C0bottom2" />
    </vehicle>
    <vehicle id="car374" type="car" depart="224.40" departLane="best" departSpeed="max">
        <route edges="C3D3 D3D4 D4C4 C4B4 B4A4 A4top0" />
    </vehicle>
    <vehicle id="car375" type="car" depart="225.00" departLane="best" departSpeed="max">
        <route edges="A0B0 B0C0 C0D0 D0E0 E0E1 E1D1" />
    </vehicle>
    <vehicle id="bus15" type="bus_bus" depart="225.00" departLane="best" departSpeed="max">
        <route edges="B1B2 B2C2 C2D2 D2E2 E2E3" />
    </vehicle>
    <vehicle id="truck25" type="truck_truck" depart="225.00" departLane="best" departSpeed="max">
        <route edges="left2A2 A2A3 A3A4 A4B4 B4C4 C4C3" />
    </vehicle>
    <vehicle id="moto25" type="moto_motorcycle" depart="225.00" departLane="best" departSpeed="max">
        <route edges="A3A2 A2B2 B2C2 C2D2 D2E2 E2E3 E3E4 E4right4" />
    </vehicle>
    <vehicle id="car376" type="car" depart="225.60" departLane="best" departSpeed="max">
        <route edges="top1B4 B4C4 C4D4 D4D3 D3D2" />
    </vehicle>
    <vehicle id="car377" type="car" depart="226.20" departLane="best" departSpeed="max">
        <route edges="B4A4 A4A3 A3A2 A2A1 A1A0 A0B0 B0C0 C0bottom2" />
    </vehicle>
    <vehicle id="car378" type="car" depart="226.80" departLane="best" departSpeed="max">
        <route edges="D3D4 D4E4 E4E3 E3E2 E2E1 E1E0 E0D0 D0D1" />
    </vehicle>
    <vehicle id="car379" type="car" depart="227.40" departLane="best" departSpeed="max">
        <route edges="left2A2 A2B2 B2C2 C2C1 C1C0 C0B0" />
    </vehicle>
    <vehicle id="car380" type="car" depart="228.00" departLane="best" departSpeed="max">
        <route edges="C1C0 C0B0 B0A0 A0A1 A1A2 A2A3 A3A4 A4B4 B4B3" />
    </vehicle>
    <vehicle id="car381" type="car" depart="228.60" departLane="best" departSpeed="max">
        <route edges="bottom1B0 B0B1 B1B2 B2B3 B3B4 B4A4 A4left4" />
    </vehicle>
    <vehicle id="car382" type="car" depart="229.20" departLane="best" departSpeed="max">
        <route edges="bottom4E0 E0E1 E1E2 E2E3 E3E4 E4D4 D4C4 C4top2" />
    </vehicle>
    <vehicle id="car383" type="car" depart="229.80" departLane="best" departSpeed="max">
        <route edges="top4E4 E4E3 E3E2 E2E1 E1E0 E0D0 D0C0 C0B0 B0bottom1" />
    </vehicle>
    <vehicle id="car384" type="car" depart="230.40" departLane="best" departSpeed="max">
        <route edges="top4E4 E4E3 E3E2 E2D2 D2D3" />
    </vehicle>
    <vehicle id="car385" type="car" depart="231.00" departLane="best" departSpeed="max">
        <route edges="D0C0 C0C1 C1C2 C2C3 C3C4 C4top2" />
    </vehicle>
    <vehicle id="car386" type="car" depart="231.60" departLane="best" departSpeed="max">
        <route edges="left3A3 A3B3 B3C3 C3D3 D3E3 E3E2 E2E1 E1E0 E0bottom4" />
    </vehicle>
    <vehicle id="car387" type="car" depart="232.20" departLane="best" departSpeed="max">
        <route edges="A3A2 A2A1 A1A0 A0B0 B0C0 C0D0 D0bottom3" />
    </vehicle>
    <vehicle id="car388" type="car" depart="232.80" departLane="best" departSpeed="max">
        <route edges="bottom1B0 B0B1 B1B2 B2B3 B3C3 C3D3 D3E3 E3E4" />
    </vehicle>
    <vehicle id="car389" type="car" depart="233.40" departLane="best" departSpeed="max">
        <route edges="D0E0 E0right0" />
    </vehicle>
    <vehicle id="car390" type="car" depart="234.00" departLane="best" departSpeed="max">
        <route edges="left0A0 A0A1 A1A2 A2B2 B2C2" />
    </vehicle>
    <vehicle id="truck26" type="truck_truck" depart="234.00" departLane="best" departSpeed="max">
        <route edges="top4E4 E4E3 E3D3 D3C3 C3B3 B3A3" />
    </vehicle>
    <vehicle id="moto26" type="moto_motorcycle" depart="234.00" departLane="best" departSpeed="max">
        <route edges="bottom4E0 E0E1 E1E2 E2E3 E3D3 D3C3 C3B3 B3B2" />
    </vehicle>
    <vehicle id="car391" type="car" depart="234.60" departLane="best" departSpeed="max">
        <route edges="left1A1 A1B1 B1C1 C1D1 D1D0 D0bottom3" />
    </vehicle>
    <vehicle id="car392" type="car" depart="235.20" departLane="best" departSpeed="max">
        <route edges="left3A3 A3B3 B3C3 C3D3 D3D4 D4top3" />
    </vehicle>
    <vehicle id="car393" type="car" depart="235.80" departLane="best" departSpeed="max">
        <route edges="left2A2 A2B2 B2C2 C2D2 D2E2 E2E1 E1right1" />
    </vehicle>
    <vehicle id="car394" type="car" depart="236.40" departLane="best" departSpeed="max">
        <route edges="left1A1 A1B1 B1C1 C1D1 D1E1 E1E2 E2E3 E3E4" />
    </vehicle>
    <vehicle id="car395" type="car" depart="237.00" departLane="best" departSpeed="max">
        <route edges="left2A2 A2B2 B2B1 B1B0 B0bottom1" />
    </vehicle>
    <vehicle id="car396" type="car" depart="237.60" departLane="best" departSpeed="max">
        <route edges="E4E3 E3E2 E2E1 E1E0 E0D0 D0C0" />
    </vehicle>
    <vehicle id="car397" type="car" depart="238.20" departLane="best" departSpeed="max">
        <route edges="right0E0 E0D0 D0C0 C0B0 B0A0 A0A1 A1left1" />
    </vehicle>
    <vehicle id="car398" type="car" depart="238.80" departLane="best" departSpeed="max">
        <route edges="D1D0 D0E0 E0bottom4" />
    </vehicle>
    <vehicle id="car399" type="car" depart="239.40" departLane="best" departSpeed="max">
        <route edges="C0B0 B0A0 A0A1 A1A2 A2left2" />
    </vehicle>
    <vehicle id="car400" type="car" depart="240.00" departLane="best" departSpeed="max">
        <route edges="bottom3D0 D0D1 D1D2 D2D3 D3D4 D4E4 E4right4" />
    </vehicle>
    <vehicle id="bus16" type="bus_bus" depart="240.00" departLane="best" departSpeed="max">
        <route edges="left0A0 A0B0 B0C0 C0D0 D0E0 E0E1 E1E2 E2E3 E3right3" />
    </vehicle>
    <vehicle id="car401" type="car" depart="240.60" departLane="best" departSpeed="max">
        <route edges="bottom3D0 D0D1 D1D2 D2D3 D3E3 E3right3" />
    </vehicle>
    <vehicle id="car402" type="car" depart="241.20" departLane="best" departSpeed="max">
        <route edges="right3E3 E3D3 D3C3 C3B3 B3A3 A3A4 A4top0" />
    </vehicle>
    <vehicle id="car403" type="car" depart="241.80" departLane="best" departSpeed="max">
        <route edges="right3E3 E3E2 E2E1 E1D1 D1C1 C1C2" />
    </vehicle>
    <vehicle id="car404" type="car" depart="242.40" departLane="best" departSpeed="max">
        <route edges="right3E3 E3E2 E2E1 E1E0 E0bottom4" />
    </vehicle>
    <vehicle id="car405" type="car" depart="243.00" departLane="best" departSpeed="max">
        <route edges="D3C3 C3B3 B3A3 A3A2 A2A1" />
    </vehicle>
    <vehicle id="truck27" type="truck_truck" depart="243.00" departLane="best" departSpeed="max">
        <route edges="C1C0 C0B0 B0B1 B1B2 B2A2 A2A1" />
    </vehicle>
    <vehicle id="moto27" type="moto_motorcycle" depart="243.00" departLane="best" departSpeed="max">
        <route edges="D2E2 E2E3 E3E4 E4right4" />
    </vehicle>
    <vehicle id="car406" type="car" depart="243.60" departLane="best" departSpeed="max">
        <route edges="top3D4 D4D3 D3D2 D2C2 C2B2 B2A2 A2left2" />
    </vehicle>
    <vehicle id="car407" type="car" depart="244.20" departLane="best" departSpeed="max">
        <route edges="top3D4 D4D3 D3D2 D2E2 E2E3" />
    </vehicle>
    <vehicle id="car408" type="car" depart="244.80" departLane="best" departSpeed="max">
        <route edges="right0E0 E0E1 E1E2 E2E3 E3E4 E4top4" />
    </vehicle>
    <vehicle id="car409" type="car" depart="245.40" departLane="best" departSpeed="max">
        <route edges="top3D4 D4D3 D3D2 D2E2 E2E1 E1D1" />
    </vehicle>
    <vehicle id="car410" type="car" depart="246.00" departLane="best" departSpeed="max">
        <route edges="D4D3 D3D2 D2D1 D1D0 D0E0 E0right0" />
    </vehicle>
    <vehicle id="car411" type="car" depart="246.60" departLane="best" departSpeed="max">
        <route edges="A1A0 A0B0 B0C0 C0C1 C1C2 C2C3 C3C4 C4B4" />
    </vehicle>
    <vehicle id="car412" type="car" depart="247.20" departLane="best" departSpeed="max">
        <route edges="bottom0A0 A0A1 A1A2 A2A3 A3B3 B3C3 C3D3 D3D2" />
    </vehicle>
    <vehicle id="car413" type="car" depart="247.80" departLane="best" departSpeed="max">
        <route edges="left3A3 A3B3 B3C3 C3C2 C2C1 C1C0 C0D0 D0D1" />
    </vehicle>
    <vehicle id="car414" type="car" depart="248.40" departLane="best" departSpeed="max">
        <route edges="B1C1 C1C2 C2C3 C3C4 C4B4 B4A4 A4left4" />
    </vehicle>
    <vehicle id="car415" type="car" depart="249.00" departLane="best" departSpeed="max">
        <route edges="A1B1 B1C1 C1D1 D1E1 E1E2 E2right2" />
    </vehicle>
    <vehicle id="car416" type="car" depart="249.60" departLane="best" departSpeed="max">
        <route edges="bottom4E0 E0E1 E1E2 E2E3 E3right3" />
    </vehicle>
    <vehicle id="car417" type="car" depart="250.20" departLane="best" departSpeed="max">
        <route edges="C2C1 C1C0 C0B0 B0A0 A0left0" />
    </vehicle>
    <vehicle id="car418" type="car" depart="250.80" departLane="best" departSpeed="max">
        <route edges="D1D2 D2D3 D3D4 D4C4 C4B4 B4top1" />
    </vehicle>
    <vehicle id="car419" type="car" depart="251.40" departLane="best" departSpeed="max">
        <route edges="B3B2 B2C2 C2D2 D2E2 E2E3 E3E4 E4right4" />
    </vehicle>
    <vehicle id="car420" type="car" depart="252.00" departLane="best" departSpeed="max">
        <route edges="D1D2 D2C2 C2B2" />
    </vehicle>
    <vehicle id="truck28" type="truck_truck" depart="252.00" departLane="best" departSpeed="max">
        <route edges="D3D2 D2D1 D1E1 E1right1" />
    </vehicle>
    <vehicle id="moto28" type="moto_motorcycle" depart="252.00" departLane="best" departSpeed="max">
        <route edges="left2A2 A2A3 A3B3 B3C3 C3C2" />
    </vehicle>
    <vehicle id="car421" type="car" depart="252.60" departLane="best" departSpeed="max">
        <route edges="B1B0 B0C0 C0D0 D0E0 E0E1 E1E2 E2right2" />
    </vehicle>
    <vehicle id="car422" type="car" depart="253.20" departLane="best" departSpeed="max">
        <route edges="B3A3 A3A2 A2A1 A1A0 A0B0 B0C0 C0bottom2" />
    </vehicle>
    <vehicle id="car423" type="car" depart="253.80" departLane="best" departSpeed="max">
        <route edges="left3A3 A3B3 B3C3 C3D3 D3D2 D2D1 D1D0 D0E0 E0E1" />
    </vehicle>
    <vehicle id="car424" type="car" depart="254.40" departLane="best" departSpeed="max">
        <route edges="top3D4 D4C4 C4B4 B4top1" />
    </vehicle>
    <vehicle id="car425" type="car" depart="255.00" departLane="best" departSpeed="max">
        <route edges="right0E0 E0D0 D0C0 C0B0 B0A0 A0A1 A1A2 A2left2" />
    </vehicle>
    <vehicle id="bus17" type="bus_bus" depart="255.00" departLane="best" departSpeed="max">
        <route edges="left3A3 A3A2 A2A1 A1left1" />
    </vehicle>
    <vehicle id="car426" type="car" depart="255.60" departLane="best" departSpeed="max">
        <route edges="E2E3 E3D3 D3C3 C3B3 B3A3 A3A2 A2A1 A1left1" />
    </vehicle>
    <vehicle id="car427" type="car" depart="256.20" departLane="best" departSpeed="max">
        <route edges="bottom1B0 B0B1 B1B2 B2B3 B3B4 B4top1" />
    </vehicle>
    <vehicle id="car428" type="car" depart="256.80" departLane="best" departSpeed="max">
        <route edges="top3D4 D4D3 D3D2 D2D1 D1D0 D0C0 C0B0 B0A0 A0bottom0" />
    </vehicle>
    <vehicle id="car429" type="car" depart="257.40" departLane="best" departSpeed="max">
        <route edges="D4E4 E4E3 E3E2 E2E1 E1E0 E0D0 D0C0 C0bottom2" />
    </vehicle>
    <vehicle id="car430" type="car" depart="258.00" departLane="best" departSpeed="max">
        <route edges="top3D4 D4D3 D3D2 D2E2 E2E1" />
    </vehicle>
    <vehicle id="car431" type="car" depart="258.60" departLane="best" departSpeed="max">
        <route edges="B1B0 B0C0 C0D0 D0D1 D1D2 D2D3 D3E3" />
    </vehicle>
    <vehicle id="car432" type="car" depart="259.20" departLane="best" departSpeed="max">
        <route edges="bottom3D0 D0D1 D1D2 D2D3 D3D4 D4E4 E4top4" />
    </vehicle>
    <vehicle id="car433" type="car" depart="259.80" departLane="best" departSpeed="max">
        <route edges="D4C4 C4B4 B4top1" />
    </vehicle>
    <vehicle id="car434" type="car" depart="260.40" departLane="best" departSpeed="max">
        <route edges="C1B1 B1A1 A1A2 A2A3" />
    </vehicle>
    <vehicle id="car435" type="car" depart="261.00" departLane="best" departSpeed="max">
        <route edges="right4E4 E4D4 D4C4 C4C3 C3C2 C2C1 C1C0 C0bottom2" />
    </vehicle>
    <vehicle id="truck29" type="truck_truck" depart="261.00" departLane="best" departSpeed="max">
        <route edges="E3E4 E4D4 D4C4 C4B4 B4A4 A4A3 A3A2 A2A1 A1A0 A0left0" />
    </vehicle>
    <vehicle id="moto29" type="moto_motorcycle" depart="261.00" departLane="best" departSpeed="max">
        <route edges="left2A2 A2A3 A3B3 B3C3 C3C2 C2B2" />
    </vehicle>
    <vehicle id="car436" type="car" depart="261.60" departLane="best" departSpeed="max">
        <route edges="left2A2 A2B2 B2C2 C2D2 D2D1 D1E1" />
    </vehicle>
    <vehicle id="car437" type="car" depart="262.20" departLane="best" departSpeed="max">
        <route edges="right2E2 E2D2 D2C2 C2B2 B2A2 A2A3 A3A4 A4top0" />
    </vehicle>
    <vehicle id="car438" type="car" depart="262.80" departLane="best" departSpeed="max">
        <route edges="B2B3 B3B4 B4C4 C4top2" />
    </vehicle>
    <vehicle id="car439" type="car" depart="263.40" departLane="best" departSpeed="max">
        <route edges="A4B4 B4C4 C4D4 D4E4 E4E3 E3E2 E2E1 E1E0 E0bottom4" />
    </vehicle>
    <vehicle id="car440" type="car" depart="264.00" departLane="best" departSpeed="max">
        <route edges="C1D1 D1D2 D2D3 D3D4 D4C4 C4B4 B4A4 A4left4" />
    </vehicle>
    <vehicle id="car441" type="car" depart="264.60" departLane="best" departSpeed="max">
        <route edges="top0A4 A4A3 A3A2 A2A1 A1B1 B1C1" />
    </vehicle>
    <vehicle id="car442" type="car" depart="265.20" departLane="best" departSpeed="max">
        <route edges="B3B4 B4C4 C4D4 D4D3 D3E3 E3E4" />
    </vehicle>
    <vehicle id="car443" type="car" depart="265.80" departLane="best" departSpeed="max">
        <route edges="A0A1 A1A2 A2B2 B2C2 C2D2 D2E2 E2E3" />
    </vehicle>
    <vehicle id="car444" type="car" depart="266.40" departLane="best" departSpeed="max">
        <route edges="B3B4 B4A4 A4A3 A3A2 A2left2" />
    </vehicle>
    <vehicle id="car445" type="car" depart="267.00" departLane="best" departSpeed="max">
        <route edges="C3D3 D3D2 D2C2 C2B2 B2A2 A2A3 A3left3" />
    </vehicle>
    <vehicle id="car446" type="car" depart="267.60" departLane="best" departSpeed="max">
        <route edges="left2A2 A2A1 A1A0 A0bottom0" />
    </vehicle>
    <vehicle id="car447" type="car" depart="268.20" departLane="best" departSpeed="max">
        <route edges="A1A0 A0B0 B0C0 C0D0 D0E0 E0right0" />
    </vehicle>
    <vehicle id="car448" type="car" depart="268.80" departLane="best" departSpeed="max">
        <route edges="C0B0 B0A0 A0left0" />
    </vehicle>
    <vehicle id="car449" type="car" depart="269.40" departLane="best" departSpeed="max">
        <route edges="right0E0 E0D0 D0C0 C0C1 C1C2 C2C3 C3C4" />
    </vehicle>
    <vehicle id="car450" type="car" depart="270.00" departLane="best" departSpeed="max">
        <route edges="right0E0 E0D0 D0D1 D1C1 C1C0" />
    </vehicle>
    <vehicle id="bus18" type="bus_bus" depart="270.00" departLane="best" departSpeed="max">
        <route edges="left1A1 A1B1 B1C1 C1D1 D1E1 E1E0 E0right0" />
    </vehicle>
    <vehicle id="truck30" type="truck_truck" depart="270.00" departLane="best" departSpeed="max">
        <route edges="left1A1 A1A2 A2B2" />
    </vehicle>
    <vehicle id="moto30" type="moto_motorcycle" depart="270.00" departLane="best" departSpeed="max">
        <route edges="B3B4 B4A4 A4A3 A3A2 A2A1 A1A0 A0bottom0" />
    </vehicle>
    <vehicle id="car451" type="car" depart="270.60" departLane="best" departSpeed="max">
        <route edges="right2E2 E2D2 D2C2 C2C3 C3B3" />
    </vehicle>
    <vehicle id="car452" type="car" depart="271.20" departLane="best" departSpeed="max">
        <route edges="B1C1 C1C2 C2C3" />
    </vehicle>
    <vehicle id="car453" type="car" depart="271.80" departLane="best" departSpeed="max">
        <route edges="top3D4 D4D3 D3D2 D2D1 D1D0 D0C0 C0B0 B0A0 A0left0" />
    </vehicle>
    <vehicle id="car454" type="car" depart="272.40" departLane="best" departSpeed="max">
        <route edges="top3D4 D4D3 D3D2 D2D1 D1D0 D0C0 C0B0 B0A0 A0left0" />
    </vehicle>
    <vehicle id="car455" type="car" depart="273.00" departLane="best" departSpeed="max">
        <route edges="bottom1B0 B0B1 B1B2 B2B3 B3B4 B4top1" />
    </vehicle>
    <vehicle id="car456" type="car" depart="273.60" departLane="best" departSpeed="max">
        <route edges="left3A3 A3B3 B3C3 C3C2 C2B2" />
    </vehicle>
    <vehicle id="car457" type="car" depart="274.20" departLane="best" departSpeed="max">
        <route edges="top1B4 B4B3 B3B2 B2B1 B1A1 A1A2" />
    </vehicle>
    <vehicle id="car458" type="car" depart="274.80" departLane="best" departSpeed="max">
        <route edges="B0B1 B1C1 C1D1 D1D0 D0bottom3" />
    </vehicle>
    <vehicle id="car459" type="car" depart="275.40" departLane="best" departSpeed="max">
        <route edges="A4A3 A3A2 A2A1 A1A0 A0B0 B0B1" />
    </vehicle>
    <vehicle id="car460" type="car" depart="276.00" departLane="best" departSpeed="max">
        <route edges="left1A1 A1B1 B1C1 C1C2 C2C3 C3C4 C4D4" />
    </vehicle>
    <vehicle id="car461" type="car" depart="276.60" departLane="best" departSpeed="max">
        <route edges="D2D3 D3D4 D4E4 E4top4" />
    </vehicle>
    <vehicle id="car462" type="car" depart="277.20" departLane="best" departSpeed="max">
        <route edges="left4A4 A4B4 B4C4 C4D4 D4E4 E4E3 E3E2 E2E1" />
    </vehicle>
    <vehicle id="car463" type="car" depart="277.80" departLane="best" departSpeed="max">
        <route edges="left2A2 A2B2 B2C2 C2D2 D2E2 E2E1 E1E0 E0bottom4" />
    </vehicle>
    <vehicle id="car464" type="car" depart="278.40" departLane="best" departSpeed="max">
        <route edges="bottom0A0 A0A1 A1A2 A2A3 A3A4 A4left4" />
    </vehicle>
    <vehicle id="car465" type="car" depart="279.00" departLane="best" departSpeed="max">
        <route edges="D3D2 D2D1 D1D0 D0C0 C0bottom2" />
    </vehicle>
    <vehicle id="truck31" type="truck_truck" depart="279.00" departLane="best" departSpeed="max">
        <route edges="C0C1 C1D1 D1E1" />
    </vehicle>
    <vehicle id="moto31" type="moto_motorcycle" depart="279.00" departLane="best" departSpeed="max">
        <route edges="top3D4 D4D3 D3D2 D2D1 D1E1 E1right1" />
    </vehicle>
    <vehicle id="car466" type="car" depart="279.60" departLane="best" departSpeed="max">
        <route edges="E2E3 E3D3 D3C3 C3B3 B3A3 A3A2 A2A1 A1left1" />
    </vehicle>
    <vehicle id="car467" type="car" depart="280.20" departLane="best" departSpeed="max">
        <route edges="E0D0 D0C0 C0B0 B0A0 A0A1 A1A2 A2left2" />
    </vehicle>
    <vehicle id="car468" type="car" depart="280.80" departLane="best" departSpeed="max">
        <route edges="top2C4 C4C3 C3C2 C2C1 C1B1 B1A1 A1A0" />
    </vehicle>
    <vehicle id="car469" type="car" depart="281.40" departLane="best" departSpeed="max">
        <route edges="right3E3 E3D3 D3C3 C3B3 B3A3 A3A2 A2A1 A1left1" />
    </vehicle>
    <vehicle id="car470" type="car" depart="282.00" departLane="best" departSpeed="max">
        <route edges="B1B0 B0C0 C0D0 D0D1 D1E1 E1E0 E0D0" />
    </vehicle>
    <vehicle id="car471" type="car" depart="282.60" departLane="best" departSpeed="max">
        <route edges="right3E3 E3D3 D3C3 C3C4 C4top2" />
    </vehicle>
    <vehicle id="car472" type="car" depart="283.20" departLane="best" departSpeed="max">
        <route edges="left0A0 A0B0 B0C0 C0C1 C1C2 C2C3 C3C4 C4top2" />
    </vehicle>
    <vehicle id="car473" type="car" depart="283.80" departLane="best" departSpeed="max">
        <route edges="D2E2 E2E1 E1D1 D1C1 C1B1 B1A1 A1A2 A2B2" />
    </vehicle>
    <vehicle id="car474" type="car" depart="284.40" departLane="best" departSpeed="max">
        <route edges="left4A4 A4B4 B4C4 C4D4 D4E4 E4right4" />
    </vehicle>
    <vehicle id="car475" type="car" depart="285.00" departLane="best" departSpeed="max">
        <route edges="left0A0 A0A1 A1A2 A2B2 B2C2" />
    </vehicle>
    <vehicle id="bus19" type="bus_bus" depart="285.00" departLane="best" departSpeed="max">
        <route edges="top1B4 B4B3 B3B2 B2B1 B1C1" />
    </vehicle>
    <vehicle id="car476" type="car" depart="285.60" departLane="best" departSpeed="max">
        <route edges="bottom4E0 E0E1 E1E2 E2E3 E3E4 E4D4 D4C4 C4B4 B4A4 A4left4" />
    </vehicle>
    <vehicle id="car477" type="car" depart="286.20" departLane="best" departSpeed="max">
        <route edges="left2A2 A2A3 A3A4 A4left4" />
    </vehicle>
    <vehicle id="car478" type="car" depart="286.80" departLane="best" departSpeed="max">
        <route edges="B1C1 C1D1 D1E1 E1E2 E2D2" />
    </vehicle>
    <vehicle id="car479" type="car" depart="287.40" departLane="best" departSpeed="max">
        <route edges="D4E4 E4E3 E3E2 E2E1 E1E0 E0bottom4" />
    </vehicle>
    <vehicle id="car480" type="car" depart="288.00" departLane="best" departSpeed="max">
        <route edges="right3E3 E3D3 D3D2 D2D1 D1D0 D0bottom3" />
    </vehicle>
    <vehicle id="truck32" type="truck_truck" depart="288.00" departLane="best" departSpeed="max">
        <route edges="right4E4 E4D4 D4D3 D3D2 D2D1 D1D0 D0bottom3" />
    </vehicle>
    <vehicle id="moto32" type="moto_motorcycle" depart="288.00" departLane="best" departSpeed="max">
        <route edges="B1B0 B0C0 C0D0 D0bottom3" />
    </vehicle>
    <vehicle id="car481" type="car" depart="288.60" departLane="best" departSpeed="max">
        <route edges="left2A2 A2A1 A1A0 A0bottom0" />
    </vehicle>
    <vehicle id="car482" type="car" depart="289.20" departLane="best" departSpeed="max">
        <route edges="top2C4 C4C3 C3C2 C2C1 C1D1 D1E1 E1right1" />
    </vehicle>
    <vehicle id="car483" type="car" depart="289.80" departLane="best" departSpeed="max">
        <route edges="C4D4 D4D3 D3C3 C3B3 B3A3 A3left3" />
    </vehicle>
    <vehicle id="car484" type="car" depart="290.40" departLane="best" departSpeed="max">
        <route edges="left4A4 A4B4 B4B3 B3B2 B2B1 B1B0 B0bottom1" />
    </vehicle>
    <vehicle id="car485" type="car" depart="291.00" departLane="best" departSpeed="max">
        <route edges="D3D2 D2D1 D1C1 C1B1 B1A1 A1A0 A0B0" />
    </vehicle>
    <vehicle id="car486" type="car" depart="291.60" departLane="best" departSpeed="max">
        <route edges="top0A4 A4B4 B4C4 C4top2" />
    </vehicle>
    <vehicle id="car487" type="car" depart="292.20" departLane="best" departSpeed="max">
        <route edges="E2D2 D2C2 C2B2 B2A2 A2left2" />
    </vehicle>
    <vehicle id="car488" type="car" depart="292.80" departLane="best" departSpeed="max">
        <route edges="left1A1 A1A0 A0bottom0" />
    </vehicle>
    <vehicle id="car489" type="car" depart="293.40" departLane="best" departSpeed="max">
        <route edges="right0E0 E0D0 D0C0 C0B0 B0A0 A0A1 A1A2 A2A3 A3A4 A4left4" />
    </vehicle>
    <vehicle id="car490" type="car" depart="294.00" departLane="best" departSpeed="max">
        <route edges="E3D3 D3C3 C3B3 B3B2 B2B1" />
    </vehicle>
    <vehicle id="car491" type="car" depart="294.60" departLane="best" departSpeed="max">
        <route edges="right1E1 E1D1 D1C1 C1C2 C2C3 C3C4 C4top2" />
    </vehicle>
    <vehicle id="car492" type="car" depart="295.20" departLane="best" departSpeed="max">
        <route edges="B0C0 C0C1 C1B1 B1A1 A1A0 A0left0" />
    </vehicle>
    <vehicle id="car493" type="car" depart="295.80" departLane="best" departSpeed="max">
        <route edges="B4A4 A4A3 A3A2 A2A1 A1A0 A0B0 B0C0 C0D0 D0bottom3" />
    </vehicle>
    <vehicle id="car494" type="car" depart="296.40" departLane="best" departSpeed="max">
        <route edges="left3A3 A3B3 B3B2 B2B1 B1B0 B0A0" />
    </vehicle>
    <vehicle id="car495" type="car" depart="297.00" departLane="best" departSpeed="max">
        <route edges="left2A2 A2B2 B2C2 C2C1 C1D1" />
    </vehicle>
    <vehicle id="truck33" type="truck_truck" depart="297.00" departLane="best" departSpeed="max">
        <route edges="C4D4 D4D3 D3D2 D2D1 D1C1 C1B1 B1A1 A1A0 A0B0" />
    </vehicle>
    <vehicle id="moto33" type="moto_motorcycle" depart="297.00" departLane="best" departSpeed="max">
        <route edges="right2E2 E2E3 E3D3" />
    </vehicle>
    <vehicle id="car496" type="car" depart="297.60" departLane="best" departSpeed="max">
        <route edges="E4E3 E3E2 E2E1 E1E0 E0D0 D0C0 C0B0 B0B1" />
    </vehicle>
    <vehicle id="car497" type="car" depart="298.20" departLane="best" departSpeed="max">
        <route edges="right1E1 E1D1 D1C1 C1B1 B1B2 B2A2 A2A1" />
    </vehicle>
    <vehicle id="car498" type="car" depart="298.80" departLane="best" departSpeed="max">
        <route edges="E3E4 E4D4 D4C4 C4B4 B4B3 B3B2 B2B1 B1B0 B0C0" />
    </vehicle>
    <vehicle id="car499" type="car" depart="299.40" departLane="best" departSpeed="max">
        <route edges="left3A3 A3B3 B3C3 C3C2 C2C1 C1D1" />
    </vehicle>
    <vehicle id="car500" type="car" depart="300.00" departLane="best" departSpeed="max">
        <route edges="left3A3 A3A2 A2A1 A1A0 A0left0" />
    </vehicle>
    <vehicle id="bus20" type="bus_bus" depart="300.00" departLane="best" departSpeed="max">
        <route edges="bottom3D0 D0D1 D1D2 D2D3 D3D4 D4E4" />
    </vehicle>
    <vehicle id="car501" type="car" depart="300.60" departLane="best" departSpeed="max">
        <route edges="E1E2 E2D2 D2D1 D1D0 D0bottom3" />
    </vehicle>
    <vehicle id="car502" type="car" depart="301.20" departLane="best" departSpeed="max">
        <route edges="C2B2 B2A2 A2left2" />
    </vehicle>
    <vehicle id="car503" type="car" depart="301.80" departLane="best" departSpeed="max">
        <route edges="C3D3 D3D2 D2C2 C2B2 B2B1 B1C1" />
    </vehicle>
    <vehicle id="car504" type="car" depart="302.40" departLane="best" departSpeed="max">
        <route edges="A0B0 B0C0 C0D0 D0E0 E0bottom4" />
    </vehicle>
    <vehicle id="car505" type="car" depart="303.00" departLane="best" departSpeed="max">
        <route edges="C0B0 B0B1 B1B2 B2B3 B3B4 B4A4" />
    </vehicle>
    <vehicle id="car506" type="car" depart="303.60" departLane="best" departSpeed="max">
        <route edges="left4A4 A4B4 B4B3 B3B2 B2C2 C2C3" />
    </vehicle>
    <vehicle id="car507" type="car" depart="304.20" departLane="best" departSpeed="max">
        <route edges="right4E4 E4E3 E3E2 E2E1 E1E0" />
    </vehicle>
    <vehicle id="car508" type="car" depart="304.80" departLane="best" departSpeed="max">
        <route edges="A4B4 B4C4 C4D4 D4E4 E4E3 E3E2 E2right2" />
    </vehicle>
    <vehicle id="car509" type="car" depart="305.40" departLane="best" departSpeed="max">
        <route edges="A2B2 B2B1 B1B0 B0A0 A0bottom0" />
    </vehicle>
    <vehicle id="car510" type="car" depart="306.00" departLane="best" departSpeed="max">
        <route edges="top2C4 C4C3 C3C2 C2D2 D2E2 E2right2" />
    </vehicle>
    <vehicle id="truck34" type="truck_truck" depart="306.00" departLane="best" departSpeed="max">
        <route edges="D0C0 C0C1 C1C2 C2C3 C3D3 D3E3" />
    </vehicle>
    <vehicle id="moto34" type="moto_motorcycle" depart="306.00" departLane="best" departSpeed="max">
        <route edges="A4A3 A3A2 A2left2" />
    </vehicle>
    <vehicle id="car511" type="car" depart="306.60" departLane="best" departSpeed="max">
        <route edges="bottom4E0 E0E1 E1E2 E2E3 E3E4 E4D4 D4C4 C4top2" />
    </vehicle>
    <vehicle id="car512" type="car" depart="307.20" departLane="best" departSpeed="max">
        <route edges="left4A4 A4B4 B4top1" />
    </vehicle>
    <vehicle id="car513" type="car" depart="307.80" departLane="best" departSpeed="max">
        <route edges="B2A2 A2A1 A1A0 A0bottom0" />
    </vehicle>
    <vehicle id="car514" type="car" depart="308.40" departLane="best" departSpeed="max">
        <route edges="left1A1 A1B1 B1C1 C1D1 D1E1 E1right1" />
    </vehicle>
    <vehicle id="car515" type="car" depart="309.00" departLane="best" departSpeed="max">
        <route edges="top2C4 C4C3 C3C2 C2C1 C1B1 B1A1 A1left1" />
    </vehicle>
    <vehicle id="car516" type="car" depart="309.60" departLane="best" departSpeed="max">
        <route edges="right4E4 E4D4 D4C4 C4B4 B4A4 A4top0" />
    </vehicle>
    <vehicle id="car517" type="car" depart="310.20" departLane="best" departSpeed="max">
        <route edges="left0A0 A0B0 B0C0 C0C1 C1C2 C2C3 C3C4" />
    </vehicle>
    <vehicle id="car518" type="car" depart="310.80" departLane="best" departSpeed="max">
        <route edges="E1E2 E2D2 D2C2 C2B2 B2B1 B1B0 B0bottom1" />
    </vehicle>
    <vehicle id="car519" type="car" depart="311.40" departLane="best" departSpeed="max">
        <route edges="D3D2 D2C2 C2B2 B2B1 B1C1" />
    </vehicle>
    <vehicle id="car520" type="car" depart="312.00" departLane="best" departSpeed="max">
        <route edges="B4C4 C4C3 C3C2 C2D2" />
    </vehicle>
    <vehicle id="car521" type="car" depart="312.60" departLane="best" departSpeed="max">
        <route edges="B2A2 A2A3 A3B3 B3C3 C3C2 C2D2" />
    </vehicle>
    <vehicle id="car522" type="car" depart="313.20" departLane="best" departSpeed="max">
        <route edges="top1B4 B4C4 C4C3 C3C2 C2B2 B2B3" />
    </vehicle>
    <vehicle id="car523" type="car" depart="313.80" departLane="best" departSpeed="max">
        <route edges="right3E3 E3D3 D3C3 C3B3 B3A3 A3A4 A4left4" />
    </vehicle>
    <vehicle id="car524" type="car" depart="314.40" departLane="best" departSpeed="max">
        <route edges="B3B4 B4A4 A4A3 A3left3" />
    </vehicle>
    <vehicle id="car525" type="car" depart="315.00" departLane="best" departSpeed="max">
        <route edges="left0A0 A0B0 B0C0 C0D0 D0E0 E0bottom4" />
    </vehicle>
    <vehicle id="bus21" type="bus_bus" depart="315.00" departLane="best" departSpeed="max">
        <route edges="B4C4 C4D4 D4E4 E4E3 E3E2 E2D2" />
    </vehicle>
    <vehicle id="truck35" type="truck_truck" depart="315.00" departLane="best" departSpeed="max">
        <route edges="left1A1 A1A2 A2A3 A3left3" />
    </vehicle>
    <vehicle id="moto35" type="moto_motorcycle" depart="315.00" departLane="best" departSpeed="max">
        <route edges="E1E0 E0D0 D0bottom3" />
    </vehicle>
    <vehicle id="car526" type="car" depart="315.60" departLane="best" departSpeed="max">
        <route edges="right1E1 E1D1 D1C1 C1C2 C2B2" />
    </vehicle>
    <vehicle id="car527" type="car" depart="316.20" departLane="best" departSpeed="max">
        <route edges="right1E1 E1E0 E0bottom4" />
    </vehicle>
    <vehicle id="car528" type="car" depart="316.80" departLane="best" departSpeed="max">
        <route edges="bottom0A0 A0A1 A1A2 A2A3 A3B3 B3C3 C3D3 D3E3 E3right3" />
    </vehicle>
    <vehicle id="car529" type="car" depart="317.40" departLane="best" departSpeed="max">
        <route edges="bottom4E0 E0D0 D0D1 D1D2" />
    </vehicle>
    <vehicle id="car530" type="car" depart="318.00" departLane="best" departSpeed="max">
        <route edges="left1A1 A1B1 B1C1 C1D1 D1E1 E1E2 E2right2" />
    </vehicle>
    <vehicle id="car531" type="car" depart="318.60" departLane="best" departSpeed="max">
        <route edges="A4B4 B4C4 C4C3 C3C2 C2C1 C1C0 C0bottom2" />
    </vehicle>
    <vehicle id="car532" type="car" depart="319.20" departLane="best" departSpeed="max">
        <route edges="D1D2 D2C2 C2C1 C1C0 C0B0 B0B1" />
    </vehicle>
    <vehicle id="car533" type="car" depart="319.80" departLane="best" departSpeed="max">
        <route edges="A3B3 B3C3 C3C2 C2D2" />
    </vehicle>
    <vehicle id="car534" type="car" depart="320.40" departLane="best" departSpeed="max">
        <route edges="D1E1 E1E0 E0D0 D0C0 C0bottom2" />
    </vehicle>
    <vehicle id="car535" type="car" depart="321.00" departLane="best" departSpeed="max">
        <route edges="A3B3 B3C3 C3D3 D3E3 E3E2 E2E1 E1right1" />
    </vehicle>
    <vehicle id="car536" type="car" depart="321.60" departLane="best" departSpeed="max">
        <route edges="B0A0 A0A1 A1A2 A2B2 B2C2 C2D2 D2E2 E2right2" />
    </vehicle>
    <vehicle id="car537" type="car" depart="322.20" departLane="best" departSpeed="max">
        <route edges="right4E4 E4D4 D4D3 D3D2 D2D1 D1D0 D0bottom3" />
    </vehicle>
    <vehicle id="car538" type="car" depart="322.80" departLane="best" departSpeed="max">
        <route edges="bottom3D0 D0E0 E0right0" />
    </vehicle>
    <vehicle id="car539" type="car" depart="323.40" departLane="best" departSpeed="max">
        <route edges="top1B4 B4B3 B3B2 B2B1 B1B0 B0C0 C0bottom2" />
    </vehicle>
    <vehicle id="car540" type="car" depart="324.00" departLane="best" departSpeed="max">
        <route edges="right3E3 E3D3 D3D2 D2D1" />
    </vehicle>
    <vehicle id="truck36" type="truck_truck" depart="324.00" departLane="best" departSpeed="max">
        <route edges="right4E4 E4E3 E3E2 E2E1 E1right1" />
    </vehicle>
    <vehicle id="moto36" type="moto_motorcycle" depart="324.00" departLane="best" departSpeed="max">
        <route edges="B0B1 B1B2 B2B3 B3B4 B4C4 C4D4 D4D3" />
    </vehicle>
    <vehicle id="car541" type="car" depart="324.60" departLane="best" departSpeed="max">
        <route edges="D2D1 D1C1 C1C0" />
    </vehicle>
    <vehicle id="car542" type="car" depart="325.20" departLane="best" departSpeed="max">
        <route edges="B3C3 C3C2 C2C1 C1C0 C0B0 B0A0 A0left0" />
    </vehicle>
    <vehicle id="car543" type="car" depart="325.80" departLane="best" departSpeed="max">
        <route edges="B1B2 B2B3 B3C3 C3D3 D3E3 E3E2" />
    </vehicle>
    <vehicle id="car544" type="car" depart="326.40" departLane="best" departSpeed="max">
        <route edges="D3D2 D2C2 C2C3 C3C4 C4D4 D4top3" />
    </vehicle>
    <vehicle id="car545" type="car" depart="327.00" departLane="best" departSpeed="max">
        <route edges="bottom2C0 C0C1 C1C2 C2C3 C3B3 B3A3 A3left3" />
    </vehicle>
    <vehicle id="car546" type="car" depart="327.60" departLane="best" departSpeed="max">
        <route edges="C3C4 C4D4 D4D3 D3D2 D2D1 D1C1 C1C0 C0D0" />
    </vehicle>
    <vehicle id="car547" type="car" depart="328.20" departLane="best" departSpeed="max">
        <route edges="E4E3 E3D3 D3C3 C3C4" />
    </vehicle>
    <vehicle id="car548" type="car" depart="328.80" departLane="best" departSpeed="max">
        <route edges="D0D1 D1D2 D2D3 D3D4 D4C4 C4B4 B4top1" />
    </vehicle>
    <vehicle id="car549" type="car" depart="329.40" departLane="best" departSpeed="max">
        <route edges="D3C3 C3C2 C2C1 C1C0 C0D0 D0bottom3" />
    </vehicle>
    <vehicle id="car550" type="car" depart="330.00" departLane="best" departSpeed="max">
        <route edges="right2E2 E2D2 D2C2" />
    </vehicle>
    <vehicle id="bus22" type="bus_bus" depart="330.00" departLane="best" departSpeed="max">
        <route edges="right2E2 E2D2 D2C2 C2B2 B2A2 A2A1 A1A0 A0left0" />
    </vehicle>
    <vehicle id="car551" type="car" depart="330.60" departLane="best" departSpeed="max">
        <route edges="A4A3 A3A2 A2A1 A1left1" />
    </vehicle>
    <vehicle id="car552" type="car" depart="331.20" departLane="best" departSpeed="max">
        <route edges="left3A3 A3B3 B3B2 B2B1 B1B0 B0bottom1" />
    </vehicle>
    <vehicle id="car553" type="car" depart="331.80" departLane="best" departSpeed="max">
        <route edges="right0E0 E0D0 D0D1 D1D2 D2D3" />
    </vehicle>
    <vehicle id="car554" type="car" depart="332.40" departLane="best" departSpeed="max">
        <route edges="top1B4 B4B3 B3B2 B2C2 C2D2 D2E2 E2right2" />
    </vehicle>
    <vehicle id="car555" type="car" depart="333.00" departLane="best" departSpeed="max">
        <route edges="D3C3 C3C2 C2C1 C1D1 D1D0 D0C0" />
    </vehicle>
    <vehicle id="truck37" type="truck_truck" depart="333.00" departLane="best" departSpeed="max">
        <route edges="D0D1 D1D2 D2D3 D3D4 D4E4 E4right4" />
    </vehicle>
    <vehicle id="moto37" type="moto_motorcycle" depart="333.00" departLane="best" departSpeed="max">
        <route edges="right1E1 E1D1 D1C1 C1C0 C0bottom2" />
    </vehicle>
    <vehicle id="car556" type="car" depart="333.60" departLane="best" departSpeed="max">
        <route edges="top3D4 D4D3" />
    </vehicle>
    <vehicle id="car557" type="car" depart="334.20" departLane="best" departSpeed="max">
        <route edges="E1E0 E0D0 D0bottom3" />
    </vehicle>
    <vehicle id="car558" type="car" depart="334.80" departLane="best" departSpeed="max">
        <route edges="top2C4 C4C3 C3C2 C2C1 C1C0 C0B0 B0bottom1" />
    </vehicle>
    <vehicle id="car559" type="car" depart="335.40" departLane="best" departSpeed="max">
        <route edges="right3E3 E3D3 D3C3" />
    </vehicle>
    <vehicle id="car560" type="car" depart="336.00" departLane="best" departSpeed="max">
        <route edges="right3E3 E3E2 E2E1 E1E0 E0D0" />
    </vehicle>
    <vehicle id="car561" type="car" depart="336.60" departLane="best" departSpeed="max">
        <route edges="left3A3 A3B3 B3C3 C3C4" />
    </vehicle>
    <vehicle id="car562" type="car" depart="337.20" departLane="best" departSpeed="max">
        <route edges="left2A2 A2B2 B2C2 C2C1 C1C0 C0B0" />
    </vehicle>
    <vehicle id="car563" type="car" depart="337.80" departLane="best" departSpeed="max">
        <route edges="D4D3 D3C3 C3B3 B3B2" />
    </vehicle>
    <vehicle id="car564" type="car" depart="338.40" departLane="best" departSpeed="max">
        <route edges="C0C1 C1C2 C2C3 C3C4 C4B4 B4A4 A4left4" />
    </vehicle>
    <vehicle id="car565" type="car" depart="339.00" departLane="best" departSpeed="max">
        <route edges="top3D4 D4D3 D3D2 D2C2 C2C1 C1D1" />
    </vehicle>
    <vehicle id="car566" type="car" depart="339.60" departLane="best" departSpeed="max">
        <route edges="C2C3 C3B3 B3A3 A3A2 A2left2" />
    </vehicle>
    <vehicle id="car567" type="car" depart="340.20" departLane="best" departSpeed="max">
        <route edges="B0A0 A0A1 A1B1 B1C1 C1D1 D1E1 E1right1" />
    </vehicle>
    <vehicle id="car568" type="car" depart="340.80" departLane="best" departSpeed="max">
        <route edges="B1B2 B2C2 C2D2 D2E2 E2E1 E1E0 E0bottom4" />
    </vehicle>
    <vehicle id="car569" type="car" depart="341.40" departLane="best" departSpeed="max">
        <route edges="right4E4 E4E3 E3E2 E2right2" />
    </vehicle>
    <vehicle id="car570" type="car" depart="342.00" departLane="best" departSpeed="max">
        <route edges="right1E1 E1D1 D1C1 C1B1 B1A1 A1A2 A2left2" />
    </vehicle>
    <vehicle id="truck38" type="truck_truck" depart="342.00" departLane="best" departSpeed="max">
        <route edges="C4C3 C3C2 C2C1 C1C0 C0B0 B0A0 A0left0" />
    </vehicle>
    <vehicle id="moto38" type="moto_motorcycle" depart="342.00" departLane="best" departSpeed="max">
        <route edges="right4E4 E4D4 D4C4 C4C3 C3B3 B3B4 B4C4" />
    </vehicle>
    <vehicle id="car571" type="car" depart="342.60" departLane="best" departSpeed="max">
        <route edges="E0D0 D0C0 C0B0 B0A0 A0A1 A1A2 A2A3 A3A4" />
    </vehicle>
    <vehicle id="car572" type="car" depart="343.20" departLane="best" departSpeed="max">
        <route edges="right3E3 E3E2 E2E1 E1E0 E0bottom4" />
    </vehicle>
    <vehicle id="car573" type="car" depart="343.80" departLane="best" departSpeed="max">
        <route edges="right3E3 E3D3 D3C3 C3B3 B3A3 A3A4" />
    </vehicle>
    <vehicle id="car574" type="car" depart="344.40" departLane="best" departSpeed="max">
        <route edges="E4D4 D4C4 C4B4 B4top1" />
    </vehicle>
    <vehicle id="car575" type="car" depart="345.00" departLane="best" departSpeed="max">
        <route edges="E4E3 E3E2 E2E1 E1E0 E0D0 D0C0 C0B0 B0bottom1" />
    </vehicle>
    <vehicle id="bus23" type="bus_bus" depart="345.00" departLane="best" departSpeed="max">
        <route edges="left0A0 A0B0 B0B1 B1B2 B2B3 B3B4" />
    </vehicle>
    <vehicle id="car576" type="car" depart="345.60" departLane="best" departSpeed="max">
        <route edges="right0E0 E0D0 D0C0 C0bottom2" />
    </vehicle>
    <vehicle id="car577" type="car" depart="346.20" departLane="best" departSpeed="max">
        <route edges="bottom3D0 D0C0 C0B0 B0bottom1" />
    </vehicle>
    <vehicle id="car578" type="car" depart="346.80" departLane="best" departSpeed="max">
        <route edges="right3E3 E3D3 D3C3 C3C2 C2C1 C1B1" />
    </vehicle>
    <vehicle id="car579" type="car" depart="347.40" departLane="best" departSpeed="max">
        <route edges="right4E4 E4D4 D4C4 C4C3 C3B3 B3B4" />
    </vehicle>
    <vehicle id="car580" type="car" depart="348.00" departLane="best" departSpeed="max">
        <route edges="bottom0A0 A0B0 B0C0" />
    </vehicle>
    <vehicle id="car581" type="car" depart="348.60" departLane="best" departSpeed="max">
        <route edges="E0E1 E1E2 E2E3 E3D3 D3C3 C3C4" />
    </vehicle>
    <vehicle id="car582" type="car" depart="349.20" departLane="best" departSpeed="max">
        <route edges="top3D4 D4D3 D3D2 D2D1 D1E1 E1right1" />
    </vehicle>
    <vehicle id="car583" type="car" depart="349.80" departLane="best" departSpeed="max">
        <route edges="right2E2 E2D2 D2C2 C2B2 B2A2 A2left2" />
    </vehicle>
    <vehicle id="car584" type="car" depart="350.40" departLane="best" departSpeed="max">
        <route edges="C3D3 D3D2 D2D1 D1E1" />
    </vehicle>
    <vehicle id="car585" type="car" depart="351.00" departLane="best" departSpeed="max">
        <route edges="top0A4 A4B4 B4C4 C4top2" />
    </vehicle>
    <vehicle id="truck39" type="truck_truck" depart="351.00" departLane="best" departSpeed="max">
        <route edges="bottom2C0 C0C1 C1C2 C2D2 D2E2 E2right2" />
    </vehicle>
    <vehicle id="moto39" type="moto_motorcycle" depart="351.00" departLane="best" departSpeed="max">
        <route edges="right4E4 E4D4 D4C4 C4B4 B4A4" />
    </vehicle>
    <vehicle id="car586" type="car" depart="351.60" departLane="best" departSpeed="max">
        <route edges="B1B2 B2B3 B3C3 C3D3 D3E3 E3E2 E2D2" />
    </vehicle>
    <vehicle id="car587" type="car" depart="352.20" departLane="best" departSpeed="max">
        <route edges="right4E4 E4D4 D4C4 C4B4 B4B3 B3B2 B2B1 B1B0 B0bottom1" />
    </vehicle>
    <vehicle id="car588" type="car" depart="352.80" departLane="best" departSpeed="max">
        <route edges="right1E1 E1D1 D1C1 C1C0 C0B0 B0B1" />
    </vehicle>
    <vehicle id="car589" type="car" depart="353.40" departLane="best" departSpeed="max">
        <route edges="top1B4 B4B3 B3B2 B2A2 A2left2" />
    </vehicle>
    <vehicle id="car590" type="car" depart="354.00" departLane="best" departSpeed="max">
        <route edges="C2C1 C1C0 C0bottom2" />
    </vehicle>
    <vehicle id="car591" type="car" depart="354.60" departLane="best" departSpeed="max">
        <route edges="D3D4 D4C4 C4B4 B4A4 A4A3 A3A2 A2A1 A1A0 A0bottom0" />
    </vehicle>
    <vehicle id="car592" type="car" depart="355.20" departLane="best" departSpeed="max">
        <route edges="A3A4 A4B4 B4B3 B3B2 B2C2 C2C3" />
    </vehicle>
    <vehicle id="car593" type="car" depart="355.80" departLane="best" departSpeed="max">
        <route edges="C3B3 B3B4 B4C4 C4D4 D4E4 E4top4" />
    </vehicle>
    <vehicle id="car594" type="car" depart="356.40" departLane="best" departSpeed="max">
        <route edges="E0D0 D0C0 C0B0 B0A0 A0bottom0" />
    </vehicle>
    <vehicle id="car595" type="car" depart="357.00" departLane="best" departSpeed="max">
        <route edges="top2C4 C4C3 C3C2 C2C1 C1D1 D1E1 E1right1" />
    </vehicle>
    <vehicle id="car596" type="car" depart="357.60" departLane="best" departSpeed="max">
        <route edges="left2A2 A2B2 B2C2 C2D2 D2E2 E2E1 E1E0 E0right0" />
    </vehicle>
    <vehicle id="car597" type="car" depart="358.20" departLane="best" departSpeed="max">
        <route edges="B3A3 A3A2 A2A1 A1A0 A0B0 B0bottom1" />
    </vehicle>
    <vehicle id="car598" type="car" depart="358.80" departLane="best" departSpeed="max">
        <route edges="right3E3 E3E4 E4D4 D4D3" />
    </vehicle>
    <vehicle id="car599" type="car" depart="359.40" departLane="best" departSpeed="max">
        <route edges="B3A3 A3A4 A4B4 B4C4 C4D4 D4E4" />
    </vehicle>
    <vehicle id="car600" type="car" depart="360.00" departLane="best" departSpeed="max">
        <route edges="bottom0A0 A0A1" />
    </vehicle>
    <vehicle id="bus24" type="bus_bus" depart="360.00" departLane="best" departSpeed="max">
        <route edges="right2E2 E2E3 E3E4 E4right4" />
    </vehicle>
    <vehicle id="truck40" type="truck_truck" depart="360.00" departLane="best" departSpeed="max">
        <route edges="left0A0 A0B0 B0C0 C0C1 C1C2 C2C3 C3C4 C4D4" />
    </vehicle>
    <vehicle id="moto40" type="moto_motorcycle" depart="360.00" departLane="best" departSpeed="max">
        <route edges="E2D2 D2C2 C2B2 B2B3 B3C3" />
    </vehicle>
    <vehicle id="car601" type="car" depart="360.60" departLane="best" departSpeed="max">
        <route edges="B0B1 B1B2 B2B3 B3B4 B4A4 A4top0" />
    </vehicle>
    <vehicle id="car602" type="car" depart="361.20" departLane="best" departSpeed="max">
        <route edges="right4E4 E4E3 E3D3 D3C3 C3C4 C4D4" />
    </vehicle>
    <vehicle id="car603" type="car" depart="361.80" departLane="best" departSpeed="max">
        <route edges="right0E0 E0D0 D0C0 C0C1 C1C2 C2C3 C3C4" />
    </vehicle>
    <vehicle id="car604" type="car" depart="362.40" departLane="best" departSpeed="max">
        <route edges="B2A2 A2A1 A1A0 A0B0 B0bottom1" />
    </vehicle>
    <vehicle id="car605" type="car" depart="363.00" departLane="best" departSpeed="max">
        <route edges="D1D2 D2C2 C2B2 B2A2 A2A1 A1A0 A0left0" />
    </vehicle>
    <vehicle id="car606" type="car" depart="363.60" departLane="best" departSpeed="max">
        <route edges="E3D3 D3D2 D2D1 D1D0 D0E0 E0right0" />
    </vehicle>
    <vehicle id="car607" type="car" depart="364.20" departLane="best" departSpeed="max">
        <route edges="bottom0A0 A0A1 A1left1" />
    </vehicle>
    <vehicle id="car608" type="car" depart="364.80" departLane="best" departSpeed="max">
        <route edges="top1B4 B4B3 B3B2 B2B1 B1B0 B0C0 C0D0 D0bottom3" />
    </vehicle>
    <vehicle id="car609" type="car" depart="365.40" departLane="best" departSpeed="max">
        <route edges="A1A0 A0B0 B0C0 C0C1 C1C2 C2C3 C3B3" />
    </vehicle>
    <vehicle id="car610" type="car" depart="366.00" departLane="best" departSpeed="max">
        <route edges="C3C2 C2B2 B2A2 A2left2" />
    </vehicle>
    <vehicle id="car611" type="car" depart="366.60" departLane="best" departSpeed="max">
        <route edges="E3E4 E4D4 D4D3 D3D2 D2D1 D1D0 D0bottom3" />
    </vehicle>
    <vehicle id="car612" type="car" depart="367.20" departLane="best" departSpeed="max">
        <route edges="C3C2 C2B2 B2B3 B3B4 B4top1" />
    </vehicle>
    <vehicle id="car613" type="car" depart="367.80" departLane="best" departSpeed="max">
        <route edges="top4E4 E4E3 E3E2 E2E1 E1D1 D1C1 C1B1 B1A1 A1A0" />
    </vehicle>
    <vehicle id="car614" type="car" depart="368.40" departLane="best" departSpeed="max">
        <route edges="bottom2C0 C0C1 C1C2 C2D2" />
    </vehicle>
    <vehicle id="car615" type="car" depart="369.00" departLane="best" departSpeed="max">
        <route edges="top4E4 E4D4 D4C4 C4top2" />
    </vehicle>
    <vehicle id="truck41" type="truck_truck" depart="369.00" departLane="best" departSpeed="max">
        <route edges="D1D0 D0C0 C0B0 B0B1 B1B2 B2B3 B3B4 B4top1" />
    </vehicle>
    <vehicle id="moto41" type="moto_motorcycle" depart="369.00" departLane="best" departSpeed="max">
        <route edges="left4A4 A4B4 B4C4 C4D4 D4E4 E4E3 E3E2 E2right2" />
    </vehicle>
    <vehicle id="car616" type="car" depart="369.60" departLane="best" departSpeed="max">
        <route edges="E1E0 E0D0 D0C0 C0C1 C1B1" />
    </vehicle>
    <vehicle id="car617" type="car" depart="370.20" departLane="best" departSpeed="max">
        <route edges="left1A1 A1B1 B1C1 C1D1 D1E1 E1E2 E2E3 E3E4 E4top4" />
    </vehicle>
    <vehicle id="car618" type="car" depart="370.80" departLane="best" departSpeed="max">
        <route edges="C3D3 D3D2 D2D1 D1D0 D0C0 C0B0 B0A0 A0bottom0" />
    </vehicle>
    <vehicle id="car619" type="car" depart="371.40" departLane="best" departSpeed="max">
        <route edges="right2E2 E2D2 D2C2 C2B2 B2B3" />
    </vehicle>
    <vehicle id="car620" type="car" depart="372.00" departLane="best" departSpeed="max">
        <route edges="right0E0 E0E1 E1D1 D1D0" />
    </vehicle>
    <vehicle id="car621" type="car" depart="372.60" departLane="best" departSpeed="max">
        <route edges="right1E1 E1E0 E0D0" />
    </vehicle>
    <vehicle id="car622" type="car" depart="373.20" departLane="best" departSpeed="max">
        <route edges="D2E2 E2E1 E1E0 E0D0 D0C0 C0B0 B0A0 A0left0" />
    </vehicle>
    <vehicle id="car623" type="car" depart="373.80" departLane="best" departSpeed="max">
        <route edges="bottom3D0 D0D1 D1E1 E1E2" />
    </vehicle>
    <vehicle id="car624" type="car" depart="374.40" departLane="best" departSpeed="max">
        <route edges="C0B0 B0B1 B1C1 C1D1 D1E1 E1E0 E0right0" />
    </vehicle>
    <vehicle id="car625" type="car" depart="375.00" departLane="best" departSpeed="max">
        <route edges="bottom0A0 A0A1 A1A2 A2A3 A3A4 A4B4 B4C4 C4D4 D4D3" />
    </vehicle>
    <vehicle id="bus25" type="bus_bus" depart="375.00" departLane="best" departSpeed="max">
        <route edges="left4A4 A4A3 A3A2 A2A1 A1A0 A0left0" />
    </vehicle>
    <vehicle id="car626" type="car" depart="375.60" departLane="best" departSpeed="max">
        <route edges="left1A1 A1B1 B1C1 C1D1 D1E1 E1E2" />
    </vehicle>
    <vehicle id="car627" type="car" depart="376.20" departLane="best" departSpeed="max">
        <route edges="A4A3 A3A2 A2A1 A1A0 A0B0 B0C0 C0D0 D0E0 E0right0" />
    </vehicle>
    <vehicle id="car628" type="car" depart="376.80" departLane="best" departSpeed="max">
        <route edges="A2B2 B2C2 C2D2 D2E2 E2E3 E3E4 E4D4" />
    </vehicle>
    <vehicle id="car629" type="car" depart="377.40" departLane="best" departSpeed="max">
        <route edges="bottom2C0 C0C1 C1C2 C2C3 C3C4 C4D4 D4E4 E4top4" />
    </vehicle>
    <vehicle id="car630" type="car" depart="378.00" departLane="best" departSpeed="max">
        <route edges="bottom3D0 D0D1 D1D2 D2D3 D3D4 D4C4 C4B4 B4A4 A4top0" />
    </vehicle>
    <vehicle id="truck42" type="truck_truck" depart="378.00" departLane="best" departSpeed="max">
        <route edges="bottom3D0 D0D1 D1D2 D2D3 D3D4 D4E4 E4E3" />
    </vehicle>
    <vehicle id="moto42" type="moto_motorcycle" depart="378.00" departLane="best" departSpeed="max">
        <route edges="B0A0 A0A1 A1B1 B1C1 C1D1 D1D0 D0E0" />
    </vehicle>
    <vehicle id="car631" type="car" depart="378.60" departLane="best" departSpeed="max">
        <route edges="right1E1 E1D1 D1C1 C1B1 B1A1 A1A2 A2A3 A3left3" />
    </vehicle>
    <vehicle id="car632" type="car" depart="379.20" departLane="best" departSpeed="max">
        <route edges="D4C4 C4C3 C3C2 C2C1 C1C0 C0D0 D0E0 E0right0" />
    </vehicle>
    <vehicle id="car633" type="car" depart="379.80" departLane="best" departSpeed="max">
        <route edges="top0A4 A4A3 A3A2 A2A1 A1B1 B1C1" />
    </vehicle>
    <vehicle id="car634" type="car" depart="380.40" departLane="best" departSpeed="max">
        <route edges="B2B3 B3B4" />
    </vehicle>
    <vehicle id="car635" type="car" depart="381.00" departLane="best" departSpeed="max">
        <route edges="top1B4 B4B3 B3B2 B2B1 B1B0 B0C0 C0D0 D0E0 E0E1" />
    </vehicle>
    <vehicle id="car636" type="car" depart="381.60" departLane="best" departSpeed="max">
        <route edges="top1B4 B4B3" />
    </vehicle>
    <vehicle id="car637" type="car" depart="382.20" departLane="best" departSpeed="max">
        <route edges="top4E4 E4E3 E3E2 E2D2 D2C2 C2C1" />
    </vehicle>
    <vehicle id="car638" type="car" depart="382.80" departLane="best" departSpeed="max">
        <route edges="bottom1B0 B0B1 B1B2 B2B3 B3C3 C3D3 D3E3 E3right3" />
    </vehicle>
    <vehicle id="car639" type="car" depart="383.40" departLane="best" departSpeed="max">
        <route edges="bottom2C0 C0D0 D0E0 E0E1 E1D1" />
    </vehicle>
    <vehicle id="car640" type="car" depart="384.00" departLane="best" departSpeed="max">
        <route edges="right0E0 E0D0 D0C0 C0B0 B0A0 A0A1 A1B1" />
    </vehicle>
    <vehicle id="car641" type="car" depart="384.60" departLane="best" departSpeed="max">
        <route edges="left0A0 A0B0 B0C0 C0D0 D0E0 E0E1 E1right1" />
    </vehicle>
    <vehicle id="car642" type="car" depart="385.20" departLane="best" departSpeed="max">
        <route edges="bottom3D0 D0D1 D1C1 C1B1 B1B0" />
    </vehicle>
    <vehicle id="car643" type="car" depart="385.80" departLane="best" departSpeed="max">
        <route edges="B0B1 B1B2 B2C2 C2D2 D2D3" />
    </vehicle>
    <vehicle id="car644" type="car" depart="386.40" departLane="best" departSpeed="max">
        <route edges="D1E1 E1E0 E0D0 D0bottom3" />
    </vehicle>
    <vehicle id="car645" type="car" depart="387.00" departLane="best" departSpeed="max">
        <route edges="E3E2 E2D2 D2D3 D3D4 D4C4" />
    </vehicle>
    <vehicle id="truck43" type="truck_truck" depart="387.00" departLane="best" departSpeed="max">
        <route edges="B0A0 A0A1 A1A2 A2A3 A3A4 A4top0" />
    </vehicle>
    <vehicle id="moto43" type="moto_motorcycle" depart="387.00" departLane="best" departSpeed="max">
        <route edges="right4E4 E4D4 D4C4" />
    </vehicle>
    <vehicle id="car646" type="car" depart="387.60" departLane="best" departSpeed="max">
        <route edges="D3E3 E3E2 E2E1 E1E0 E0D0 D0C0 C0B0 B0A0 A0left0" />
    </vehicle>
    <vehicle id="car647" type="car" depart="388.20" departLane="best" departSpeed="max">
        <route edges="top0A4 A4A3 A3A2 A2B2 B2C2" />
    </vehicle>
    <vehicle id="car648" type="car" depart="388.80" departLane="best" departSpeed="max">
        <route edges="top4E4 E4E3 E3E2 E2E1 E1E0 E0D0 D0C0 C0B0 B0B1" />
    </vehicle>
    <vehicle id="car649" type="car" depart="389.40" departLane="best" departSpeed="max">
        <route edges="B0A0 A0A1 A1B1 B1C1 C1D1 D1D2" />
    </vehicle>
    <vehicle id="car650" type="car" depart="390.00" departLane="best" departSpeed="max">
        <route edges="D4D3 D3D2 D2E2 E2E1 E1D1" />
    </vehicle>
    <vehicle id="bus26" type="bus_bus" depart="390.00" departLane="best" departSpeed="max">
        <route edges="top3D4 D4D3 D3D2 D2D1 D1D0 D0bottom3" />
    </vehicle>
    <vehicle id="car651" type="car" depart="390.60" departLane="best" departSpeed="max">
        <route edges="left3A3 A3B3 B3C3 C3D3 D3E3 E3E4 E4right4" />
    </vehicle>
    <vehicle id="car652" type="car" depart="391.20" departLane="best" departSpeed="max">
        <route edges="B3B2 B2B1 B1B0 B0C0 C0D0 D0bottom3" />
    </vehicle>
    <vehicle id="car653" type="car" depart="391.80" departLane="best" departSpeed="max">
        <route edges="right2E2 E2D2 D2C2 C2B2 B2A2 A2A1 A1A0 A0bottom0" />
    </vehicle>
    <vehicle id="car654" type="car" depart="392.40" departLane="best" departSpeed="max">
        <route edges="A4B4 B4C4 C4D4 D4E4 E4E3 E3E2 E2E1 E1E0 E0right0" />
    </vehicle>
    <vehicle id="car655" type="car" depart="393.00" departLane="best" departSpeed="max">
        <route edges="D4D3 D3C3 C3B3 B3B4 B4A4" />
    </vehicle>
    <vehicle id="car656" type="car" depart="393.60" departLane="best" departSpeed="max">
        <route edges="left3A3 A3B3 B3C3 C3D3 D3E3 E3E4 E4right4" />
    </vehicle>
    <vehicle id="car657" type="car" depart="394.20" departLane="best" departSpeed="max">
        <route edges="D4E4 E4E3 E3E2 E2E1 E1E0 E0bottom4" />
    </vehicle>
    <vehicle id="car658" type="car" depart="394.80" departLane="best" departSpeed="max">
        <route edges="bottom4E0 E0E1 E1E2 E2D2 D2C2 C2C3 C3D3" />
    </vehicle>
    <vehicle id="car659" type="car" depart="395.40" departLane="best" departSpeed="max">
        <route edges="E1E2 E2D2 D2C2" />
    </vehicle>
    <vehicle id="car660" type="car" depart="396.00" departLane="best" departSpeed="max">
        <route edges="C3C4 C4B4 B4A4 A4A3 A3A2 A2A1" />
    </vehicle>
    <vehicle id="truck44" type="truck_truck" depart="396.00" departLane="best" departSpeed="max">
        <route edges="top2C4 C4C3 C3C2 C2D2 D2D3" />
    </vehicle>
    <vehicle id="moto44" type="moto_motorcycle" depart="396.00" departLane="best" departSpeed="max">
        <route edges="bottom2C0 C0C1 C1C2 C2C3 C3C4 C4D4 D4top3" />
    </vehicle>
    <vehicle id="car661" type="car" depart="396.60" departLane="best" departSpeed="max">
        <route edges="right0E0 E0D0 D0D1 D1D2 D2C2 C2C1" />
    </vehicle>
    <vehicle id="car662" type="car" depart="397.20" departLane="best" departSpeed="max">
        <route edges="E1D1 D1C1 C1C2 C2C3 C3C4 C4top2" />
    </vehicle>
    <vehicle id="car663" type="car" depart="397.80" departLane="best" departSpeed="max">
        <route edges="C4C3 C3B3 B3A3 A3A4 A4top0" />
    </vehicle>
    <vehicle id="car664" type="car" depart="398.40" departLane="best" departSpeed="max">
        <route edges="bottom0A0 A0A1 A1A2 A2A3 A3A4 A4B4 B4C4 C4D4 D4E4 E4top4" />
    </vehicle>
    <vehicle id="car665" type="car" depart="399.00" departLane="best" departSpeed="max">
        <route edges="D0E0 E0E1 E1E2 E2E3 E3right3" />
    </vehicle>
    <vehicle id="car666" type="car" depart="399.60" departLane="best" departSpeed="max">
        <route edges="bottom1B0 B0A0 A0A1 A1A2 A2B2" />
    </vehicle>
    <vehicle id="car667" type="car" depart="400.20" departLane="best" departSpeed="max">
        <route edges="right4E4 E4D4 D4C4 C4C3 C3C2 C2C1 C1C0 C0bottom2" />
    </vehicle>
    <vehicle id="car668" type="car" depart="400.80" departLane="best" departSpeed="max">
        <route edges="top1B4 B4B3 B3B2 B2B1 B1B0 B0C0 C0bottom2" />
    </vehicle>
    <vehicle id="car669" type="car" depart="401.40" departLane="best" departSpeed="max">
        <route edges="B0C0 C0D0 D0D1 D1D2 D2D3 D3D4" />
    </vehicle>
    <vehicle id="car670" type="car" depart="402.00" departLane="best" departSpeed="max">
        <route edges="right4E4 E4D4 D4C4 C4B4 B4B3 B3B2 B2B1 B1B0" />
    </vehicle>
    <vehicle id="car671" type="car" depart="402.60" departLane="best" departSpeed="max">
        <route edges="D3D4 D4C4 C4B4 B4A4 A4A3 A3A2 A2A1 A1A0 A0left0" />
    </vehicle>
    <vehicle id="car672" type="car" depart="403.20" departLane="best" departSpeed="max">
        <route edges="bottom3D0 D0D1 D1D2 D2E2 E2E3 E3D3" />
    </vehicle>
    <vehicle id="car673" type="car" depart="403.80" departLane="best" departSpeed="max">
        <route edges="right4E4 E4D4 D4top3" />
    </vehicle>
    <vehicle id="car674" type="car" depart="404.40" departLane="best" departSpeed="max">
        <route edges="top2C4 C4C3 C3C2 C2C1 C1D1 D1D2" />
    </vehicle>
    <vehicle id="car675" type="car" depart="405.00" departLane="best" departSpeed="max">
        <route edges="right2E2 E2E1 E1D1 D1C1 C1C2 C2D2" />
    </vehicle>
    <vehicle id="bus27" type="bus_bus" depart="405.00" departLane="best" departSpeed="max">
        <route edges="B0C0 C0C1 C1B1 B1A1 A1A2 A2B2" />
    </vehicle>
    <vehicle id="truck45" type="truck_truck" depart="405.00" departLane="best" departSpeed="max">
        <route edges="left2A2 A2B2 B2C2 C2D2 D2E2 E2E3 E3right3" />
    </vehicle>
    <vehicle id="moto45" type="moto_motorcycle" depart="405.00" departLane="best" departSpeed="max">
        <route edges="left3A3 A3B3 B3C3 C3D3 D3D2 D2D1 D1D0 D0E0" />
    </vehicle>
    <vehicle id="car676" type="car" depart="405.60" departLane="best" departSpeed="max">
        <route edges="B3A3 A3A2 A2A1 A1A0 A0B0 B0C0 C0D0 D0E0 E0right0" />
    </vehicle>
    <vehicle id="car677" type="car" depart="406.20" departLane="best" departSpeed="max">
        <route edges="A1B1 B1C1 C1C2 C2C3 C3C4 C4top2" />
    </vehicle>
    <vehicle id="car678" type="car" depart="406.80" departLane="best" departSpeed="max">
        <route edges="D4E4 E4E3 E3E2 E2E1 E1D1" />
    </vehicle>
    <vehicle id="car679" type="car" depart="407.40" departLane="best" departSpeed="max">
        <route edges="bottom2C0 C0D0 D0E0 E0bottom4" />
    </vehicle>
    <vehicle id="car680" type="car" depart="408.00" departLane="best" departSpeed="max">
        <route edges="right3E3 E3D3 D3C3 C3B3 B3B2 B2B1 B1A1 A1A2" />
    </vehicle>
    <vehicle id="car681" type="car" depart="408.60" departLane="best" departSpeed="max">
        <route edges="top4E4 E4E3 E3E2 E2D2 D2D1 D1E1" />
    </vehicle>
    <vehicle id="car682" type="car" depart="409.20" departLane="best" departSpeed="max">
        <route edges="bottom0A0 A0A1 A1A2 A2A3 A3B3 B3C3 C3D3 D3D4" />
    </vehicle>
    <vehicle id="car683" type="car" depart="409.80" departLane="best" departSpeed="max">
        <route edges="D3D4 D4E4 E4E3 E3E2 E2right2" />
    </vehicle>
    <vehicle id="car684" type="car" depart="410.40" departLane="best" departSpeed="max">
        <route edges="C0C1 C1C2 C2C3 C3C4 C4D4 D4E4 E4right4" />
    </vehicle>
    <vehicle id="car685" type="car" depart="411.00" departLane="best" departSpeed="max">
        <route edges="D2D3 D3D4 D4top3" />
    </vehicle>
    <vehicle id="car686" type="car" depart="411.60" departLane="best" departSpeed="max">
        <route edges="top1B4 B4C4 C4D4 D4E4 E4E3 E3E2 E2D2" />
    </vehicle>
    <vehicle id="car687" type="car" depart="412.20" departLane="best" departSpeed="max">
        <route edges="bottom3D0 D0C0 C0B0 B0A0 A0A1 A1A2 A2B2" />
    </vehicle>
    <vehicle id="car688" type="car" depart="412.80" departLane="best" departSpeed="max">
        <route edges="D1D2 D2D3 D3D4 D4C4 C4B4" />
    </vehicle>
    <vehicle id="car689" type="car" depart="413.40" departLane="best" departSpeed="max">
        <route edges="bottom2C0 C0C1 C1C2 C2B2 B2A2 A2A3 A3B3" />
    </vehicle>
    <vehicle id="car690" type="car" depart="414.00" departLane="best" departSpeed="max">
        <route edges="top2C4 C4C3 C3C2 C2B2 B2A2 A2left2" />
    </vehicle>
    <vehicle id="truck46" type="truck_truck" depart="414.00" departLane="best" departSpeed="max">
        <route edges="B0C0 C0D0 D0E0 E0E1 E1E2 E2E3 E3E4" />
    </vehicle>
    <vehicle id="moto46" type="moto_motorcycle" depart="414.00" departLane="best" departSpeed="max">
        <route edges="top0A4 A4A3 A3A2 A2A1 A1B1 B1C1 C1D1 D1E1" />
    </vehicle>
    <vehicle id="car691" type="car" depart="414.60" departLane="best" departSpeed="max">
        <route edges="left2A2 A2B2 B2C2 C2D2 D2D3 D3D4 D4top3" />
    </vehicle>
    <vehicle id="car692" type="car" depart="415.20" departLane="best" departSpeed="max">
        <route edges="left0A0 A0B0 B0C0 C0D0 D0E0 E0E1 E1right1" />
    </vehicle>
    <vehicle id="car693" type="car" depart="415.80" departLane="best" departSpeed="max">
        <route edges="bottom4E0 E0E1 E1right1" />
    </vehicle>
    <vehicle id="car694" type="car" depart="416.40" departLane="best" departSpeed="max">
        <route edges="A2A1 A1A0 A0left0" />
    </vehicle>
    <vehicle id="car695" type="car" depart="417.00" departLane="best" departSpeed="max">
        <route edges="left2A2 A2B2 B2C2 C2C3 C3C4 C4top2" />
    </vehicle>
    <vehicle id="car696" type="car" depart="417.60" departLane="best" departSpeed="max">
        <route edges="left2A2 A2B2 B2C2 C2D2 D2E2 E2E1 E1E0 E0bottom4" />
    </vehicle>
    <vehicle id="car697" type="car" depart="418.20" departLane="best" departSpeed="max">
        <route edges="bottom1B0 B0C0 C0D0 D0D1 D1C1" />
    </vehicle>
    <vehicle id="car698" type="car" depart="418.80" departLane="best" departSpeed="max">
        <route edges="D1C1 C1C2 C2C3 C3C4 C4D4 D4E4 E4right4" />
    </vehicle>
    <vehicle id="car699" type="car" depart="419.40" departLane="best" departSpeed="max">
        <route edges="bottom1B0 B0C0 C0D0 D0E0 E0E1 E1D1" />
    </vehicle>
    <vehicle id="car700" type="car" depart="420.00" departLane="best" departSpeed="max">
        <route edges="left3A3 A3B3 B3B2 B2B1 B1B0 B0bottom1" />
    </vehicle>
    <vehicle id="bus28" type="bus_bus" depart="420.00" departLane="best" departSpeed="max">
        <route edges="B0C0 C0D0 D0D1 D1D2 D2E2" />
    </vehicle>
    <vehicle id="car701" type="car" depart="420.60" departLane="best" departSpeed="max">
        <route edges="B0A0 A0left0" />
    </vehicle>
    <vehicle id="car702" type="car" depart="421.20" departLane="best" departSpeed="max">
        <route edges="E4E3 E3E2 E2D2 D2C2 C2C1 C1D1" />
    </vehicle>
    <vehicle id="car703" type="car" depart="421.80" departLane="best" departSpeed="max">
        <route edges="C1C2 C2D2 D2D1 D1D0 D0bottom3" />
    </vehicle>
    <vehicle id="car704" type="car" depart="422.40" departLane="best" departSpeed="max">
        <route edges="D2C2 C2C3 C3C4 C4D4 D4top3" />
    </vehicle>
    <vehicle id="car705" type="car" depart="423.00" departLane="best" departSpeed="max">
        <route edges="right0E0 E0E1 E1E2 E2E3" />
    </vehicle>
    <vehicle id="truck47" type="truck_truck" depart="423.00" departLane="best" departSpeed="max">
        <route edges="right1E1 E1D1 D1C1 C1B1 B1B0 B0C0" />
    </vehicle>
    <vehicle id="moto47" type="moto_motorcycle" depart="423.00" departLane="best" departSpeed="max">
        <route edges="top1B4 B4B3 B3B2 B2C2 C2D2 D2D1" />
    </vehicle>
    <vehicle id="car706" type="car" depart="423.60" departLane="best" departSpeed="max">
        <route edges="top4E4 E4E3 E3E2 E2D2 D2C2 C2B2 B2A2 A2left2" />
    </vehicle>
    <vehicle id="car707" type="car" depart="424.20" departLane="best" departSpeed="max">
        <route edges="D2D1 D1D0 D0C0 C0bottom2" />
    </vehicle>
    <vehicle id="car708" type="car" depart="424.80" departLane="best" departSpeed="max">
        <route edges="C4D4 D4D3 D3C3 C3B3 B3A3 A3A4 A4top0" />
    </vehicle>
    <vehicle id="car709" type="car" depart="425.40" departLane="best" departSpeed="max">
        <route edges="B1B0 B0bottom1" />
    </vehicle>
    <vehicle id="car710" type="car" depart="426.00" departLane="best" departSpeed="max">
        <route edges="E1D1 D1D0 D0bottom3" />
    </vehicle>
    <vehicle id="car711" type="car" depart="426.60" departLane="best" departSpeed="max">
        <route edges="C3C4 C4D4 D4E4 E4E3 E3E2 E2right2" />
    </vehicle>
    <vehicle id="car712" type="car" depart="427.20" departLane="best" departSpeed="max">
        <route edges="B4A4 A4A3 A3A2 A2A1 A1B1 B1B2" />
    </vehicle>
    <vehicle id="car713" type="car" depart="427.80" departLane="best" departSpeed="max">
        <route edges="bottom4E0 E0E1 E1D1 D1C1 C1B1 B1A1" />
    </vehicle>
    <vehicle id="car714" type="car" depart="428.40" departLane="best" departSpeed="max">
        <route edges="right1E1 E1D1 D1D2 D2C2 C2C1" />
    </vehicle>
    <vehicle id="car715" type="car" depart="429.00" departLane="best" departSpeed="max">
        <route edges="bottom2C0 C0B0 B0B1 B1B2 B2C2 C2C1" />
    </vehicle>
    <vehicle id="car716" type="car" depart="429.60" departLane="best" departSpeed="max">
        <route edges="D1E1 E1E0 E0D0 D0C0 C0B0 B0A0 A0bottom0" />
    </vehicle>
    <vehicle id="car717" type="car" depart="430.20" departLane="best" departSpeed="max">
        <route edges="top3D4 D4D3 D3D2 D2C2 C2C3" />
    </vehicle>
    <vehicle id="car718" type="car" depart="430.80" departLane="best" departSpeed="max">
        <route edges="top3D4 D4C4 C4B4 B4A4 A4left4" />
    </vehicle>
    <vehicle id="car719" type="car" depart="431.40" departLane="best" departSpeed="max">
        <route edges="D3E3 E3E2 E2E1 E1E0 E0D0 D0C0 C0B0 B0A0 A0left0" />
    </vehicle>
    <vehicle id="car720" type="car" depart="432.00" departLane="best" departSpeed="max">
        <route edges="bottom1B0 B0B1 B1B2 B2C2 C2D2 D2E2 E2right2" />
    </vehicle>
    <vehicle id="truck48" type="truck_truck" depart="432.00" departLane="best" departSpeed="max">
        <route edges="bottom3D0 D0D1 D1E1 E1right1" />
    </vehicle>
    <vehicle id="moto48" type="moto_motorcycle" depart="432.00" departLane="best" departSpeed="max">
        <route edges="top1B4 B4A4 A4left4" />
    </vehicle>
    <vehicle id="car721" type="car" depart="432.60" departLane="best" departSpeed="max">
        <route edges="left2A2 A2B2 B2C2 C2C1 C1B1" />
    </vehicle>
    <vehicle id="car722" type="car" depart="433.20" departLane="best" departSpeed="max">
        <route edges="bottom3D0 D0D1 D1E1 E1E2 E2D2" />
    </vehicle>
    <vehicle id="car723" type="car" depart="433.80" departLane="best" departSpeed="max">
        <route edges="D4D3 D3C3 C3B3 B3B4 B4top1" />
    </vehicle>
    <vehicle id="car724" type="car" depart="434.40" departLane="best" departSpeed="max">
        <route edges="bottom4E0 E0E1 E1E2 E2E3 E3D3 D3C3 C3B3 B3A3 A3left3" />
    </vehicle>
    <vehicle id="car725" type="car" depart="435.00" departLane="best" departSpeed="max">
        <route edges="bottom3D0 D0C0 C0B0 B0A0 A0A1 A1A2" />
    </vehicle>
    <vehicle id="bus29" type="bus_bus" depart="435.00" departLane="best" departSpeed="max">
        <route edges="B3C3 C3D3 D3E3 E3E2 E2E1 E1E0" />
    </vehicle>
    <vehicle id="car726" type="car" depart="435.60" departLane="best" departSpeed="max">
        <route edges="bottom2C0 C0D0 D0E0 E0bottom4" />
    </vehicle>
    <vehicle id="car727" type="car" depart="436.20" departLane="best" departSpeed="max">
        <route edges="D0D1 D1D2 D2D3 D3D4 D4E4 E4top4" />
    </vehicle>
    <vehicle id="car728" type="car" depart="436.80" departLane="best" departSpeed="max">
        <route edges="top4E4 E4E3 E3D3 D3C3 C3B3 B3B4 B4C4" />
    </vehicle>
    <vehicle id="car729" type="car" depart="437.40" departLane="best" departSpeed="max">
        <route edges="right2E2 E2D2 D2C2 C2B2 B2B1" />
    </vehicle>
    <vehicle id="car730" type="car" depart="438.00" departLane="best" departSpeed="max">
        <route edges="top2C4 C4C3 C3C2 C2C1 C1C0 C0D0 D0E0 E0bottom4" />
    </vehicle>
    <vehicle id="car731" type="car" depart="438.60" departLane="best" departSpeed="max">
        <route edges="bottom2C0 C0B0 B0A0 A0left0" />
    </vehicle>
    <vehicle id="car732" type="car" depart="439.20" departLane="best" departSpeed="max">
        <route edges="B3A3 A3A2 A2A1 A1B1 B1C1" />
    </vehicle>
    <vehicle id="car733" type="car" depart="439.80" departLane="best" departSpeed="max">
        <route edges="left0A0 A0B0 B0C0 C0C1 C1C2 C2C3 C3B3" />
    </vehicle>
    <vehicle id="car734" type="car" depart="440.40" departLane="best" departSpeed="max">
        <route edges="D2E2 E2E1 E1E0 E0D0 D0bottom3" />
    </vehicle>
    <vehicle id="car735" type="car" depart="441.00" departLane="best" departSpeed="max">
        <route edges="B4B3 B3C3 C3D3 D3E3 E3E4 E4top4" />
    </vehicle>
    <vehicle id="truck49" type="truck_truck" depart="441.00" departLane="best" departSpeed="max">
        <route edges="C3C2 C2D2 D2D3 D3D4 D4E4" />
    </vehicle>
    <vehicle id="moto49" type="moto_motorcycle" depart="441.00" departLane="best" departSpeed="max">
        <route edges="C2C3 C3B3 B3A3 A3A2 A2A1 A1A0 A0left0" />
    </vehicle>
    <vehicle id="car736" type="car" depart="441.60" departLane="best" departSpeed="max">
        <route edges="right0E0 E0D0 D0C0 C0B0 B0bottom1" />
    </vehicle>
    <vehicle id="car737" type="car" depart="442.20" departLane="best" departSpeed="max">
        <route edges="D3C3 C3C2 C2C1 C1D1 D1E1 E1right1" />
    </vehicle>
    <vehicle id="car738" type="car" depart="442.80" departLane="best" departSpeed="max">
        <route edges="bottom3D0 D0D1 D1D2 D2D3 D3D4 D4top3" />
    </vehicle>
    <vehicle id="car739" type="car" depart="443.40" departLane="best" departSpeed="max">
        <route edges="D4E4 E4E3 E3D3 D3D2" />
    </vehicle>
    <vehicle id="car740" type="car" depart="444.00" departLane="best" departSpeed="max">
        <route edges="top4E4 E4E3 E3E2 E2E1 E1E0 E0D0 D0D1" />
    </vehicle>
    <vehicle id="car741" type="car" depart="444.60" departLane="best" departSpeed="max">
        <route edges="right2E2 E2D2 D2D3 D3D4 D4top3" />
    </vehicle>
    <vehicle id="car742" type="car" depart="445.20" departLane="best" departSpeed="max">
        <route edges="left3A3 A3A2 A2A1 A1A0 A0bottom0" />
    </vehicle>
    <vehicle id="car743" type="car" depart="445.80" departLane="best" departSpeed="max">
        <route edges="bottom1B0 B0B1 B1B2 B2B3 B3B4 B4C4 C4D4 D4E4 E4right4" />
    </vehicle>
    <vehicle id="car744" type="car" depart="446.40" departLane="best" departSpeed="max">
        <route edges="right2E2 E2E1 E1E0 E0right0" />
    </vehicle>
    <vehicle id="car745" type="car" depart="447.00" departLane="best" departSpeed="max">
        <route edges="bottom4E0 E0E1 E1E2 E2E3 E3E4 E4D4 D4top3" />
    </vehicle>
    <vehicle id="car746" type="car" depart="447.60" departLane="best" departSpeed="max">
        <route edges="left0A0 A0A1 A1A2 A2A3 A3B3" />
    </vehicle>
    <vehicle id="car747" type="car" depart="448.20" departLane="best" departSpeed="max">
        <route edges="left1A1 A1B1 B1C1 C1D1 D1D0 D0bottom3" />
    </vehicle>
    <vehicle id="car748" type="car" depart="448.80" departLane="best" departSpeed="max">
        <route edges="right4E4 E4D4 D4C4 C4B4 B4A4 A4A3 A3A2 A2left2" />
    </vehicle>
    <vehicle id="car749" type="car" depart="449.40" departLane="best" departSpeed="max">
        <route edges="left3A3 A3A2 A2A1 A1A0 A0bottom0" />
    </vehicle>
    <vehicle id="car750" type="car" depart="450.00" departLane="best" departSpeed="max">
        <route edges="top3D4 D4D3 D3D2 D2D1 D1C1 C1B1 B1A1 A1left1" />
    </vehicle>
    <vehicle id="bus30" type="bus_bus" depart="450.00" departLane="best" departSpeed="max">
        <route edges="B1C1 C1C2 C2C3 C3C4 C4B4" />
    </vehicle>
    <vehicle id="truck50" type="truck_truck" depart="450.00" departLane="best" departSpeed="max">
        <route edges="bottom4E0 E0E1 E1D1 D1C1 C1B1 B1A1 A1A2" />
    </vehicle>
    <vehicle id="moto50" type="moto_motorcycle" depart="450.00" departLane="best" departSpeed="max">
        <route edges="left1A1 A1B1 B1B2 B2B3 B3B4" />
    </vehicle>
    <vehicle id="car751" type="car" depart="450.60" departLane="best" departSpeed="max">
        <route edges="E2E1 E1E0 E0right0" />
    </vehicle>
    <vehicle id="car752" type="car" depart="451.20" departLane="best" departSpeed="max">
        <route edges="top2C4 C4C3 C3C2 C2D2 D2E2 E2right2" />
    </vehicle>
    <vehicle id="car753" type="car" depart="451.80" departLane="best" departSpeed="max">
        <route edges="right0E0 E0D0 D0C0 C0B0 B0A0 A0left0" />
    </vehicle>
    <vehicle id="car754" type="car" depart="452.40" departLane="best" departSpeed="max">
        <route edges="bottom2C0 C0C1 C1B1 B1A1" />
    </vehicle>
    <vehicle id="car755" type="car" depart="453.00" departLane="best" departSpeed="max">
        <route edges="C0B0 B0B1 B1B2 B2B3 B3C3 C3D3 D3E3 E3right3" />
    </vehicle>
    <vehicle id="car756" type="car" depart="453.60" departLane="best" departSpeed="max">
        <route edges="right1E1 E1D1 D1D2 D2D3 D3D4 D4top3" />
    </vehicle>
    <vehicle id="car757" type="car" depart="454.20" departLane="best" departSpeed="max">
        <route edges="left2A2 A2B2 B2C2 C2D2 D2D3 D3D4 D4C4" />
    </vehicle>
    <vehicle id="car758" type="car" depart="454.80" departLane="best" departSpeed="max">
        <route edges="left0A0 A0A1 A1A2 A2A3 A3left3" />
    </vehicle>
    <vehicle id="car759" type="car" depart="455.40" departLane="best" departSpeed="max">
        <route edges="C3C4 C4top2" />
    </vehicle>
    <vehicle id="car760" type="car" depart="456.00" departLane="best" departSpeed="max">
        <route edges="C2C3 C3C4 C4D4 D4E4 E4top4" />
    </vehicle>
    <vehicle id="car761" type="car" depart="456.60" departLane="best" departSpeed="max">
        <route edges="D1D0 D0C0 C0B0 B0bottom1" />
    </vehicle>
    <vehicle id="car762" type="car" depart="457.20" departLane="best" departSpeed="max">
        <route edges="C1D1 D1D2 D2D3 D3D4 D4E4" />
    </vehicle>
    <vehicle id="car763" type="car" depart="457.80" departLane="best" departSpeed="max">
        <route edges="D2D1 D1C1 C1B1 B1B2 B2B3" />
    </vehicle>
    <vehicle id="car764" type="car" depart="458.40" departLane="best" departSpeed="max">
        <route edges="top2C4 C4C3 C3C2 C2C1 C1C0 C0D0 D0E0 E0right0" />
    </vehicle>
    <vehicle id="car765" type="car" depart="459.00" departLane="best" departSpeed="max">
        <route edges="D0C0 C0B0 B0A0 A0A1 A1A2 A2A3" />
    </vehicle>
    <vehicle id="truck51" type="truck_truck" depart="459.00" departLane="best" departSpeed="max">
        <route edges="B3B2 B2C2 C2D2 D2D3 D3D4 D4E4 E4E3" />
    </vehicle>
    <vehicle id="moto51" type="moto_motorcycle" depart="459.00" departLane="best" departSpeed="max">
        <route edges="left2A2 A2B2 B2C2 C2D2 D2D1 D1E1 E1E2" />
    </vehicle>
    <vehicle id="car766" type="car" depart="459.60" departLane="best" departSpeed="max">
        <route edges="top4E4 E4E3 E3E2 E2E1 E1right1" />
    </vehicle>
    <vehicle id="car767" type="car" depart="460.20" departLane="best" departSpeed="max">
        <route edges="top3D4 D4D3 D3D2 D2E2 E2E1 E1D1" />
    </vehicle>
    <vehicle id="car768" type="car" depart="460.80" departLane="best" departSpeed="max">
        <route edges="D1C1 C1B1 B1B0 B0bottom1" />
    </vehicle>
    <vehicle id="car769" type="car" depart="461.40" departLane="best" departSpeed="max">
        <route edges="left4A4 A4A3 A3A2 A2B2 B2B3" />
    </vehicle>
    <vehicle id="car770" type="car" depart="462.00" departLane="best" departSpeed="max">
        <route edges="E4E3 E3D3 D3C3 C3B3 B3A3 A3A4 A4top0" />
    </vehicle>
    <vehicle id="car771" type="car" depart="462.60" departLane="best" departSpeed="max">
        <route edges="bottom1B0 B0B1 B1B2 B2B3 B3B4 B4A4 A4A3" />
    </vehicle>
    <vehicle id="car772" type="car" depart="463.20" departLane="best" departSpeed="max">
        <route edges="bottom3D0 D0D1 D1D2 D2D3 D3E3 E3right3" />
    </vehicle>
    <vehicle id="car773" type="car" depart="463.80" departLane="best" departSpeed="max">
        <route edges="left4A4 A4A3 A3A2 A2left2" />
    </vehicle>
    <vehicle id="car774" type="car" depart="464.40" departLane="best" departSpeed="max">
        <route edges="left1A1 A1B1 B1C1 C1C0 C0D0 D0D1" />
    </vehicle>
    <vehicle id="car775" type="car" depart="465.00" departLane="best" departSpeed="max">
        <route edges="bottom3D0 D0D1 D1D2" />
    </vehicle>
    <vehicle id="bus31" type="bus_bus" depart="465.00" departLane="best" departSpeed="max">
        <route edges="E4E3 E3E2 E2E1 E1E0 E0D0 D0C0 C0B0 B0A0 A0bottom0" />
    </vehicle>
    <vehicle id="car776" type="car" depart="465.60" departLane="best" departSpeed="max">
        <route edges="A3A4 A4B4 B4top1" />
    </vehicle>
    <vehicle id="car777" type="car" depart="466.20" departLane="best" departSpeed="max">
        <route edges="left4A4 A4A3 A3A2 A2A1 A1left1" />
    </vehicle>
    <vehicle id="car778" type="car" depart="466.80" departLane="best" departSpeed="max">
        <route edges="right1E1 E1D1 D1C1 C1B1 B1B0 B0A0 A0A1" />
    </vehicle>
    <vehicle id="car779" type="car" depart="467.40" departLane="best" departSpeed="max">
        <route edges="bottom3D0 D0D1 D1D2 D2D3 D3E3 E3right3" />
    </vehicle>
    <vehicle id="car780" type="car" depart="468.00" departLane="best" departSpeed="max">
        <route edges="E2E1 E1D1 D1D2 D2D3 D3E3 E3E4 E4D4" />
    </vehicle>
    <vehicle id="truck52" type="truck_truck" depart="468.00" departLane="best" departSpeed="max">
        <route edges="C3D3 D3D4 D4C4 C4B4 B4A4 A4left4" />
    </vehicle>
    <vehicle id="moto52" type="moto_motorcycle" depart="468.00" departLane="best" departSpeed="max">
        <route edges="top2C4 C4C3 C3C2 C2D2 D2E2 E2E1 E1D1" />
    </vehicle>
    <vehicle id="car781" type="car" depart="468.60" departLane="best" departSpeed="max">
        <route edges="top0A4 A4A3 A3A2 A2A1 A1B1 B1C1 C1C0" />
    </vehicle>
    <vehicle id="car782" type="car" depart="469.20" departLane="best" departSpeed="max">
        <route edges="C1C0 C0D0 D0E0 E0E1 E1E2 E2E3 E3E4 E4right4" />
    </vehicle>
    <vehicle id="car783" type="car" depart="469.80" departLane="best" departSpeed="max">
        <route edges="top1B4 B4B3 B3B2 B2B1 B1A1 A1left1" />
    </vehicle>
    <vehicle id="car784" type="car" depart="470.40" departLane="best" departSpeed="max">
        <route edges="bottom4E0 E0E1 E1E2 E2E3 E3E4 E4D4 D4C4 C4B4" />
    </vehicle>
    <vehicle id="car785" type="car" depart="471.00" departLane="best" departSpeed="max">
        <route edges="right0E0 E0E1 E1E2 E2E3 E3E4 E4D4" />
    </vehicle>
    <vehicle id="car786" type="car" depart="471.60" departLane="best" departSpeed="max">
        <route edges="top1B4 B4B3 B3A3 A3left3" />
    </vehicle>
    <vehicle id="car787" type="car" depart="472.20" departLane="best" departSpeed="max">
        <route edges="top0A4 A4A3 A3left3" />
    </vehicle>
    <vehicle id="car788" type="car" depart="472.80" departLane="best" departSpeed="max">
        <route edges="top2C4 C4D4 D4E4 E4top4" />
    </vehicle>
    <vehicle id="car789" type="car" depart="473.40" departLane="best" departSpeed="max">
        <route edges="E1E2 E2D2 D2C2 C2C1" />
    </vehicle>
    <vehicle id="car790" type="car" depart="474.00" departLane="best" departSpeed="max">
        <route edges="top2C4 C4D4 D4E4 E4right4" />
    </vehicle>
    <vehicle id="car791" type="car" depart="474.60" departLane="best" departSpeed="max">
        <route edges="top2C4 C4C3 C3C2 C2D2 D2E2 E2right2" />
    </vehicle>
    <vehicle id="car792" type="car" depart="475.20" departLane="best" departSpeed="max">
        <route edges="A0B0 B0C0 C0C1 C1C2 C2C3 C3C4 C4top2" />
    </vehicle>
    <vehicle id="car793" type="car" depart="475.80" departLane="best" departSpeed="max">
        <route edges="B1C1 C1D1 D1E1 E1E2 E2E3 E3E4 E4top4" />
    </vehicle>
    <vehicle id="car794" type="car" depart="476.40" departLane="best" departSpeed="max">
        <route edges="D0E0 E0E1 E1E2 E2E3 E3E4 E4top4" />
    </vehicle>
    <vehicle id="car795" type="car" depart="477.00" departLane="best" departSpeed="max">
        <route edges="bottom3D0 D0D1 D1D2 D2C2 C2B2" />
    </vehicle>
    <vehicle id="truck53" type="truck_truck" depart="477.00" departLane="best" departSpeed="max">
        <route edges="left0A0 A0B0 B0C0 C0C1 C1C2 C2C3 C3C4" />
    </vehicle>
    <vehicle id="moto53" type="moto_motorcycle" depart="477.00" departLane="best" departSpeed="max">
        <route edges="right4E4 E4D4 D4C4 C4B4 B4A4" />
    </vehicle>
    <vehicle id="car796" type="car" depart="477.60" departLane="best" departSpeed="max">
        <route edges="top2C4 C4C3 C3C2 C2D2 D2E2 E2E1" />
    </vehicle>
    <vehicle id="car797" type="car" depart="478.20" departLane="best" departSpeed="max">
        <route edges="bottom0A0 A0A1 A1A2 A2A3 A3left3" />
    </vehicle>
    <vehicle id="car798" type="car" depart="478.80" departLane="best" departSpeed="max">
        <route edges="B2A2 A2A3 A3A4" />
    </vehicle>
    <vehicle id="car799" type="car" depart="479.40" departLane="best" departSpeed="max">
        <route edges="bottom0A0 A0A1 A1A2 A2A3 A3A4 A4top0" />
    </vehicle>
    <vehicle id="car800" type="car" depart="480.00" departLane="best" departSpeed="max">
        <route edges="right2E2 E2D2 D2C2 C2C3 C3C4 C4top2" />
    </vehicle>
    <vehicle id="bus32" type="bus_bus" depart="480.00" departLane="best" departSpeed="max">
        <route edges="A0A1 A1A2 A2A3 A3B3 B3C3 C3D3 D3E3 E3E4" />
    </vehicle>
    <vehicle id="car801" type="car" depart="480.60" departLane="best" departSpeed="max">
        <route edges="right1E1 E1D1 D1C1 C1B1 B1A1 A1A2 A2A3 A3left3" />
    </vehicle>
    <vehicle id="car802" type="car" depart="481.20" departLane="best" departSpeed="max">
        <route edges="right4E4 E4E3 E3E2" />
    </vehicle>
    <vehicle id="car803" type="car" depart="481.80" departLane="best" departSpeed="max">
        <route edges="right3E3 E3D3 D3C3 C3B3" />
    </vehicle>
    <vehicle id="car804" type="car" depart="482.40" departLane="best" departSpeed="max">
        <route edges="B0C0 C0D0 D0D1 D1D2 D2D3 D3C3" />
    </vehicle>
    <vehicle id="car805" type="car" depart="483.00" departLane="best" departSpeed="max">
        <route edges="C0D0 D0D1 D1D2 D2C2 C2B2 B2A2 A2left2" />
    </vehicle>
    <vehicle id="car806" type="car" depart="483.60" departLane="best" departSpeed="max">
        <route edges="D2D3 D3D4 D4C4 C4B4 B4A4 A4top0" />
    </vehicle>
    <vehicle id="car807" type="car" depart="484.20" departLane="best" departSpeed="max">
        <route edges="C4B4 B4A4 A4left4" />
    </vehicle>
    <vehicle id="car808" type="car" depart="484.80" departLane="best" departSpeed="max">
        <route edges="right1E1 E1E2 E2E3 E3E4 E4right4" />
    </vehicle>
    <vehicle id="car809" type="car" depart="485.40" departLane="best" departSpeed="max">
        <route edges="D1D2 D2D3 D3D4 D4top3" />
    </vehicle>
    <vehicle id="car810" type="car" depart="486.00" departLane="best" departSpeed="max">
        <route edges="A1A0 A0B0 B0C0 C0C1 C1C2 C2D2 D2D1" />
    </vehicle>
    <vehicle id="truck54" type="truck_truck" depart="486.00" departLane="best" departSpeed="max">
        <route edges="D2D1 D1C1 C1B1 B1B2" />
    </vehicle>
    <vehicle id="moto54" type="moto_motorcycle" depart="486.00" departLane="best" departSpeed="max">
        <route edges="A3A4 A4B4 B4C4 C4D4 D4E4 E4E3 E3E2 E2E1 E1E0 E0bottom4" />
    </vehicle>
    <vehicle id="car811" type="car" depart="486.60" departLane="best" departSpeed="max">
        <route edges="left3A3 A3A2 A2A1 A1A0 A0left0" />
    </vehicle>
    <vehicle id="car812" type="car" depart="487.20" departLane="best" departSpeed="max">
        <route edges="B2B1 B1B0 B0bottom1" />
    </vehicle>
    <vehicle id="car813" type="car" depart="487.80" departLane="best" departSpeed="max">
        <route edges="E2D2 D2C2 C2C3" />
    </vehicle>
    <vehicle id="car814" type="car" depart="488.40" departLane="best" departSpeed="max">
        <route edges="top1B4 B4C4 C4D4 D4E4" />
    </vehicle>
    <vehicle id="car815" type="car" depart="489.00" departLane="best" departSpeed="max">
        <route edges="D1E1 E1E2 E2D2 D2C2 C2B2 B2A2 A2A3" />
    </vehicle>
    <vehicle id="car816" type="car" depart="489.60" departLane="best" departSpeed="max">
        <route edges="top1B4 B4B3 B3B2 B2B1 B1B0 B0bottom1" />
    </vehicle>
    <vehicle id="car817" type="car" depart="490.20" departLane="best" departSpeed="max">
        <route edges="left1A1 A1A2 A2A3 A3A4 A4left4" />
    </vehicle>
    <vehicle id="car818" type="car" depart="490.80" departLane="best" departSpeed="max">
        <route edges="B3A3 A3A2 A2left2" />
    </vehicle>
    <vehicle id="car819" type="car" depart="491.40" departLane="best" departSpeed="max">
        <route edges="right0E0 E0D0 D0bottom3" />
    </vehicle>
    <vehicle id="car820" type="car" depart="492.00" departLane="best" departSpeed="max">
        <route edges="E2E3 E3D3 D3C3 C3C4 C4D4" />
    </vehicle>
    <vehicle id="car821" type="car" depart="492.60" departLane="best" departSpeed="max">
        <route edges="bottom0A0 A0A1 A1A2 A2A3 A3B3 B3C3 C3C4 C4B4" />
    </vehicle>
    <vehicle id="car822" type="car" depart="493.20" departLane="best" departSpeed="max">
        <route edges="left2A2 A2A3 A3A4 A4left4" />
    </vehicle>
    <vehicle id="car823" type="car" depart="493.80" departLane="best" departSpeed="max">
        <route edges="C3C4 C4D4 D4E4 E4E3 E3E2 E2E1 E1E0 E0bottom4" />
    </vehicle>
    <vehicle id="car824" type="car" depart="494.40" departLane="best" departSpeed="max">
        <route edges="top0A4 A4A3 A3A2 A2A1 A1B1" />
    </vehicle>
    <vehicle id="car825" type="car" depart="495.00" departLane="best" departSpeed="max">
        <route edges="bottom0A0 A0A1 A1A2 A2A3 A3A4 A4B4 B4C4 C4D4 D4E4" />
    </vehicle>
    <vehicle id="bus33" type="bus_bus" depart="495.00" departLane="best" departSpeed="max">
        <route edges="top4E4 E4E3 E3D3 D3C3 C3B3 B3A3 A3A2 A2B2" />
    </vehicle>
    <vehicle id="truck55" type="truck_truck" depart="495.00" departLane="best" departSpeed="max">
        <route edges="bottom1B0 B0B1 B1B2 B2B3 B3C3 C3D3 D3E3 E3right3" />
    </vehicle>
    <vehicle id="moto55" type="moto_motorcycle" depart="495.00" departLane="best" departSpeed="max">
        <route edges="top4E4 E4E3 E3E2 E2E1 E1E0 E0D0 D0C0 C0bottom2" />
    </vehicle>
    <vehicle id="car826" type="car" depart="495.60" departLane="best" departSpeed="max">
        <route edges="B0B1 B1B2 B2B3 B3B4 B4C4 C4top2" />
    </vehicle>
    <vehicle id="car827" type="car" depart="496.20" departLane="best" departSpeed="max">
        <route edges="A4A3 A3B3 B3C3 C3C4 C4D4" />
    </vehicle>
    <vehicle id="car828" type="car" depart="496.80" departLane="best" departSpeed="max">
        <route edges="bottom2C0 C0C1 C1C2 C2C3 C3C4 C4top2" />
    </vehicle>
    <vehicle id="car829" type="car" depart="497.40" departLane="best" departSpeed="max">
        <route edges="B3B4 B4C4 C4C3 C3C2 C2B2 B2B1 B1C1" />
    </vehicle>
    <vehicle id="car830" type="car" depart="498.00" departLane="best" departSpeed="max">
        <route edges="bottom2C0 C0C1 C1C2 C2B2 B2A2 A2A1" />
    </vehicle>
    <vehicle id="car831" type="car" depart="498.60" departLane="best" departSpeed="max">
        <route edges="B1A1 A1A2 A2B2 B2C2 C2D2" />
    </vehicle>
    <vehicle id="car832" type="car" depart="499.20" departLane="best" departSpeed="max">
        <route edges="right3E3 E3D3 D3C3 C3C2 C2C1 C1C0 C0bottom2" />
    </vehicle>
    <vehicle id="car833" type="car" depart="499.80" departLane="best" departSpeed="max">
        <route edges="A3B3 B3C3 C3C2 C2C1 C1C0 C0bottom2" />
    </vehicle>
    <vehicle id="car834" type="car" depart="500.40" departLane="best" departSpeed="max">
        <route edges="right3E3 E3D3 D3D4 D4top3" />
    </vehicle>
    <vehicle id="car835" type="car" depart="501.00" departLane="best" departSpeed="max">
        <route edges="right0E0 E0D0 D0C0" />
    </vehicle>
    <vehicle id="car836" type="car" depart="501.60" departLane="best" departSpeed="max">
        <route edges="A4A3 A3B3 B3C3 C3D3 D3E3 E3E4 E4top4" />
    </vehicle>
    <vehicle id="car837" type="car" depart="502.20" departLane="best" departSpeed="max">
        <route edges="top2C4 C4C3 C3C2 C2C1 C1B1 B1A1 A1A0" />
    </vehicle>
    <vehicle id="car838" type="car" depart="502.80" departLane="best" departSpeed="max">
        <route edges="top2C4 C4C3 C3C2 C2C1 C1C0 C0B0 B0A0 A0bottom0" />
    </vehicle>
    <vehicle id="car839" type="car" depart="503.40" departLane="best" departSpeed="max">
        <route edges="E2E1 E1E0 E0bottom4" />
    </vehicle>
    <vehicle id="car840" type="car" depart="504.00" departLane="best" departSpeed="max">
        <route edges="right1E1 E1E2 E2E3 E3E4 E4top4" />
    </vehicle>
    <vehicle id="truck56" type="truck_truck" depart="504.00" departLane="best" departSpeed="max">
        <route edges="B0B1 B1B2 B2B3 B3C3 C3D3 D3E3 E3right3" />
    </vehicle>
    <vehicle id="moto56" type="moto_motorcycle" depart="504.00" departLane="best" departSpeed="max">
        <route edges="A4A3 A3B3 B3B2" />
    </vehicle>
    <vehicle id="car841" type="car" depart="504.60" departLane="best" departSpeed="max">
        <route edges="left2A2 A2B2 B2B3 B3B4 B4top1" />
    </vehicle>
    <vehicle id="car842" type="car" depart="505.20" departLane="best" departSpeed="max">
        <route edges="top4E4 E4D4 D4C4 C4B4 B4A4" />
    </vehicle>
    <vehicle id="car843" type="car" depart="505.80" departLane="best" departSpeed="max">
        <route edges="top0A4 A4A3 A3B3 B3C3 C3D3 D3E3 E3right3" />
    </vehicle>
    <vehicle id="car844" type="car" depart="506.40" departLane="best" departSpeed="max">
        <route edges="E0D0 D0D1 D1D2 D2D3 D3D4" />
    </vehicle>
    <vehicle id="car845" type="car" depart="507.00" departLane="best" departSpeed="max">
        <route edges="left2A2 A2A3 A3A4 A4B4 B4C4 C4C3" />
    </vehicle>
    <vehicle id="car846" type="car" depart="507.60" departLane="best" departSpeed="max">
        <route edges="left2A2 A2B2 B2B3" />
    </vehicle>
    <vehicle id="car847" type="car" depart="508.20" departLane="best" departSpeed="max">
        <route edges="C0C1 C1C2 C2C3 C3C4 C4B4" />
    </vehicle>
    <vehicle id="car848" type="car" depart="508.80" departLane="best" departSpeed="max">
        <route edges="bottom3D0 D0D1 D1D2 D2D3 D3D4 D4top3" />
    </vehicle>
    <vehicle id="car849" type="car" depart="509.40" departLane="best" departSpeed="max">
        <route edges="C2C3 C3B3 B3B2 B2B1 B1B0 B0A0 A0A1" />
    </vehicle>
    <vehicle id="car850" type="car" depart="510.00" departLane="best" departSpeed="max">
        <route edges="A1B1 B1B0 B0bottom1" />
    </vehicle>
    <vehicle id="bus34" type="bus_bus" depart="510.00" departLane="best" departSpeed="max">
        <route edges="right0E0 E0E1 E1E2 E2E3 E3E4 E4top4" />
    </vehicle>
    <vehicle id="car851" type="car" depart="510.60" departLane="best" departSpeed="max">
        <route edges="left3A3 A3B3 B3C3 C3C4 C4D4" />
    </vehicle>
    <vehicle id="car852" type="car" depart="511.20" departLane="best" departSpeed="max">
        <route edges="bottom3D0 D0D1 D1E1 E1right1" />
    </vehicle>
    <vehicle id="car853" type="car" depart="511.80" departLane="best" departSpeed="max">
        <route edges="D0C0 C0C1 C1C2 C2C3 C3D3 D3E3 E3E4 E4D4" />
    </vehicle>
    <vehicle id="car854" type="car" depart="512.40" departLane="best" departSpeed="max">
        <route edges="right0E0 E0D0 D0C0 C0B0 B0B1 B1B2 B2A2 A2A1" />
    </vehicle>
    <vehicle id="car855" type="car" depart="513.00" departLane="best" departSpeed="max">
        <route edges="right3E3 E3D3 D3C3 C3B3 B3B4 B4top1" />
    </vehicle>
    <vehicle id="truck57" type="truck_truck" depart="513.00" departLane="best" departSpeed="max">
        <route edges="right2E2 E2D2 D2C2 C2B2 B2B3 B3B4 B4A4" />
    </vehicle>
    <vehicle id="moto57" type="moto_motorcycle" depart="513.00" departLane="best" departSpeed="max">
        <route edges="left4A4 A4A3 A3A2 A2A1 A1B1" />
    </vehicle>
    <vehicle id="car856" type="car" depart="513.60" departLane="best" departSpeed="max">
        <route edges="A1A0 A0B0 B0B1 B1B2 B2B3 B3A3 A3A4 A4B4" />
    </vehicle>
    <vehicle id="car857" type="car" depart="514.20" departLane="best" departSpeed="max">
        <route edges="B1B2 B2A2 A2A1 A1A0 A0bottom0" />
    </vehicle>
    <vehicle id="car858" type="car" depart="514.80" departLane="best" departSpeed="max">
        <route edges="left0A0 A0B0 B0C0 C0D0 D0D1 D1D2 D2D3 D3D4 D4E4" />
    </vehicle>
    <vehicle id="car859" type="car" depart="515.40" departLane="best" departSpeed="max">
        <route edges="A3A2 A2A1 A1A0 A0B0 B0C0 C0D0 D0E0 E0E1" />
    </vehicle>
    <vehicle id="car860" type="car" depart="516.00" departLane="best" departSpeed="max">
        <route edges="E2D2 D2C2 C2B2 B2A2 A2A3 A3A4 A4left4" />
    </vehicle>
    <vehicle id="car861" type="car" depart="516.60" departLane="best" departSpeed="max">
        <route edges="C2C1 C1D1 D1E1 E1E2 E2right2" />
    </vehicle>
    <vehicle id="car862" type="car" depart="517.20" departLane="best" departSpeed="max">
        <route edges="A3B3 B3B2 B2C2 C2C3" />
    </vehicle>
    <vehicle id="car863" type="car" depart="517.80" departLane="best" departSpeed="max">
        <route edges="right0E0 E0D0 D0C0 C0C1 C1B1 B1B0" />
    </vehicle>
    <vehicle id="car864" type="car" depart="518.40" departLane="best" departSpeed="max">
        <route edges="left0A0 A0B0 B0C0 C0C1 C1C2 C2C3 C3D3 D3D2" />
    </vehicle>
    <vehicle id="car865" type="car" depart="519.00" departLane="best" departSpeed="max">
        <route edges="D2D1 D1D0 D0C0 C0B0 B0bottom1" />
    </vehicle>
    <vehicle id="car866" type="car" depart="519.60" departLane="best" departSpeed="max">
        <route edges="B3B2 B2C2 C2D2 D2D3" />
    </vehicle>
    <vehicle id="car867" type="car" depart="520.20" departLane="best" departSpeed="max">
        <route edges="C2C1 C1C0 C0B0 B0bottom1" />
    </vehicle>
    <vehicle id="car868" type="car" depart="520.80" departLane="best" departSpeed="max">
        <route edges="A3B3 B3C3 C3D3 D3E3 E3E4 E4right4" />
    </vehicle>
    <vehicle id="car869" type="car" depart="521.40" departLane="best" departSpeed="max">
        <route edges="top0A4 A4A3 A3B3 B3C3 C3D3 D3E3 E3right3" />
    </vehicle>
    <vehicle id="car870" type="car" depart="522.00" departLane="best" departSpeed="max">
        <route edges="left1A1 A1B1 B1C1 C1C0 C0B0" />
    </vehicle>
    <vehicle id="truck58" type="truck_truck" depart="522.00" departLane="best" departSpeed="max">
        <route edges="top3D4 D4D3 D3D2 D2D1 D1D0 D0E0 E0E1" />
    </vehicle>
    <vehicle id="moto58" type="moto_motorcycle" depart="522.00" departLane="best" departSpeed="max">
        <route edges="bottom3D0 D0D1 D1D2 D2D3 D3D4 D4C4 C4B4 B4B3" />
    </vehicle>
    <vehicle id="car871" type="car" depart="522.60" departLane="best" departSpeed="max">
        <route edges="bottom1B0 B0B1 B1B2 B2B3 B3B4 B4C4 C4D4 D4E4 E4top4" />
    </vehicle>
    <vehicle id="car872" type="car" depart="523.20" departLane="best" departSpeed="max">
        <route edges="top2C4 C4D4 D4D3 D3C3" />
    </vehicle>
    <vehicle id="car873" type="car" depart="523.80" departLane="best" departSpeed="max">
        <route edges="right2E2 E2D2 D2C2 C2B2 B2B1 B1B0" />
    </vehicle>
    <vehicle id="car874" type="car" depart="524.40" departLane="best" departSpeed="max">
        <route edges="E2E3 E3D3 D3C3 C3B3 B3A3 A3A2 A2left2" />
    </vehicle>
    <vehicle id="car875" type="car" depart="525.00" departLane="best" departSpeed="max">
        <route edges="bottom1B0 B0B1 B1C1 C1D1 D1E1 E1E2 E2D2" />
    </vehicle>
    <vehicle id="bus35" type="bus_bus" depart="525.00" departLane="best" departSpeed="max">
        <route edges="top1B4 B4B3 B3B2 B2C2 C2D2 D2E2 E2right2" />
    </vehicle>
    <vehicle id="car876" type="car" depart="525.60" departLane="best" departSpeed="max">
        <route edges="D1D2 D2D3 D3D4 D4top3" />
    </vehicle>
    <vehicle id="car877" type="car" depart="526.20" departLane="best" departSpeed="max">
        <route edges="bottom4E0 E0E1 E1E2 E2E3 E3E4 E4right4" />
    </vehicle>
    <vehicle id="car878" type="car" depart="526.80" departLane="best" departSpeed="max">
        <route edges="bottom4E0 E0E1 E1E2 E2D2 D2C2 C2B2 B2A2 A2left2" />
    </vehicle>
    <vehicle id="car879" type="car" depart="527.40" departLane="best" departSpeed="max">
        <route edges="C3C2 C2B2 B2B3 B3B4 B4A4 A4A3" />
    </vehicle>
    <vehicle id="car880" type="car" depart="528.00" departLane="best" departSpeed="max">
        <route edges="left2A2 A2B2 B2C2 C2D2 D2E2 E2E3 E3right3" />
    </vehicle>
    <vehicle id="car881" type="car" depart="528.60" departLane="best" departSpeed="max">
        <route edges="right4E4 E4D4 D4C4 C4B4 B4A4 A4A3 A3A2 A2A1 A1left1" />
    </vehicle>
    <vehicle id="car882" type="car" depart="529.20" departLane="best" departSpeed="max">
        <route edges="right0E0 E0D0 D0C0 C0B0 B0A0 A0A1 A1A2 A2A3 A3left3" />
    </vehicle>
    <vehicle id="car883" type="car" depart="529.80" departLane="best" departSpeed="max">
        <route edges="C4D4 D4D3 D3D2" />
    </vehicle>
    <vehicle id="car884" type="car" depart="530.40" departLane="best" departSpeed="max">
        <route edges="left0A0 A0B0 B0C0 C0D0 D0E0 E0E1 E1E2 E2right2" />
    </vehicle>
    <vehicle id="car885" type="car" depart="531.00" departLane="best" departSpeed="max">
        <route edges="C0D0 D0E0 E0bottom4" />
    </vehicle>
    <vehicle id="truck59" type="truck_truck" depart="531.00" departLane="best" departSpeed="max">
        <route edges="left3A3 A3B3 B3C3 C3C2 C2C1 C1C0 C0bottom2" />
    </vehicle>
    <vehicle id="moto59" type="moto_motorcycle" depart="531.00" departLane="best" departSpeed="max">
        <route edges="C2C1 C1B1 B1B2 B2B3 B3B4 B4top1" />
    </vehicle>
    <vehicle id="car886" type="car" depart="531.60" departLane="best" departSpeed="max">
        <route edges="right0E0 E0D0 D0C0 C0C1 C1C2 C2C3 C3C4 C4top2" />
    </vehicle>
    <vehicle id="car887" type="car" depart="532.20" departLane="best" departSpeed="max">
        <route edges="bottom1B0 B0B1 B1B2 B2C2 C2D2 D2E2 E2right2" />
    </vehicle>
    <vehicle id="car888" type="car" depart="532.80" departLane="best" departSpeed="max">
        <route edges="D2E2 E2E3 E3E4 E4right4" />
    </vehicle>
    <vehicle id="car889" type="car" depart="533.40" departLane="best" departSpeed="max">
        <route edges="A1A0 A0B0 B0C0 C0D0 D0E0 E0E1 E1E2 E2E3 E3E4 E4D4" />
    </vehicle>
    <vehicle id="car890" type="car" depart="534.00" departLane="best" departSpeed="max">
        <route edges="top3D4 D4D3 D3D2 D2C2 C2B2 B2A2 A2A3" />
    </vehicle>
    <vehicle id="car891" type="car" depart="534.60" departLane="best" departSpeed="max">
        <route edges="top4E4 E4E3 E3E2 E2E1 E1D1 D1C1 C1C2" />
    </vehicle>
    <vehicle id="car892" type="car" depart="535.20" departLane="best" departSpeed="max">
        <route edges="C3C2 C2C1 C1C0 C0D0 D0bottom3" />
    </vehicle>
    <vehicle id="car893" type="car" depart="535.80" departLane="best" departSpeed="max">
        <route edges="C1C2 C2C3 C3D3 D3E3 E3right3" />
    </vehicle>
    <vehicle id="car894" type="car" depart="536.40" departLane="best" departSpeed="max">
        <route edges="bottom3D0 D0E0 E0right0" />
    </vehicle>
    <vehicle id="car895" type="car" depart="537.00" departLane="best" departSpeed="max">
        <route edges="E0E1 E1E2 E2E3 E3E4 E4D4 D4C4 C4B4" />
    </vehicle>
    <vehicle id="car896" type="car" depart="537.60" departLane="best" departSpeed="max">
        <route edges="D4C4 C4B4 B4A4 A4top0" />
    </vehicle>
    <vehicle id="car897" type="car" depart="538.20" departLane="best" departSpeed="max">
        <route edges="bottom2C0 C0B0 B0B1 B1B2 B2C2 C2C1" />
    </vehicle>
    <vehicle id="car898" type="car" depart="538.80" departLane="best" departSpeed="max">
        <route edges="B1B0 B0C0 C0D0 D0E0 E0E1 E1E2 E2E3 E3E4 E4top4" />
    </vehicle>
    <vehicle id="car899" type="car" depart="539.40" departLane="best" departSpeed="max">
        <route edges="bottom0A0 A0A1 A1B1 B1C1 C1D1 D1E1 E1right1" />
    </vehicle>
    <vehicle id="car900" type="car" depart="540.00" departLane="best" departSpeed="max">
        <route edges="E2E3 E3E4 E4D4 D4C4 C4top2" />
    </vehicle>
    <vehicle id="bus36" type="bus_bus" depart="540.00" departLane="best" departSpeed="max">
        <route edges="D3C3 C3C4 C4D4 D4top3" />
    </vehicle>
    <vehicle id="truck60" type="truck_truck" depart="540.00" departLane="best" departSpeed="max">
        <route edges="C2C1 C1D1 D1D2 D2D3 D3D4 D4C4" />
    </vehicle>
    <vehicle id="moto60" type="moto_motorcycle" depart="540.00" departLane="best" departSpeed="max">
        <route edges="right0E0 E0D0 D0D1 D1D2 D2D3 D3C3" />
    </vehicle>
    <vehicle id="car901" type="car" depart="540.60" departLane="best" departSpeed="max">
        <route edges="C2C1 C1B1 B1A1 A1A2 A2left2" />
    </vehicle>
    <vehicle id="car902" type="car" depart="541.20" departLane="best" departSpeed="max">
        <route edges="bottom4E0 E0E1 E1E2 E2E3 E3E4 E4D4 D4C4 C4B4 B4top1" />
    </vehicle>
    <vehicle id="car903" type="car" depart="541.80" departLane="best" departSpeed="max">
        <route edges="B3C3 C3C2 C2B2 B2B1 B1C1" />
    </vehicle>
    <vehicle id="car904" type="car" depart="542.40" departLane="best" departSpeed="max">
        <route edges="bottom1B0 B0B1 B1B2 B2C2 C2D2 D2D1" />
    </vehicle>
    <vehicle id="car905" type="car" depart="543.00" departLane="best" departSpeed="max">
        <route edges="left3A3 A3A4 A4top0" />
    </vehicle>
    <vehicle id="car906" type="car" depart="543.60" departLane="best" departSpeed="max">
        <route edges="left2A2 A2A3 A3B3 B3C3 C3C2 C2B2" />
    </vehicle>
    <vehicle id="car907" type="car" depart="544.20" departLane="best" departSpeed="max">
        <route edges="B4C4 C4D4 D4E4 E4E3 E3E2 E2E1 E1E0 E0right0" />
    </vehicle>
    <vehicle id="car908" type="car" depart="544.80" departLane="best" departSpeed="max">
        <route edges="B4C4 C4D4 D4top3" />
    </vehicle>
    <vehicle id="car909" type="car" depart="545.40" departLane="best" departSpeed="max">
        <route edges="bottom1B0 B0B1 B1B2 B2B3 B3C3 C3D3 D3E3 E3right3" />
    </vehicle>
    <vehicle id="car910" type="car" depart="546.00" departLane="best" departSpeed="max">
        <route edges="bottom3D0 D0D1 D1E1" />
    </vehicle>
    <vehicle id="car911" type="car" depart="546.60" departLane="best" departSpeed="max">
        <route edges="A3B3 B3B2 B2B1 B1B0 B0A0 A0bottom0" />
    </vehicle>
    <vehicle id="car912" type="car" depart="547.20" departLane="best" departSpeed="max">
        <route edges="left3A3 A3B3 B3C3 C3D3 D3E3 E3E2 E2E1 E1E0 E0bottom4" />
    </vehicle>
    <vehicle id="car913" type="car" depart="547.80" departLane="best" departSpeed="max">
        <route edges="C2D2 D2D3 D3D4 D4top3" />
    </vehicle>
    <vehicle id="car914" type="car" depart="548.40" departLane="best" departSpeed="max">
        <route edges="A0B0 B0C0 C0C1 C1C2 C2D2" />
    </vehicle>
    <vehicle id="car915" type="car" depart="549.00" departLane="best" departSpeed="max">
        <route edges="left3A3 A3B3 B3C3 C3D3 D3D2 D2D1 D1D0 D0bottom3" />
    </vehicle>
    <vehicle id="truck61" type="truck_truck" depart="549.00" departLane="best" departSpeed="max">
        <route edges="right0E0 E0D0 D0C0 C0B0 B0A0 A0A1" />
    </vehicle>
    <vehicle id="moto61" type="moto_motorcycle" depart="549.00" departLane="best" departSpeed="max">
        <route edges="left0A0 A0B0 B0C0 C0D0 D0E0 E0right0" />
    </vehicle>
    <vehicle id="car916" type="car" depart="549.60" departLane="best" departSpeed="max">
        <route edges="bottom1B0 B0B1 B1C1 C1D1" />
    </vehicle>
    <vehicle id="car917" type="car" depart="550.20" departLane="best" departSpeed="max">
        <route edges="A0B0 B0C0 C0C1 C1C2 C2C3 C3C4 C4top2" />
    </vehicle>
    <vehicle id="car918" type="car" depart="550.80" departLane="best" departSpeed="max">
        <route edges="A1A0 A0B0 B0C0 C0C1 C1C2 C2C3 C3D3" />
    </vehicle>
    <vehicle id="car919" type="car" depart="551.40" departLane="best" departSpeed="max">
        <route edges="D0C0 C0C1 C1C2 C2C3 C3C4 C4D4 D4E4 E4top4" />
    </vehicle>
    <vehicle id="car920" type="car" depart="552.00" departLane="best" departSpeed="max">
        <route edges="A1A2 A2B2 B2C2 C2D2 D2D1 D1E1 E1E2" />
    </vehicle>
    <vehicle id="car921" type="car" depart="552.60" departLane="best" departSpeed="max">
        <route edges="left3A3 A3B3 B3C3 C3D3 D3E3 E3E2 E2E1 E1E0" />
    </vehicle>
    <vehicle id="car922" type="car" depart="553.20" departLane="best" departSpeed="max">
        <route edges="top1B4 B4B3 B3B2 B2B1 B1A1 A1left1" />
    </vehicle>
    <vehicle id="car923" type="car" depart="553.80" departLane="best" departSpeed="max">
        <route edges="B1B0 B0A0 A0A1 A1A2 A2left2" />
    </vehicle>
    <vehicle id="car924" type="car" depart="554.40" departLane="best" departSpeed="max">
        <route edges="C1B1 B1B2 B2B3 B3C3 C3C4" />
    </vehicle>
    <vehicle id="car925" type="car" depart="555.00" departLane="best" departSpeed="max">
        <route edges="right3E3 E3D3 D3C3 C3B3 B3B2 B2B1 B1B0 B0A0" />
    </vehicle>
    <vehicle id="bus37" type="bus_bus" depart="555.00" departLane="best" departSpeed="max">
        <route edges="bottom1B0 B0B1 B1B2 B2B3 B3C3 C3D3 D3E3 E3E4 E4D4" />
    </vehicle>
    <vehicle id="car926" type="car" depart="555.60" departLane="best" departSpeed="max">
        <route edges="E1E2 E2D2 D2C2 C2B2 B2B3 B3C3" />
    </vehicle>
    <vehicle id="car927" type="car" depart="556.20" departLane="best" departSpeed="max">
        <route edges="E2E1 E1D1 D1C1 C1C2 C2C3 C3C4 C4top2" />
    </vehicle>
    <vehicle id="car928" type="car" depart="556.80" departLane="best" departSpeed="max">
        <route edges="top4E4 E4D4 D4C4 C4B4 B4A4 A4left4" />
    </vehicle>
    <vehicle id="car929" type="car" depart="557.40" departLane="best" departSpeed="max">
        <route edges="left3A3 A3B3 B3C3 C3D3 D3E3 E3E2 E2D2" />
    </vehicle>
    <vehicle id="car930" type="car" depart="558.00" departLane="best" departSpeed="max">
        <route edges="left2A2 A2B2 B2C2 C2D2 D2E2 E2E3" />
    </vehicle>
    <vehicle id="truck62" type="truck_truck" depart="558.00" departLane="best" departSpeed="max">
        <route edges="D2C2 C2C3 C3C4 C4B4" />
    </vehicle>
    <vehicle id="moto62" type="moto_motorcycle" depart="558.00" departLane="best" departSpeed="max">
        <route edges="E2E1 E1E0 E0D0 D0C0" />
    </vehicle>
    <vehicle id="car931" type="car" depart="558.60" departLane="best" departSpeed="max">
        <route edges="right1E1 E1D1 D1C1 C1B1 B1A1 A1left1" />
    </vehicle>
    <vehicle id="car932" type="car" depart="559.20" departLane="best" departSpeed="max">
        <route edges="E0E1 E1E2 E2E3 E3E4 E4D4 D4C4 C4top2" />
    </vehicle>
    <vehicle id="car933" type="car" depart="559.80" departLane="best" departSpeed="max">
        <route edges="A3B3 B3B2 B2B1 B1A1 A1A0 A0B0" />
    </vehicle>
    <vehicle id="car934" type="car" depart="560.40" departLane="best" departSpeed="max">
        <route edges="B4C4 C4C3 C3C2 C2C1" />
    </vehicle>
    <vehicle id="car935" type="car" depart="561.00" departLane="best" departSpeed="max">
        <route edges="E4D4 D4D3 D3D2 D2D1 D1D0 D0E0 E0right0" />
    </vehicle>
    <vehicle id="car936" type="car" depart="561.60" departLane="best" departSpeed="max">
        <route edges="bottom4E0 E0E1 E1E2 E2E3" />
    </vehicle>
    <vehicle id="car937" type="car" depart="562.20" departLane="best" departSpeed="max">
        <route edges="B1B0 B0C0 C0C1 C1C2 C2C3 C3D3" />
    </vehicle>
    <vehicle id="car938" type="car" depart="562.80" departLane="best" departSpeed="max">
        <route edges="A2B2 B2B3 B3B4 B4A4 A4left4" />
    </vehicle>
    <vehicle id="car939" type="car" depart="563.40" departLane="best" departSpeed="max">
        <route edges="top0A4 A4A3 A3A2 A2B2 B2C2 C2D2 D2E2 E2right2" />
    </vehicle>
    <vehicle id="car940" type="car" depart="564.00" departLane="best" departSpeed="max">
        <route edges="bottom1B0 B0A0 A0left0" />
    </vehicle>
    <vehicle id="car941" type="car" depart="564.60" departLane="best" departSpeed="max">
        <route edges="B0A0 A0A1 A1A2 A2A3 A3B3 B3C3 C3D3 D3E3 E3right3" />
    </vehicle>
    <vehicle id="car942" type="car" depart="565.20" departLane="best" departSpeed="max">
        <route edges="A2A1 A1B1 B1C1 C1D1 D1E1 E1E2 E2E3 E3right3" />
    </vehicle>
    <vehicle id="car943" type="car" depart="565.80" departLane="best" departSpeed="max">
        <route edges="D2C2 C2C3 C3C4 C4D4 D4E4 E4right4" />
    </vehicle>
    <vehicle id="car944" type="car" depart="566.40" departLane="best" departSpeed="max">
        <route edges="left0A0 A0B0 B0C0 C0D0 D0E0 E0bottom4" />
    </vehicle>
    <vehicle id="car945" type="car" depart="567.00" departLane="best" departSpeed="max">
        <route edges="left4A4 A4B4 B4top1" />
    </vehicle>
    <vehicle id="truck63" type="truck_truck" depart="567.00" departLane="best" departSpeed="max">
        <route edges="C2B2 B2A2 A2left2" />
    </vehicle>
    <vehicle id="moto63" type="moto_motorcycle" depart="567.00" departLane="best" departSpeed="max">
        <route edges="B1B0 B0C0 C0D0 D0D1 D1D2 D2D3" />
    </vehicle>
    <vehicle id="car946" type="car" depart="567.60" departLane="best" departSpeed="max">
        <route edges="B0A0 A0A1 A1A2 A2A3 A3A4" />
    </vehicle>
    <vehicle id="car947" type="car" depart="568.20" departLane="best" departSpeed="max">
        <route edges="C3C2 C2C1 C1D1 D1E1 E1right1" />
    </vehicle>
    <vehicle id="car948" type="car" depart="568.80" departLane="best" departSpeed="max">
        <route edges="D2E2 E2E1 E1E0 E0bottom4" />
    </vehicle>
    <vehicle id="car949" type="car" depart="569.40" departLane="best" departSpeed="max">
        <route edges="B3B2 B2C2 C2D2 D2E2 E2E3 E3E4 E4top4" />
    </vehicle>
    <vehicle id="car950" type="car" depart="570.00" departLane="best" departSpeed="max">
        <route edges="right0E0 E0D0 D0C0 C0C1 C1C2 C2C3" />
    </vehicle>
    <vehicle id="bus38" type="bus_bus" depart="570.00" departLane="best" departSpeed="max">
        <route edges="left4A4 A4B4 B4C4 C4D4 D4E4 E4E3 E3E2 E2E1 E1right1" />
    </vehicle>
    <vehicle id="car951" type="car" depart="570.60" departLane="best" departSpeed="max">
        <route edges="top4E4 E4E3 E3E2 E2E1 E1E0 E0D0 D0C0 C0B0 B0A0 A0left0" />
    </vehicle>
    <vehicle id="car952" type="car" depart="571.20" departLane="best" departSpeed="max">
        <route edges="E4D4 D4D3 D3D2 D2D1 D1E1 E1right1" />
    </vehicle>
    <vehicle id="car953" type="car" depart="571.80" departLane="best" departSpeed="max">
        <route edges="D3D2 D2D1 D1D0 D0E0 E0bottom4" />
    </vehicle>
    <vehicle id="car954" type="car" depart="572.40" departLane="best" departSpeed="max">
        <route edges="top3D4 D4C4 C4B4 B4top1" />
    </vehicle>
    <vehicle id="car955" type="car" depart="573.00" departLane="best" departSpeed="max">
        <route edges="right1E1 E1D1 D1C1 C1B1 B1A1 A1A0 A0bottom0" />
    </vehicle>
    <vehicle id="car956" type="car" depart="573.60" departLane="best" departSpeed="max">
        <route edges="D0C0 C0C1 C1C2 C2C3 C3C4 C4D4 D4E4 E4top4" />
    </vehicle>
    <vehicle id="car957" type="car" depart="574.20" departLane="best" departSpeed="max">
        <route edges="bottom1B0 B0B1 B1B2 B2B3 B3A3" />
    </vehicle>
    <vehicle id="car958" type="car" depart="574.80" departLane="best" departSpeed="max">
        <route edges="top2C4 C4C3 C3C2 C2C1 C1D1 D1D0 D0C0 C0C1" />
    </vehicle>
    <vehicle id="car959" type="car" depart="575.40" departLane="best" departSpeed="max">
        <route edges="left3A3 A3B3 B3C3 C3C2 C2D2 D2D3" />
    </vehicle>
    <vehicle id="car960" type="car" depart="576.00" departLane="best" departSpeed="max">
        <route edges="B0C0 C0D0 D0bottom3" />
    </vehicle>
    <vehicle id="truck64" type="truck_truck" depart="576.00" departLane="best" departSpeed="max">
        <route edges="C0D0 D0D1 D1C1 C1B1 B1A1 A1A0 A0bottom0" />
    </vehicle>
    <vehicle id="moto64" type="moto_motorcycle" depart="576.00" departLane="best" departSpeed="max">
        <route edges="left3A3 A3B3 B3C3 C3D3 D3D2 D2D1 D1C1" />
    </vehicle>
    <vehicle id="car961" type="car" depart="576.60" departLane="best" departSpeed="max">
        <route edges="right2E2 E2D2 D2D3 D3D4 D4top3" />
    </vehicle>
    <vehicle id="car962" type="car" depart="577.20" departLane="best" departSpeed="max">
        <route edges="B0B1 B1B2 B2A2 A2left2" />
    </vehicle>
    <vehicle id="car963" type="car" depart="577.80" departLane="best" departSpeed="max">
        <route edges="left4A4 A4B4 B4C4 C4C3 C3C2 C2C1 C1D1 D1D2" />
    </vehicle>
    <vehicle id="car964" type="car" depart="578.40" departLane="best" departSpeed="max">
        <route edges="right0E0 E0D0 D0C0 C0C1 C1B1 B1B0" />
    </vehicle>
    <vehicle id="car965" type="car" depart="579.00" departLane="best" departSpeed="max">
        <route edges="D1E1 E1E2 E2E3 E3D3 D3C3 C3B3 B3A3" />
    </vehicle>
    <vehicle id="car966" type="car" depart="579.60" departLane="best" departSpeed="max">
        <route edges="C4D4 D4D3 D3D2 D2C2 C2B2 B2A2 A2left2" />
    </vehicle>
    <vehicle id="car967" type="car" depart="580.20" departLane="best" departSpeed="max">
        <route edges="bottom3D0 D0D1 D1D2 D2D3 D3D4 D4C4 C4B4 B4top1" />
    </vehicle>
    <vehicle id="car968" type="car" depart="580.80" departLane="best" departSpeed="max">
        <route edges="A1B1 B1B2 B2C2" />
    </vehicle>
    <vehicle id="car969" type="car" depart="581.40" departLane="best" departSpeed="max">
        <route edges="B1A1 A1A0 A0B0 B0C0 C0D0 D0bottom3" />
    </vehicle>
    <vehicle id="car970" type="car" depart="582.00" departLane="best" departSpeed="max">
        <route edges="D2D3 D3D4 D4C4 C4B4 B4B3" />
    </vehicle>
    <vehicle id="car971" type="car" depart="582.60" departLane="best" departSpeed="max">
        <route edges="D1C1 C1C2 C2C3 C3C4 C4B4 B4B3" />
    </vehicle>
    <vehicle id="car972" type="car" depart="583.20" departLane="best" departSpeed="max">
        <route edges="B0C0 C0D0 D0E0 E0E1 E1E2 E2E3 E3E4" />
    </vehicle>
    <vehicle id="car973" type="car" depart="583.80" departLane="best" departSpeed="max">
        <route edges="top1B4 B4C4 C4D4 D4E4 E4top4" />
    </vehicle>
    <vehicle id="car974" type="car" depart="584.40" departLane="best" departSpeed="max">
        <route edges="bottom4E0 E0E1 E1E2 E2D2 D2C2 C2B2 B2A2 A2A3 A3B3" />
    </vehicle>
    <vehicle id="car975" type="car" depart="585.00" departLane="best" departSpeed="max">
        <route edges="E0E1 E1E2 E2D2 D2C2 C2B2 B2A2 A2left2" />
    </vehicle>
    <vehicle id="bus39" type="bus_bus" depart="585.00" departLane="best" departSpeed="max">
        <route edges="right4E4 E4D4 D4C4 C4B4 B4B3" />
    </vehicle>
    <vehicle id="truck65" type="truck_truck" depart="585.00" departLane="best" departSpeed="max">
        <route edges="B2B1 B1A1 A1A2 A2A3 A3A4 A4B4 B4C4" />
    </vehicle>
    <vehicle id="moto65" type="moto_motorcycle" depart="585.00" departLane="best" departSpeed="max">
        <route edges="right2E2 E2E3 E3E4 E4top4" />
    </vehicle>
    <vehicle id="car976" type="car" depart="585.60" departLane="best" departSpeed="max">
        <route edges="D1D2 D2C2 C2B2" />
    </vehicle>
    <vehicle id="car977" type="car" depart="586.20" departLane="best" departSpeed="max">
        <route edges="A4A3 A3A2 A2A1 A1A0 A0B0 B0C0 C0D0" />
    </vehicle>
    <vehicle id="car978" type="car" depart="586.80" departLane="best" departSpeed="max">
        <route edges="E3D3 D3C3 C3C2 C2C1 C1D1" />
    </vehicle>
    <vehicle id="car979" type="car" depart="587.40" departLane="best" departSpeed="max">
        <route edges="B0A0 A0A1 A1A2 A2A3 A3A4 A4top0" />
    </vehicle>
    <vehicle id="car980" type="car" depart="588.00" departLane="best" departSpeed="max">
        <route edges="C3C4 C4D4 D4D3 D3D2 D2D1 D1C1" />
    </vehicle>
    <vehicle id="car981" type="car" depart="588.60" departLane="best" departSpeed="max">
        <route edges="left0A0 A0A1 A1A2 A2A3 A3left3" />
    </vehicle>
    <vehicle id="car982" type="car" depart="589.20" departLane="best" departSpeed="max">
        <route edges="B1C1 C1C0 C0B0 B0bottom1" />
    </vehicle>
    <vehicle id="car983" type="car" depart="589.80" departLane="best" departSpeed="max">
        <route edges="top3D4 D4D3 D3D2 D2C2 C2B2 B2B1 B1C1" />
    </vehicle>
    <vehicle id="car984" type="car" depart="590.40" departLane="best" departSpeed="max">
        <route edges="left1A1 A1B1 B1C1 C1D1 D1D2 D2E2 E2E1 E1D1" />
    </vehicle>
    <vehicle id="car985" type="car" depart="591.00" departLane="best" departSpeed="max">
        <route edges="D2E2 E2E1 E1D1 D1C1 C1B1 B1B2 B2A2" />
    </vehicle>
    <vehicle id="car986" type="car" depart="591.60" departLane="best" departSpeed="max">
        <route edges="top4E4 E4E3 E3E2 E2D2 D2C2 C2B2 B2A2 A2left2" />
    </vehicle>
    <vehicle id="car987" type="car" depart="592.20" departLane="best" departSpeed="max">
        <route edges="D2D1 D1E1 E1E2 E2E3 E3E4 E4right4" />
    </vehicle>
    <vehicle id="car988" type="car" depart="592.80" departLane="best" departSpeed="max">
        <route edges="C1C2 C2B2 B2B1 B1A1" />
    </vehicle>
    <vehicle id="car989" type="car" depart="593.40" departLane="best" departSpeed="max">
        <route edges="top3D4 D4E4 E4right4" />
    </vehicle>
    <vehicle id="car990" type="car" depart="594.00" departLane="best" departSpeed="max">
        <route edges="D1C1 C1C2 C2C3 C3C4 C4D4 D4D3" />
    </vehicle>
    <vehicle id="truck66" type="truck_truck" depart="594.00" departLane="best" departSpeed="max">
        <route edges="bottom2C0 C0C1 C1D1 D1D2" />
    </vehicle>
    <vehicle id="moto66" type="moto_motorcycle" depart="594.00" departLane="best" departSpeed="max">
        <route edges="right0E0 E0E1 E1E2 E2E3 E3E4 E4top4" />
    </vehicle>
    <vehicle id="car991" type="car" depart="594.60" departLane="best" departSpeed="max">
        <route edges="bottom1B0 B0B1 B1B2 B2B3 B3B4 B4C4 C4top2" />
    </vehicle>
    <vehicle id="car992" type="car" depart="595.20" departLane="best" departSpeed="max">
        <route edges="right3E3 E3D3 D3C3 C3B3 B3B4 B4C4" />
    </vehicle>
    <vehicle id="car993" type="car" depart="595.80" departLane="best" departSpeed="max">
        <route edges="B2A2 A2A3 A3A4 A4B4 B4C4 C4top2" />
    </vehicle>
    <vehicle id="car994" type="car" depart="596.40" departLane="best" departSpeed="max">
        <route edges="left0A0 A0B0 B0C0 C0C1 C1C2 C2C3 C3C4 C4D4" />
    </vehicle>
    <vehicle id="car995" type="car" depart="597.00" departLane="best" departSpeed="max">
        <route edges="left3A3 A3B3 B3C3 C3C4 C4top2" />
    </vehicle>
    <vehicle id="car996" type="car" depart="597.60" departLane="best" departSpeed="max">
        <route edges="top3D4 D4D3 D3D2 D2D1 D1D0 D0C0 C0bottom2" />
    </vehicle>
    <vehicle id="car997" type="car" depart="598.20" departLane="best" departSpeed="max">
        <route edges="left4A4 A4B4 B4C4 C4C3 C3C2 C2C1 C1C0 C0D0" />
    </vehicle>
    <vehicle id="car998" type="car" depart="598.80" departLane="best" departSpeed="max">
        <route edges="D1C1 C1C2 C2C3 C3D3 D3D4 D4C4" />
    </vehicle>
    <vehicle id="car999" type="car" depart="599.40" departLane="best" departSpeed="max">
        <route edges="right3E3 E3E2 E2E1 E1E0 E0right0" />
    </vehicle>
    <vehicle id="car1000" type="car" depart="600.00" departLane="best" departSpeed="max">
        <route edges="E2E1 E1D1 D1D2 D2C2 C2C1" />
    </vehicle>
    <vehicle id="bus40" type="bus_bus" depart="600.00" departLane="best" departSpeed="max">
        <route edges="left4A4 A4A3 A3A2 A2A1 A1left1" />
    </vehicle>
    <vehicle id="car1001" type="car" depart="600.60" departLane="best" departSpeed="max">
        <route edges="left1A1 A1A2 A2A3 A3A4 A4top0" />
    </vehicle>
    <vehicle id="car1002" type="car" depart="601.20" departLane="best" departSpeed="max">
        <route edges="left2A2 A2B2 B2C2 C2D2 D2D3 D3D4 D4top3" />
    </vehicle>
    <vehicle id="car1003" type="car" depart="601.80" departLane="best" departSpeed="max">
        <route edges="right2E2 E2D2 D2C2 C2B2 B2B1 B1A1 A1A2" />
    </vehicle>
    <vehicle id="car1004" type="car" depart="602.40" departLane="best" departSpeed="max">
        <route edges="top4E4 E4E3 E3E2 E2E1 E1D1 D1C1 C1C2" />
    </vehicle>
    <vehicle id="car1005" type="car" depart="603.00" departLane="best" departSpeed="max">
        <route edges="bottom3D0 D0E0 E0right0" />
    </vehicle>
    <vehicle id="truck67" type="truck_truck" depart="603.00" departLane="best" departSpeed="max">
        <route edges="D1E1 E1E2 E2D2 D2C2 C2B2 B2A2 A2left2" />
    </vehicle>
    <vehicle id="moto67" type="moto_motorcycle" depart="603.00" departLane="best" departSpeed="max">
        <route edges="left2A2 A2A1 A1A0 A0B0 B0B1" />
    </vehicle>
    <vehicle id="car1006" type="car" depart="603.60" departLane="best" departSpeed="max">
        <route edges="D4C4 C4C3 C3D3 D3E3 E3E2" />
    </vehicle>
    <vehicle id="car1007" type="car" depart="604.20" departLane="best" departSpeed="max">
        <route edges="bottom3D0 D0D1 D1D2" />
    </vehicle>
    <vehicle id="car1008" type="car" depart="604.80" departLane="best" departSpeed="max">
        <route edges="B0C0 C0D0 D0E0 E0bottom4" />
    </vehicle>
    <vehicle id="car1009" type="car" depart="605.40" departLane="best" departSpeed="max">
        <route edges="left2A2 A2B2 B2C2" />
    </vehicle>
    <vehicle id="car1010" type="car" depart="606.00" departLane="best" departSpeed="max">
        <route edges="left2A2 A2A1 A1A0 A0left0" />
    </vehicle>
    <vehicle id="car1011" type="car" depart="606.60" departLane="best" departSpeed="max">
        <route edges="top4E4 E4E3 E3D3 D3D2" />
    </vehicle>
    <vehicle id="car1012" type="car" depart="607.20" departLane="best" departSpeed="max">
        <route edges="E1E2 E2D2 D2D1 D1D0 D0E0 E0bottom4" />
    </vehicle>
    <vehicle id="car1013" type="car" depart="607.80" departLane="best" departSpeed="max">
        <route edges="top3D4 D4D3 D3D2 D2D1 D1D0 D0C0 C0C1" />
    </vehicle>
    <vehicle id="car1014" type="car" depart="608.40" departLane="best" departSpeed="max">
        <route edges="A0B0 B0B1 B1B2 B2B3 B3B4 B4A4 A4top0" />
    </vehicle>
    <vehicle id="car1015" type="car" depart="609.00" departLane="best" departSpeed="max">
        <route edges="bottom2C0 C0C1 C1C2 C2B2 B2B3 B3C3 C3C2" />
    </vehicle>
    <vehicle id="car1016" type="car" depart="609.60" departLane="best" departSpeed="max">
        <route edges="bottom4E0 E0E1 E1E2 E2E3 E3E4 E4D4 D4C4 C4top2" />
    </vehicle>
    <vehicle id="car1017" type="car" depart="610.20" departLane="best" departSpeed="max">
        <route edges="bottom0A0 A0A1 A1A2 A2A3 A3A4 A4B4 B4C4" />
    </vehicle>
    <vehicle id="car1018" type="car" depart="610.80" departLane="best" departSpeed="max">
        <route edges="right1E1 E1E0 E0D0 D0D1" />
    </vehicle>
    <vehicle id="car1019" type="car" depart="611.40" departLane="best" departSpeed="max">
        <route edges="bottom2C0 C0C1 C1C2 C2B2 B2B3" />
    </vehicle>
    <vehicle id="car1020" type="car" depart="612.00" departLane="best" departSpeed="max">
        <route edges="E2E3 E3E4 E4right4" />
    </vehicle>
    <vehicle id="truck68" type="truck_truck" depart="612.00" departLane="best" departSpeed="max">
        <route edges="top2C4 C4C3 C3C2 C2C1 C1D1 D1D0" />
    </vehicle>
    <vehicle id="moto68" type="moto_motorcycle" depart="612.00" departLane="best" departSpeed="max">
        <route edges="top0A4 A4B4 B4C4 C4D4 D4D3 D3C3" />
    </vehicle>
    <vehicle id="car1021" type="car" depart="612.60" departLane="best" departSpeed="max">
        <route edges="B2A2 A2A3 A3A4 A4B4 B4C4 C4D4 D4E4 E4E3" />
    </vehicle>
    <vehicle id="car1022" type="car" depart="613.20" departLane="best" departSpeed="max">
        <route edges="B3B2 B2B1 B1A1" />
    </vehicle>
    <vehicle id="car1023" type="car" depart="613.80" departLane="best" departSpeed="max">
        <route edges="bottom0A0 A0A1 A1A2 A2A3 A3A4 A4B4" />
    </vehicle>
    <vehicle id="car1024" type="car" depart="614.40" departLane="best" departSpeed="max">
        <route edges="D2D1 D1D0 D0C0 C0B0 B0bottom1" />
    </vehicle>
    <vehicle id="car1025" type="car" depart="615.00" departLane="best" departSpeed="max">
        <route edges="right3E3 E3D3 D3C3 C3B3 B3A3 A3A2 A2A1" />
    </vehicle>
    <vehicle id="bus41" type="bus_bus" depart="615.00" departLane="best" departSpeed="max">
        <route edges="C1D1 D1E1 E1E2 E2E3 E3E4 E4D4" />
    </vehicle>
    <vehicle id="car1026" type="car" depart="615.60" departLane="best" departSpeed="max">
        <route edges="right4E4 E4E3 E3E2 E2D2 D2C2" />
    </vehicle>
    <vehicle id="car1027" type="car" depart="616.20" departLane="best" departSpeed="max">
        <route edges="top4E4 E4D4 D4C4 C4B4 B4A4 A4top0" />
    </vehicle>
    <vehicle id="car1028" type="car" depart="616.80" departLane="best" departSpeed="max">
        <route edges="C0B0 B0B1 B1B2 B2B3 B3A3 A3A2" />
    </vehicle>
    <vehicle id="car1029" type="car" depart="617.40" departLane="best" departSpeed="max">
        <route edges="bottom4E0 E0E1 E1E2 E2E3 E3E4 E4right4" />
    </vehicle>
    <vehicle id="car1030" type="car" depart="618.00" departLane="best" departSpeed="max">
        <route edges="C2D2 D2D3 D3D4 D4C4 C4B4 B4top1" />
    </vehicle>
    <vehicle id="car1031" type="car" depart="618.60" departLane="best" departSpeed="max">
        <route edges="C0D0 D0D1 D1E1" />
    </vehicle>
    <vehicle id="car1032" type="car" depart="619.20" departLane="best" departSpeed="max">
        <route edges="E3E4 E4D4 D4C4 C4B4 B4A4 A4A3 A3A2 A2A1 A1A0 A0bottom0" />
    </vehicle>
    <vehicle id="car1033" type="car" depart="619.80" departLane="best" departSpeed="max">
        <route edges="left1A1 A1A2 A2A3 A3left3" />
    </vehicle>
    <vehicle id="car1034" type="car" depart="620.40" departLane="best" departSpeed="max">
        <route edges="left0A0 A0A1 A1A2 A2A3 A3A4 A4B4 B4B3" />
    </vehicle>
    <vehicle id="car1035" type="car" depart="621.00" departLane="best" departSpeed="max">
        <route edges="left4A4 A4B4" />
    </vehicle>
    <vehicle id="truck69" type="truck_truck" depart="621.00" departLane="best" departSpeed="max">
        <route edges="left3A3 A3B3 B3C3 C3D3 D3D4 D4C4" />
    </vehicle>
    <vehicle id="moto69" type="moto_motorcycle" depart="621.00" departLane="best" departSpeed="max">
        <route edges="bottom4E0 E0E1 E1E2 E2D2 D2C2 C2B2 B2B1" />
    </vehicle>
    <vehicle id="car1036" type="car" depart="621.60" departLane="best" departSpeed="max">
        <route edges="A4A3 A3A2 A2A1 A1left1" />
    </vehicle>
    <vehicle id="car1037" type="car" depart="622.20" departLane="best" departSpeed="max">
        <route edges="top0A4 A4A3 A3left3" />
    </vehicle>
    <vehicle id="car1038" type="car" depart="622.80" departLane="best" departSpeed="max">
        <route edges="D2D3 D3C3 C3C2 C2C1 C1C0 C0bottom2" />
    </vehicle>
    <vehicle id="car1039" type="car" depart="623.40" departLane="best" departSpeed="max">
        <route edges="C4C3 C3C2 C2D2 D2E2 E2right2" />
    </vehicle>
    <vehicle id="car1040" type="car" depart="624.00" departLane="best" departSpeed="max">
        <route edges="bottom2C0 C0C1 C1D1 D1E1" />
    </vehicle>
    <vehicle id="car1041" type="car" depart="624.60" departLane="best" departSpeed="max">
        <route edges="left0A0 A0B0 B0C0 C0D0 D0bottom3" />
    </vehicle>
    <vehicle id="car1042" type="car" depart="625.20" departLane="best" departSpeed="max">
        <route edges="left0A0 A0B0 B0B1 B1B2 B2B3" />
    </vehicle>
    <vehicle id="car1043" type="car" depart="625.80" departLane="best" departSpeed="max">
        <route edges="right4E4 E4D4 D4D3 D3D2 D2D1 D1D0 D0bottom3" />
    </vehicle>
    <vehicle id="car1044" type="car" depart="626.40" departLane="best" departSpeed="max">
        <route edges="right3E3 E3D3 D3D4 D4top3" />
    </vehicle>
    <vehicle id="car1045" type="car" depart="627.00" departLane="best" departSpeed="max">
        <route edges="D1D0 D0bottom3" />
    </vehicle>
    <vehicle id="car1046" type="car" depart="627.60" departLane="best" departSpeed="max">
        <route edges="B0C0 C0C1 C1C2 C2B2 B2A2 A2left2" />
    </vehicle>
    <vehicle id="car1047" type="car" depart="628.20" departLane="best" departSpeed="max">
        <route edges="B2B1 B1B0 B0bottom1" />
    </vehicle>
    <vehicle id="car1048" type="car" depart="628.80" departLane="best" departSpeed="max">
        <route edges="C0C1 C1C2 C2C3 C3D3 D3D4 D4C4" />
    </vehicle>
    <vehicle id="car1049" type="car" depart="629.40" departLane="best" departSpeed="max">
        <route edges="bottom2C0 C0C1 C1C2 C2C3 C3C4 C4B4 B4top1" />
    </vehicle>
    <vehicle id="car1050" type="car" depart="630.00" departLane="best" departSpeed="max">
        <route edges="C0D0 D0D1 D1D2" />
    </vehicle>
    <vehicle id="bus42" type="bus_bus" depart="630.00" departLane="best" departSpeed="max">
        <route edges="bottom4E0 E0E1 E1E2 E2E3 E3E4 E4D4 D4C4 C4B4 B4A4 A4top0" />
    </vehicle>
    <vehicle id="truck70" type="truck_truck" depart="630.00" departLane="best" departSpeed="max">
        <route edges="D2D1 D1D0 D0E0" />
    </vehicle>
    <vehicle id="moto70" type="moto_motorcycle" depart="630.00" departLane="best" departSpeed="max">
        <route edges="bottom4E0 E0E1 E1E2 E2E3 E3right3" />
    </vehicle>
    <vehicle id="car1051" type="car" depart="630.60" departLane="best" departSpeed="max">
        <route edges="left3A3 A3B3 B3C3 C3D3 D3D2 D2C2" />
    </vehicle>
    <vehicle id="car1052" type="car" depart="631.20" departLane="best" departSpeed="max">
        <route edges="top4E4 E4D4 D4C4 C4top2" />
    </vehicle>
    <vehicle id="car1053" type="car" depart="631.80" departLane="best" departSpeed="max">
        <route edges="bottom1B0 B0B1 B1B2 B2A2 A2left2" />
    </vehicle>
    <vehicle id="car1054" type="car" depart="632.40" departLane="best" departSpeed="max">
        <route edges="D2C2 C2C1 C1C0 C0bottom2" />
    </vehicle>
    <vehicle id="car1055" type="car" depart="633.00" departLane="best" departSpeed="max">
        <route edges="A0B0 B0B1 B1B2 B2A2 A2left2" />
    </vehicle>
    <vehicle id="car1056" type="car" depart="633.60" departLane="best" departSpeed="max">
        <route edges="bottom2C0 C0B0 B0B1 B1B2 B2C2 C2C1" />
    </vehicle>
    <vehicle id="car1057" type="car" depart="634.20" departLane="best" departSpeed="max">
        <route edges="left3A3 A3B3 B3B4 B4top1" />
    </vehicle>
    <vehicle id="car1058" type="car" depart="634.80" departLane="best" departSpeed="max">
        <route edges="right4E4 E4D4 D4C4 C4C3 C3C2 C2C1 C1D1" />
    </vehicle>
    <vehicle id="car1059" type="car" depart="635.40" departLane="best" departSpeed="max">
        <route edges="right1E1 E1D1 D1C1 C1B1 B1B0 B0bottom1" />
    </vehicle>
    <vehicle id="car1060" type="car" depart="636.00" departLane="best" departSpeed="max">
        <route edges="D0C0 C0C1 C1C2 C2C3 C3C4 C4B4" />
    </vehicle>
    <vehicle id="car1061" type="car" depart="636.60" departLane="best" departSpeed="max">
        <route edges="B4C4 C4C3 C3C2 C2C1 C1C0 C0bottom2" />
    </vehicle>
    <vehicle id="car1062" type="car" depart="637.20" departLane="best" departSpeed="max">
        <route edges="bottom3D0 D0D1 D1D2 D2C2 C2B2 B2A2 A2A1" />
    </vehicle>
    <vehicle id="car1063" type="car" depart="637.80" departLane="best" departSpeed="max">
        <route edges="B2A2 A2A1 A1A0 A0B0 B0C0 C0D0 D0E0 E0right0" />
    </vehicle>
    <vehicle id="car1064" type="car" depart="638.40" departLane="best" departSpeed="max">
        <route edges="right3E3 E3D3 D3C3 C3B3 B3B4" />
    </vehicle>
    <vehicle id="car1065" type="car" depart="639.00" departLane="best" departSpeed="max">
        <route edges="right3E3 E3D3 D3C3 C3B3 B3A3 A3A2 A2A1 A1A0 A0left0" />
    </vehicle>
    <vehicle id="truck71" type="truck_truck" depart="639.00" departLane="best" departSpeed="max">
        <route edges="right3E3 E3D3 D3C3 C3B3 B3A3 A3A2 A2A1 A1A0 A0bottom0" />
    </vehicle>
    <vehicle id="moto71" type="moto_motorcycle" depart="639.00" departLane="best" departSpeed="max">
        <route edges="E0E1 E1D1 D1C1 C1B1 B1A1 A1A0 A0bottom0" />
    </vehicle>
    <vehicle id="car1066" type="car" depart="639.60" departLane="best" departSpeed="max">
        <route edges="left4A4 A4B4 B4C4 C4D4" />
    </vehicle>
    <vehicle id="car1067" type="car" depart="640.20" departLane="best" departSpeed="max">
        <route edges="top4E4 E4E3 E3E2 E2E1 E1D1 D1C1 C1B1 B1A1 A1left1" />
    </vehicle>
    <vehicle id="car1068" type="car" depart="640.80" departLane="best" departSpeed="max">
        <route edges="right3E3 E3E2 E2E1 E1E0 E0bottom4" />
    </vehicle>
    <vehicle id="car1069" type="car" depart="641.40" departLane="best" departSpeed="max">
        <route edges="D1D0 D0E0 E0E1 E1E2 E2E3 E3E4 E4top4" />
    </vehicle>
    <vehicle id="car1070" type="car" depart="642.00" departLane="best" departSpeed="max">
        <route edges="bottom0A0 A0A1 A1A2 A2B2 B2B3" />
    </vehicle>
    <vehicle id="car1071" type="car" depart="642.60" departLane="best" departSpeed="max">
        <route edges="right3E3 E3D3 D3C3 C3C2 C2C1 C1C0 C0bottom2" />
    </vehicle>
    <vehicle id="car1072" type="car" depart="643.20" departLane="best" departSpeed="max">
        <route edges="top4E4 E4E3 E3E2 E2E1 E1E0 E0right0" />
    </vehicle>
    <vehicle id="car1073" type="car" depart="643.80" departLane="best" departSpeed="max">
        <route edges="C3B3 B3B2 B2B1 B1C1 C1D1 D1E1 E1E0" />
    </vehicle>
    <vehicle id="car1074" type="car" depart="644.40" departLane="best" departSpeed="max">
        <route edges="left0A0 A0A1 A1A2 A2B2 B2C2" />
    </vehicle>
    <vehicle id="car1075" type="car" depart="645.00" departLane="best" departSpeed="max">
        <route edges="left4A4 A4B4 B4C4 C4D4 D4D3 D3D2 D2D1 D1D0" />
    </vehicle>
    <vehicle id="bus43" type="bus_bus" depart="645.00" departLane="best" departSpeed="max">
        <route edges="left0A0 A0B0 B0C0 C0D0 D0E0 E0E1 E1E2 E2E3 E3right3" />
    </vehicle>
    <vehicle id="car1076" type="car" depart="645.60" departLane="best" departSpeed="max">
        <route edges="B4B3 B3B2 B2A2 A2left2" />
    </vehicle>
    <vehicle id="car1077" type="car" depart="646.20" departLane="best" departSpeed="max">
        <route edges="C1D1 D1D2 D2D3 D3C3 C3B3 B3A3 A3A4 A4B4" />
    </vehicle>
    <vehicle id="car1078" type="car" depart="646.80" departLane="best" departSpeed="max">
        <route edges="A3B3 B3B2 B2C2" />
    </vehicle>
    <vehicle id="car1079" type="car" depart="647.40" departLane="best" departSpeed="max">
        <route edges="D0D1 D1D2 D2D3 D3D4 D4C4 C4B4" />
    </vehicle>
    <vehicle id="car1080" type="car" depart="648.00" departLane="best" departSpeed="max">
        <route edges="D2D3 D3D4 D4E4" />
    </vehicle>
    <vehicle id="truck72" type="truck_truck" depart="648.00" departLane="best" departSpeed="max">
        <route edges="right2E2 E2D2 D2C2 C2B2 B2A2 A2A3" />
    </vehicle>
    <vehicle id="moto72" type="moto_motorcycle" depart="648.00" departLane="best" departSpeed="max">
        <route edges="B2B1 B1C1 C1C2 C2C3 C3C4 C4B4" />
    </vehicle>
    <vehicle id="car1081" type="car" depart="648.60" departLane="best" departSpeed="max">
        <route edges="D1C1 C1B1 B1B0 B0A0" />
    </vehicle>
    <vehicle id="car1082" type="car" depart="649.20" departLane="best" departSpeed="max">
        <route edges="left3A3 A3A2 A2A1 A1left1" />
    </vehicle>
    <vehicle id="car1083" type="car" depart="649.80" departLane="best" departSpeed="max">
        <route edges="top3D4 D4D3 D3D2 D2D1 D1D0 D0E0 E0right0" />
    </vehicle>
    <vehicle id="car1084" type="car" depart="650.40" departLane="best" departSpeed="max">
        <route edges="top2C4 C4D4 D4E4 E4top4" />
    </vehicle>
    <vehicle id="car1085" type="car" depart="651.00" departLane="best" departSpeed="max">
        <route edges="top0A4 A4A3 A3A2 A2B2" />
    </vehicle>
    <vehicle id="car1086" type="car" depart="651.60" departLane="best" departSpeed="max">
        <route edges="left4A4 A4B4 B4C4 C4D4 D4E4 E4E3 E3E2 E2E1 E1right1" />
    </vehicle>
    <vehicle id="car1087" type="car" depart="652.20" departLane="best" departSpeed="max">
        <route edges="right1E1 E1E2 E2E3 E3D3 D3D2" />
    </vehicle>
    <vehicle id="car1088" type="car" depart="652.80" departLane="best" departSpeed="max">
        <route edges="bottom1B0 B0B1 B1B2 B2B3 B3B4 B4C4 C4top2" />
    </vehicle>
    <vehicle id="car1089" type="car" depart="653.40" departLane="best" departSpeed="max">
        <route edges="bottom0A0 A0A1 A1B1 B1C1 C1D1 D1D2" />
    </vehicle>
    <vehicle id="car1090" type="car" depart="654.00" departLane="best" departSpeed="max">
        <route edges="top0A4 A4A3 A3A2 A2A1 A1left1" />
    </vehicle>
    <vehicle id="car1091" type="car" depart="654.60" departLane="best" departSpeed="max">
        <route edges="top3D4 D4D3 D3D2 D2D1 D1C1 C1B1 B1B2" />
    </vehicle>
    <vehicle id="car1092" type="car" depart="655.20" departLane="best" departSpeed="max">
        <route edges="A0A1 A1B1 B1C1 C1D1 D1E1 E1E0 E0right0" />
    </vehicle>
    <vehicle id="car1093" type="car" depart="655.80" departLane="best" departSpeed="max">
        <route edges="right0E0 E0D0 D0D1 D1D2 D2D3 D3D4 D4top3" />
    </vehicle>
    <vehicle id="car1094" type="car" depart="656.40" departLane="best" departSpeed="max">
        <route edges="bottom0A0 A0A1 A1A2 A2B2 B2C2 C2D2 D2E2" />
    </vehicle>
    <vehicle id="car1095" type="car" depart="657.00" departLane="best" departSpeed="max">
        <route edges="D4C4 C4B4 B4A4 A4A3 A3A2 A2A1 A1A0 A0left0" />
    </vehicle>
    <vehicle id="truck73" type="truck_truck" depart="657.00" departLane="best" departSpeed="max">
        <route edges="bottom4E0 E0E1 E1E2 E2E3" />
    </vehicle>
    <vehicle id="moto73" type="moto_motorcycle" depart="657.00" departLane="best" departSpeed="max">
        <route edges="right4E4 E4D4 D4C4 C4B4 B4A4 A4A3 A3A2 A2A1 A1A0 A0left0" />
    </vehicle>
    <vehicle id="car1096" type="car" depart="657.60" departLane="best" departSpeed="max">
        <route edges="bottom3D0 D0D1 D1D2 D2D3 D3D4 D4C4 C4B4 B4A4 A4left4" />
    </vehicle>
    <vehicle id="car1097" type="car" depart="658.20" departLane="best" departSpeed="max">
        <route edges="E3E4 E4D4 D4C4 C4B4 B4A4 A4left4" />
    </vehicle>
    <vehicle id="car1098" type="car" depart="658.80" departLane="best" departSpeed="max">
        <route edges="C4D4 D4E4 E4E3 E3E2 E2E1 E1right1" />
    </vehicle>
    <vehicle id="car1099" type="car" depart="659.40" departLane="best" departSpeed="max">
        <route edges="D3C3 C3C2 C2C1 C1D1 D1D0 D0C0" />
    </vehicle>
    <vehicle id="car1100" type="car" depart="660.00" departLane="best" departSpeed="max">
        <route edges="bottom4E0 E0D0 D0C0 C0C1 C1D1" />
    </vehicle>
    <vehicle id="bus44" type="bus_bus" depart="660.00" departLane="best" departSpeed="max">
        <route edges="D2D3 D3C3 C3C2 C2B2 B2B3" />
    </vehicle>
    <vehicle id="car1101" type="car" depart="660.60" departLane="best" departSpeed="max">
        <route edges="A3A2 A2A1 A1left1" />
    </vehicle>
    <vehicle id="car1102" type="car" depart="661.20" departLane="best" departSpeed="max">
        <route edges="right2E2 E2D2 D2C2 C2C1 C1C0 C0bottom2" />
    </vehicle>
    <vehicle id="car1103" type="car" depart="661.80" departLane="best" departSpeed="max">
        <route edges="B2B3 B3C3 C3D3 D3D2 D2E2 E2E3" />
    </vehicle>
    <vehicle id="car1104" type="car" depart="662.40" departLane="best" departSpeed="max">
        <route edges="E4E3 E3E2 E2E1 E1E0 E0D0 D0C0 C0B0 B0A0 A0A1" />
    </vehicle>
    <vehicle id="car1105" type="car" depart="663.00" departLane="best" departSpeed="max">
        <route edges="top3D4 D4C4 C4B4 B4A4 A4A3" />
    </vehicle>
    <vehicle id="car1106" type="car" depart="663.60" departLane="best" departSpeed="max">
        <route edges="top2C4 C4C3 C3C2 C2C1 C1C0 C0B0 B0B1" />
    </vehicle>
    <vehicle id="car1107" type="car" depart="664.20" departLane="best" departSpeed="max">
        <route edges="left2A2 A2A3 A3A4 A4top0" />
    </vehicle>
    <vehicle id="car1108" type="car" depart="664.80" departLane="best" departSpeed="max">
        <route edges="D1D2 D2D3 D3C3 C3C4 C4D4 D4D3" />
    </vehicle>
    <vehicle id="car1109" type="car" depart="665.40" departLane="best" departSpeed="max">
        <route edges="C3B3 B3B2 B2C2 C2D2 D2D1" />
    </vehicle>
    <vehicle id="car1110" type="car" depart="666.00" departLane="best" departSpeed="max">
        <route edges="left4A4 A4B4 B4B3 B3B2 B2B1 B1B0 B0A0 A0A1" />
    </vehicle>
    <vehicle id="truck74" type="truck_truck" depart="666.00" departLane="best" departSpeed="max">
        <route edges="top2C4 C4C3 C3B3 B3A3 A3A2" />
    </vehicle>
    <vehicle id="moto74" type="moto_motorcycle" depart="666.00" departLane="best" departSpeed="max">
        <route edges="E2E3 E3D3 D3C3 C3B3 B3B2 B2B1" />
    </vehicle>
    <vehicle id="car1111" type="car" depart="666.60" departLane="best" departSpeed="max">
        <route edges="bottom1B0 B0B1 B1B2 B2A2 A2left2" />
    </vehicle>
    <vehicle id="car1112" type="car" depart="667.20" departLane="best" departSpeed="max">
        <route edges="C2C3 C3D3 D3D4" />
    </vehicle>
    <vehicle id="car1113" type="car" depart="667.80" departLane="best" departSpeed="max">
        <route edges="A0B0 B0C0 C0C1 C1C2 C2C3 C3C4 C4D4 D4D3" />
    </vehicle>
    <vehicle id="car1114" type="car" depart="668.40" departLane="best" departSpeed="max">
        <route edges="right3E3 E3E4 E4top4" />
    </vehicle>
    <vehicle id="car1115" type="car" depart="669.00" departLane="best" departSpeed="max">
        <route edges="E3E2 E2D2 D2C2 C2B2 B2A2 A2left2" />
    </vehicle>
    <vehicle id="car1116" type="car" depart="669.60" departLane="best" departSpeed="max">
        <route edges="right0E0 E0D0 D0C0 C0B0 B0A0 A0A1 A1left1" />
    </vehicle>
    <vehicle id="car1117" type="car" depart="670.20" departLane="best" departSpeed="max">
        <route edges="D2C2 C2C3 C3D3 D3E3 E3E2 E2right2" />
    </vehicle>
    <vehicle id="car1118" type="car" depart="670.80" departLane="best" departSpeed="max">
        <route edges="B3A3 A3A2 A2A1 A1A0 A0B0 B0C0 C0D0 D0E0 E0right0" />
    </vehicle>
    <vehicle id="car1119" type="car" depart="671.40" departLane="best" departSpeed="max">
        <route edges="right1E1 E1D1 D1C1 C1B1 B1A1 A1A2 A2left2" />
    </vehicle>
    <vehicle id="car1120" type="car" depart="672.00" departLane="best" departSpeed="max">
        <route edges="top4E4 E4E3 E3E2 E2D2 D2C2 C2B2 B2A2 A2left2" />
    </vehicle>
    <vehicle id="car1121" type="car" depart="672.60" departLane="best" departSpeed="max">
        <route edges="bottom3D0 D0D1 D1C1 C1B1 B1A1 A1A0 A0B0" />
    </vehicle>
    <vehicle id="car1122" type="car" depart="673.20" departLane="best" departSpeed="max">
        <route edges="left2A2 A2B2 B2C2 C2C1 C1C0 C0bottom2" />
    </vehicle>
    <vehicle id="car1123" type="car" depart="673.80" departLane="best" departSpeed="max">
        <route edges="right0E0 E0E1 E1D1 D1D0" />
    </vehicle>
    <vehicle id="car1124" type="car" depart="674.40" departLane="best" departSpeed="max">
        <route edges="B3C3 C3C4 C4B4 B4top1" />
    </vehicle>
    <vehicle id="car1125" type="car" depart="675.00" departLane="best" departSpeed="max">
        <route edges="left3A3 A3B3 B3C3 C3D3 D3D2 D2E2 E2E3" />
    </vehicle>
    <vehicle id="bus45" type="bus_bus" depart="675.00" departLane="best" departSpeed="max">
        <route edges="C0D0 D0D1 D1D2 D2D3 D3C3 C3B3 B3A3 A3left3" />
    </vehicle>
    <vehicle id="truck75" type="truck_truck" depart="675.00" departLane="best" departSpeed="max">
        <route edges="top0A4 A4A3 A3A2 A2A1 A1B1 B1C1 C1D1 D1E1 E1right1" />
    </vehicle>
    <vehicle id="moto75" type="moto_motorcycle" depart="675.00" departLane="best" departSpeed="max">
        <route edges="E4E3 E3E2 E2E1 E1D1 D1C1" />
    </vehicle>
    <vehicle id="car1126" type="car" depart="675.60" departLane="best" departSpeed="max">
        <route edges="B0C0 C0C1 C1B1 B1A1 A1left1" />
    </vehicle>
    <vehicle id="car1127" type="car" depart="676.20" departLane="best" departSpeed="max">
        <route edges="E1D1 D1D2 D2D3 D3D4 D4E4 E4right4" />
    </vehicle>
    <vehicle id="car1128" type="car" depart="676.80" departLane="best" departSpeed="max">
        <route edges="D2C2 C2B2 B2A2 A2left2" />
    </vehicle>
    <vehicle id="car1129" type="car" depart="677.40" departLane="best" departSpeed="max">
        <route edges="D0C0 C0B0 B0A0 A0A1 A1left1" />
    </vehicle>
    <vehicle id="car1130" type="car" depart="678.00" departLane="best" departSpeed="max">
        <route edges="left0A0 A0B0 B0C0 C0D0 D0E0 E0right0" />
    </vehicle>
    <vehicle id="car1131" type="car" depart="678.60" departLane="best" departSpeed="max">
        <route edges="left3A3 A3B3 B3C3 C3D3 D3E3 E3E2 E2D2" />
    </vehicle>
    <vehicle id="car1132" type="car" depart="679.20" departLane="best" departSpeed="max">
        <route edges="left2A2 A2B2 B2B1 B1B0 B0bottom1" />
    </vehicle>
    <vehicle id="car1133" type="car" depart="679.80" departLane="best" departSpeed="max">
        <route edges="bottom2C0 C0C1 C1C2 C2D2" />
    </vehicle>
    <vehicle id="car1134" type="car" depart="680.40" departLane="best" departSpeed="max">
        <route edges="right0E0 E0D0 D0C0 C0B0 B0bottom1" />
    </vehicle>
    <vehicle id="car1135" type="car" depart="681.00" departLane="best" departSpeed="max">
        <route edges="A3A4 A4B4 B4C4 C4D4 D4E4 E4E3 E3E2" />
    </vehicle>
    <vehicle id="car1136" type="car" depart="681.60" departLane="best" departSpeed="max">
        <route edges="top3D4 D4D3 D3D2 D2C2 C2C1" />
    </vehicle>
    <vehicle id="car1137" type="car" depart="682.20" departLane="best" departSpeed="max">
        <route edges="left0A0 A0B0 B0C0 C0C1 C1C2 C2C3 C3D3" />
    </vehicle>
    <vehicle id="car1138" type="car" depart="682.80" departLane="best" departSpeed="max">
        <route edges="top2C4 C4C3 C3C2 C2B2 B2A2 A2left2" />
    </vehicle>
    <vehicle id="car1139" type="car" depart="683.40" departLane="best" departSpeed="max">
        <route edges="right4E4 E4D4 D4C4 C4top2" />
    </vehicle>
    <vehicle id="car1140" type="car" depart="684.00" departLane="best" departSpeed="max">
        <route edges="right1E1 E1E2 E2E3 E3E4 E4right4" />
    </vehicle>
    <vehicle id="truck76" type="truck_truck" depart="684.00" departLane="best" departSpeed="max">
        <route edges="C3C4 C4D4 D4D3 D3D2 D2D1 D1D0 D0C0 C0B0 B0B1" />
    </vehicle>
    <vehicle id="moto76" type="moto_motorcycle" depart="684.00" departLane="best" departSpeed="max">
        <route edges="bottom2C0 C0B0 B0A0" />
    </vehicle>
    <vehicle id="car1141" type="car" depart="684.60" departLane="best" departSpeed="max">
        <route edges="right1E1 E1D1 D1C1 C1B1 B1A1 A1A0 A0bottom0" />
    </vehicle>
    <vehicle id="car1142" type="car" depart="685.20" departLane="best" departSpeed="max">
        <route edges="A2B2 B2B1 B1B0 B0A0 A0left0" />
    </vehicle>
    <vehicle id="car1143" type="car" depart="685.80" departLane="best" departSpeed="max">
        <route edges="right2E2 E2E1 E1D1 D1C1 C1C2 C2D2" />
    </vehicle>
    <vehicle id="car1144" type="car" depart="686.40" departLane="best" departSpeed="max">
        <route edges="left1A1 A1B1 B1C1 C1C2 C2C3" />
    </vehicle>
    <vehicle id="car1145" type="car" depart="687.00" departLane="best" departSpeed="max">
        <route edges="E2E3 E3D3 D3D4 D4E4" />
    </vehicle>
    <vehicle id="car1146" type="car" depart="687.60" departLane="best" departSpeed="max">
        <route edges="B0B1 B1B2 B2B3 B3C3 C3C4 C4B4" />
    </vehicle>
    <vehicle id="car1147" type="car" depart="688.20" departLane="best" departSpeed="max">
        <route edges="left1A1 A1A0 A0B0 B0B1" />
    </vehicle>
    <vehicle id="car1148" type="car" depart="688.80" departLane="best" departSpeed="max">
        <route edges="D1E1 E1E2 E2E3 E3D3 D3C3 C3B3" />
    </vehicle>
    <vehicle id="car1149" type="car" depart="689.40" departLane="best" departSpeed="max">
        <route edges="C1C2 C2D2 D2E2 E2E1 E1E0" />
    </vehicle>
    <vehicle id="car1150" type="car" depart="690.00" departLane="best" departSpeed="max">
        <route edges="bottom3D0 D0D1 D1D2 D2D3 D3C3 C3B3 B3B4 B4C4" />
    </vehicle>
    <vehicle id="bus46" type="bus_bus" depart="690.00" departLane="best" departSpeed="max">
        <route edges="right3E3 E3D3 D3D4 D4top3" />
    </vehicle>
    <vehicle id="car1151" type="car" depart="690.60" departLane="best" departSpeed="max">
        <route edges="left1A1 A1B1 B1C1 C1D1 D1E1 E1right1" />
    </vehicle>
    <vehicle id="car1152" type="car" depart="691.20" departLane="best" departSpeed="max">
        <route edges="left3A3 A3A2 A2A1 A1A0 A0left0" />
    </vehicle>
    <vehicle id="car1153" type="car" depart="691.80" departLane="best" departSpeed="max">
        <route edges="left4A4 A4B4 B4C4 C4D4 D4top3" />
    </vehicle>
    <vehicle id="car1154" type="car" depart="692.40" departLane="best" departSpeed="max">
        <route edges="right4E4 E4D4 D4C4 C4B4 B4A4 A4A3 A3A2 A2A1 A1A0 A0left0" />
    </vehicle>
    <vehicle id="car1155" type="car" depart="693.00" departLane="best" departSpeed="max">
        <route edges="B0C0 C0D0" />
    </vehicle>
    <vehicle id="truck77" type="truck_truck" depart="693.00" departLane="best" departSpeed="max">
        <route edges="B3B4 B4A4 A4top0" />
    </vehicle>
    <vehicle id="moto77" type="moto_motorcycle" depart="693.00" departLane="best" departSpeed="max">
        <route edges="top0A4 A4A3 A3A2 A2A1 A1B1 B1C1 C1D1 D1E1 E1E0" />
    </vehicle>
    <vehicle id="car1156" type="car" depart="693.60" departLane="best" departSpeed="max">
        <route edges="bottom0A0 A0B0 B0C0 C0D0 D0bottom3" />
    </vehicle>
    <vehicle id="car1157" type="car" depart="694.20" departLane="best" departSpeed="max">
        <route edges="right0E0 E0D0 D0C0 C0B0 B0A0 A0A1 A1A2 A2A3" />
    </vehicle>
    <vehicle id="car1158" type="car" depart="694.80" departLane="best" departSpeed="max">
        <route edges="left4A4 A4B4 B4C4 C4D4 D4E4" />
    </vehicle>
    <vehicle id="car1159" type="car" depart="695.40" departLane="best" departSpeed="max">
        <route edges="B4B3 B3C3 C3D3 D3E3 E3E4 E4right4" />
    </vehicle>
    <vehicle id="car1160" type="car" depart="696.00" departLane="best" departSpeed="max">
        <route edges="bottom2C0 C0D0 D0E0 E0right0" />
    </vehicle>
    <vehicle id="car1161" type="car" depart="696.60" departLane="best" departSpeed="max">
        <route edges="left4A4 A4A3 A3B3" />
    </vehicle>
    <vehicle id="car1162" type="car" depart="697.20" departLane="best" departSpeed="max">
        <route edges="B2B3 B3C3 C3D3 D3E3 E3E2 E2E1 E1E0 E0right0" />
    </vehicle>
    <vehicle id="car1163" type="car" depart="697.80" departLane="best" departSpeed="max">
        <route edges="C4D4 D4E4 E4E3 E3E2 E2right2" />
    </vehicle>
    <vehicle id="car1164" type="car" depart="698.40" departLane="best" departSpeed="max">
        <route edges="right1E1 E1D1 D1C1 C1B1 B1A1 A1A0 A0bottom0" />
    </vehicle>
    <vehicle id="car1165" type="car" depart="699.00" departLane="best" departSpeed="max">
        <route edges="right3E3 E3D3 D3C3 C3B3 B3B2 B2B1 B1B0 B0A0" />
    </vehicle>
    <vehicle id="car1166" type="car" depart="699.60" departLane="best" departSpeed="max">
        <route edges="A4A3 A3B3 B3C3 C3D3 D3D4 D4top3" />
    </vehicle>
    <vehicle id="car1167" type="car" depart="700.20" departLane="best" departSpeed="max">
        <route edges="bottom4E0 E0E1 E1D1 D1C1 C1B1 B1A1 A1A2" />
    </vehicle>
    <vehicle id="car1168" type="car" depart="700.80" departLane="best" departSpeed="max">
        <route edges="bottom0A0 A0A1 A1A2 A2B2 B2B3 B3A3" />
    </vehicle>
    <vehicle id="car1169" type="car" depart="701.40" departLane="best" departSpeed="max">
        <route edges="bottom1B0 B0B1 B1B2 B2B3 B3B4 B4C4 C4top2" />
    </vehicle>
    <vehicle id="car1170" type="car" depart="702.00" departLane="best" departSpeed="max">
        <route edges="D4E4 E4E3 E3D3 D3C3 C3B3 B3A3 A3A4 A4top0" />
    </vehicle>
    <vehicle id="truck78" type="truck_truck" depart="702.00" departLane="best" departSpeed="max">
        <route edges="E2D2 D2D1 D1D0 D0E0 E0right0" />
    </vehicle>
    <vehicle id="moto78" type="moto_motorcycle" depart="702.00" departLane="best" departSpeed="max">
        <route edges="top1B4 B4B3 B3A3 A3A2 A2B2" />
    </vehicle>
    <vehicle id="car1171" type="car" depart="702.60" departLane="best" departSpeed="max">
        <route edges="B1B2 B2B3 B3B4 B4C4 C4top2" />
    </vehicle>
    <vehicle id="car1172" type="car" depart="703.20" departLane="best" departSpeed="max">
        <route edges="right0E0 E0D0 D0C0 C0B0 B0A0 A0A1 A1A2 A2A3 A3A4 A4left4" />
    </vehicle>
    <vehicle id="car1173" type="car" depart="703.80" departLane="best" departSpeed="max">
        <route edges="bottom2C0 C0B0 B0A0 A0left0" />
    </vehicle>
    <vehicle id="car1174" type="car" depart="704.40" departLane="best" departSpeed="max">
        <route edges="bottom0A0 A0A1 A1A2 A2A3 A3B3 B3B4 B4A4" />
    </vehicle>
    <vehicle id="car1175" type="car" depart="705.00" departLane="best" departSpeed="max">
        <route edges="B3C3 C3D3 D3E3 E3right3" />
    </vehicle>
    <vehicle id="bus47" type="bus_bus" depart="705.00" departLane="best" departSpeed="max">
        <route edges="top3D4 D4D3 D3C3" />
    </vehicle>
    <vehicle id="car1176" type="car" depart="705.60" departLane="best" departSpeed="max">
        <route edges="right4E4 E4D4 D4C4 C4top2" />
    </vehicle>
    <vehicle id="car1177" type="car" depart="706.20" departLane="best" departSpeed="max">
        <route edges="top1B4 B4B3 B3B2 B2B1 B1B0 B0C0 C0D0 D0E0 E0E1" />
    </vehicle>
    <vehicle id="car1178" type="car" depart="706.80" departLane="best" departSpeed="max">
        <route edges="E3D3 D3C3 C3B3 B3B2 B2B1 B1B0" />
    </vehicle>
    <vehicle id="car1179" type="car" depart="707.40" departLane="best" departSpeed="max">
        <route edges="E2E3 E3E4 E4D4 D4top3" />
    </vehicle>
    <vehicle id="car1180" type="car" depart="708.00" departLane="best" departSpeed="max">
        <route edges="C4D4 D4D3 D3D2 D2C2 C2B2 B2A2 A2A1 A1B1" />
    </vehicle>
    <vehicle id="car1181" type="car" depart="708.60" departLane="best" departSpeed="max">
        <route edges="E0D0 D0C0 C0C1 C1C2 C2C3" />
    </vehicle>
    <vehicle id="car1182" type="car" depart="709.20" departLane="best" departSpeed="max">
        <route edges="top1B4 B4B3 B3A3 A3left3" />
    </vehicle>
    <vehicle id="car1183" type="car" depart="709.80" departLane="best" departSpeed="max">
        <route edges="right2E2 E2E3 E3E4 E4top4" />
    </vehicle>
    <vehicle id="car1184" type="car" depart="710.40" departLane="best" departSpeed="max">
        <route edges="top3D4 D4D3 D3D2 D2D1 D1C1 C1B1 B1A1 A1A0" />
    </vehicle>
    <vehicle id="car1185" type="car" depart="711.00" departLane="best" departSpeed="max">
        <route edges="bottom0A0 A0B0 B0C0" />
    </vehicle>
    <vehicle id="truck79" type="truck_truck" depart="711.00" departLane="best" departSpeed="max">
        <route edges="left2A2 A2A3 A3B3" />
    </vehicle>
    <vehicle id="moto79" type="moto_motorcycle" depart="711.00" departLane="best" departSpeed="max">
        <route edges="bottom3D0 D0D1 D1D2 D2D3 D3D4 D4C4 C4B4 B4A4 A4left4" />
    </vehicle>
    <vehicle id="car1186" type="car" depart="711.60" departLane="best" departSpeed="max">
        <route edges="right4E4 E4D4 D4C4 C4C3 C3C2 C2C1 C1B1 B1B2" />
    </vehicle>
    <vehicle id="car1187" type="car" depart="712.20" departLane="best" departSpeed="max">
        <route edges="bottom3D0 D0D1 D1C1 C1B1 B1A1 A1A0 A0B0" />
    </vehicle>
    <vehicle id="car1188" type="car" depart="712.80" departLane="best" departSpeed="max">
        <route edges="C1C2 C2C3 C3C4 C4top2" />
    </vehicle>
    <vehicle id="car1189" type="car" depart="713.40" departLane="best" departSpeed="max">
        <route edges="bottom0A0 A0B0 B0C0 C0D0 D0E0" />
    </vehicle>
    <vehicle id="car1190" type="car" depart="714.00" departLane="best" departSpeed="max">
        <route edges="bottom1B0 B0C0 C0D0 D0E0 E0right0" />
    </vehicle>
    <vehicle id="car1191" type="car" depart="714.60" departLane="best" departSpeed="max">
        <route edges="C1C0 C0D0 D0E0 E0E1 E1E2 E2E3 E3E4" />
    </vehicle>
    <vehicle id="car1192" type="car" depart="715.20" departLane="best" departSpeed="max">
        <route edges="right1E1 E1D1 D1C1 C1B1 B1A1 A1A2 A2A3 A3A4 A4top0" />
    </vehicle>
    <vehicle id="car1193" type="car" depart="715.80" departLane="best" departSpeed="max">
        <route edges="A0B0 B0B1 B1B2 B2B3 B3B4 B4top1" />
    </vehicle>
    <vehicle id="car1194" type="car" depart="716.40" departLane="best" departSpeed="max">
        <route edges="right4E4 E4E3 E3E2 E2right2" />
    </vehicle>
    <vehicle id="car1195" type="car" depart="717.00" departLane="best" departSpeed="max">
        <route edges="top3D4 D4D3 D3D2 D2D1 D1D0 D0C0 C0B0 B0A0 A0A1" />
    </vehicle>
    <vehicle id="car1196" type="car" depart="717.60" departLane="best" departSpeed="max">
        <route edges="left2A2 A2B2 B2C2 C2D2 D2D3 D3E3 E3E2 E2D2" />
    </vehicle>
    <vehicle id="car1197" type="car" depart="718.20" departLane="best" departSpeed="max">
        <route edges="right0E0 E0D0 D0C0 C0B0 B0A0 A0A1 A1left1" />
    </vehicle>
    <vehicle id="car1198" type="car" depart="718.80" departLane="best" departSpeed="max">
        <route edges="bottom3D0 D0D1 D1D2 D2D3 D3D4 D4C4 C4B4 B4A4 A4left4" />
    </vehicle>
    <vehicle id="car1199" type="car" depart="719.40" departLane="best" departSpeed="max">
        <route edges="bottom1B0 B0A0 A0left0" />
    </vehicle>
    <vehicle id="car1200" type="car" depart="720.00" departLane="best" departSpeed="max">
        <route edges="B1A1 A1A2 A2A3 A3B3 B3C3 C3D3 D3E3 E3right3" />
    </vehicle>
    <vehicle id="bus48" type="bus_bus" depart="720.00" departLane="best" departSpeed="max">
        <route edges="top3D4 D4C4 C4B4 B4A4 A4left4" />
    </vehicle>
    <vehicle id="truck80" type="truck_truck" depart="720.00" departLane="best" departSpeed="max">
        <route edges="top1B4 B4B3 B3B2 B2B1 B1C1 C1C0" />
    </vehicle>
    <vehicle id="moto80" type="moto_motorcycle" depart="720.00" departLane="best" departSpeed="max">
        <route edges="B1B0 B0C0 C0D0 D0E0 E0E1 E1E2 E2E3 E3right3" />
    </vehicle>
    <vehicle id="car1201" type="car" depart="720.60" departLane="best" departSpeed="max">
        <route edges="top1B4 B4C4 C4C3 C3C2" />
    </vehicle>
    <vehicle id="car1202" type="car" depart="721.20" departLane="best" departSpeed="max">
        <route edges="left4A4 A4B4 B4B3 B3C3" />
    </vehicle>
    <vehicle id="car1203" type="car" depart="721.80" departLane="best" departSpeed="max">
        <route edges="top4E4 E4E3 E3E2 E2E1 E1D1 D1C1 C1B1 B1A1 A1left1" />
    </vehicle>
    <vehicle id="car1204" type="car" depart="722.40" departLane="best" departSpeed="max">
        <route edges="B1B0 B0A0 A0A1 A1A2 A2left2" />
    </vehicle>
    <vehicle id="car1205" type="car" depart="723.00" departLane="best" departSpeed="max">
        <route edges="right3E3 E3D3 D3C3 C3B3 B3B2 B2B1 B1A1 A1A2" />
    </vehicle>
    <vehicle id="car1206" type="car" depart="723.60" departLane="best" departSpeed="max">
        <route edges="top3D4 D4C4 C4B4 B4A4 A4left4" />
    </vehicle>
    <vehicle id="car1207" type="car" depart="724.20" departLane="best" departSpeed="max">
        <route edges="C4B4 B4B3 B3B2 B2B1 B1A1" />
    </vehicle>
    <vehicle id="car1208" type="car" depart="724.80" departLane="best" departSpeed="max">
        <route edges="right2E2 E2D2 D2D3 D3D4 D4E4" />
    </vehicle>
    <vehicle id="car1209" type="car" depart="725.40" departLane="best" departSpeed="max">
        <route edges="right0E0 E0D0 D0C0 C0C1 C1B1 B1B0" />
    </vehicle>
    <vehicle id="car1210" type="car" depart="726.00" departLane="best" departSpeed="max">
        <route edges="C4D4 D4D3 D3D2 D2D1 D1C1 C1B1 B1A1 A1A2" />
    </vehicle>
    <vehicle id="car1211" type="car" depart="726.60" departLane="best" departSpeed="max">
        <route edges="C1C2 C2D2 D2E2 E2E1 E1E0 E0right0" />
    </vehicle>
    <vehicle id="car1212" type="car" depart="727.20" departLane="best" departSpeed="max">
        <route edges="left0A0 A0A1 A1A2 A2left2" />
    </vehicle>
    <vehicle id="car1213" type="car" depart="727.80" departLane="best" departSpeed="max">
        <route edges="B4B3 B3B2 B2B1 B1B0 B0C0 C0bottom2" />
    </vehicle>
    <vehicle id="car1214" type="car" depart="728.40" departLane="best" departSpeed="max">
        <route edges="E2E1 E1D1 D1C1 C1C2 C2C3 C3C4 C4B4" />
    </vehicle>
    <vehicle id="car1215" type="car" depart="729.00" departLane="best" departSpeed="max">
        <route edges="top3D4 D4D3 D3C3 C3B3 B3A3 A3A4 A4B4" />
    </vehicle>
    <vehicle id="truck81" type="truck_truck" depart="729.00" departLane="best" departSpeed="max">
        <route edges="top0A4 A4A3 A3A2 A2B2 B2C2 C2C1" />
    </vehicle>
    <vehicle id="moto81" type="moto_motorcycle" depart="729.00" departLane="best" departSpeed="max">
        <route edges="left2A2 A2B2 B2C2 C2C1 C1C0 C0bottom2" />
    </vehicle>
    <vehicle id="car1216" type="car" depart="729.60" departLane="best" departSpeed="max">
        <route edges="D1E1 E1E2 E2E3 E3E4 E4D4 D4C4 C4B4 B4A4 A4top0" />
    </vehicle>
    <vehicle id="car1217" type="car" depart="730.20" departLane="best" departSpeed="max">
        <route edges="left3A3 A3B3 B3C3 C3D3 D3E3 E3E2 E2E1 E1right1" />
    </vehicle>
    <vehicle id="car1218" type="car" depart="730.80" departLane="best" departSpeed="max">
        <route edges="left4A4 A4A3 A3A2 A2A1 A1A0 A0left0" />
    </vehicle>
    <vehicle id="car1219" type="car" depart="731.40" departLane="best" departSpeed="max">
        <route edges="right4E4 E4D4 D4C4 C4B4 B4B3 B3B2 B2B1 B1C1" />
    </vehicle>
    <vehicle id="car1220" type="car" depart="732.00" departLane="best" departSpeed="max">
        <route edges="B1A1 A1A2 A2A3 A3A4 A4top0" />
    </vehicle>
    <vehicle id="car1221" type="car" depart="732.60" departLane="best" departSpeed="max">
        <route edges="D4C4 C4C3 C3B3" />
    </vehicle>
    <vehicle id="car1222" type="car" depart="733.20" departLane="best" departSpeed="max">
        <route edges="left3A3 A3A4 A4top0" />
    </vehicle>
    <vehicle id="car1223" type="car" depart="733.80" departLane="best" departSpeed="max">
        <route edges="top4E4 E4E3 E3E2 E2E1 E1E0 E0D0 D0C0 C0B0 B0A0 A0bottom0" />
    </vehicle>
    <vehicle id="car1224" type="car" depart="734.40" departLane="best" departSpeed="max">
        <route edges="E2D2 D2C2 C2C1 C1C0 C0bottom2" />
    </vehicle>
    <vehicle id="car1225" type="car" depart="735.00" departLane="best" departSpeed="max">
        <route edges="right0E0 E0D0 D0C0 C0B0 B0A0 A0A1 A1A2 A2A3 A3A4 A4top0" />
    </vehicle>
    <vehicle id="bus49" type="bus_bus" depart="735.00" departLane="best" departSpeed="max">
        <route edges="C0D0 D0D1 D1D2 D2D3 D3D4 D4C4 C4B4 B4A4 A4left4" />
    </vehicle>
    <vehicle id="car1226" type="car" depart="735.60" departLane="best" departSpeed="max">
        <route edges="bottom0A0 A0B0 B0C0 C0D0 D0E0 E0E1 E1D1" />
    </vehicle>
    <vehicle id="car1227" type="car" depart="736.20" departLane="best" departSpeed="max">
        <route edges="B3B2 B2B1 B1B0 B0A0 A0bottom0" />
    </vehicle>
    <vehicle id="car1228" type="car" depart="736.80" departLane="best" departSpeed="max">
        <route edges="right3E3 E3E4 E4top4" />
    </vehicle>
    <vehicle id="car1229" type="car" depart="737.40" departLane="best" departSpeed="max">
        <route edges="B2C2 C2D2 D2E2 E2E1 E1right1" />
    </vehicle>
    <vehicle id="car1230" type="car" depart="738.00" departLane="best" departSpeed="max">
        <route edges="left2A2 A2B2 B2C2 C2D2 D2D1 D1D0 D0C0" />
    </vehicle>
    <vehicle id="truck82" type="truck_truck" depart="738.00" departLane="best" departSpeed="max">
        <route edges="E0E1 E1D1 D1C1 C1C0 C0bottom2" />
    </vehicle>
    <vehicle id="moto82" type="moto_motorcycle" depart="738.00" departLane="best" departSpeed="max">
        <route edges="right1E1 E1E2 E2D2" />
    </vehicle>
    <vehicle id="car1231" type="car" depart="738.60" departLane="best" departSpeed="max">
        <route edges="C4B4 B4B3 B3B2 B2B1 B1C1 C1D1 D1E1 E1E2" />
    </vehicle>
    <vehicle id="car1232" type="car" depart="739.20" departLane="best" departSpeed="max">
        <route edges="top1B4 B4B3 B3B2 B2B1 B1B0 B0C0 C0bottom2" />
    </vehicle>
    <vehicle id="car1233" type="car" depart="739.80" departLane="best" departSpeed="max">
        <route edges="B2C2 C2D2 D2E2 E2E3 E3E4" />
    </vehicle>
    <vehicle id="car1234" type="car" depart="740.40" departLane="best" departSpeed="max">
        <route edges="right3E3 E3D3 D3C3 C3B3 B3B2 B2B1 B1C1" />
    </vehicle>
    <vehicle id="car1235" type="car" depart="741.00" departLane="best" departSpeed="max">
        <route edges="A2B2 B2C2 C2C1 C1C0 C0bottom2" />
    </vehicle>
    <vehicle id="car1236" type="car" depart="741.60" departLane="best" departSpeed="max">
        <route edges="right3E3 E3D3 D3C3 C3B3 B3B4 B4top1" />
    </vehicle>
    <vehicle id="car1237" type="car" depart="742.20" departLane="best" departSpeed="max">
        <route edges="A2A1 A1B1 B1C1 C1D1 D1D2 D2D3 D3D4" />
    </vehicle>
    <vehicle id="car1238" type="car" depart="742.80" departLane="best" departSpeed="max">
        <route edges="C0B0 B0A0 A0A1 A1A2 A2A3 A3A4 A4left4" />
    </vehicle>
    <vehicle id="car1239" type="car" depart="743.40" departLane="best" departSpeed="max">
        <route edges="top0A4 A4A3 A3A2 A2A1 A1A0 A0bottom0" />
    </vehicle>
    <vehicle id="car1240" type="car" depart="744.00" departLane="best" departSpeed="max">
        <route edges="left1A1 A1A2 A2A3 A3A4 A4top0" />
    </vehicle>
    <vehicle id="car1241" type="car" depart="744.60" departLane="best" departSpeed="max">
        <route edges="D1D0 D0C0 C0B0 B0B1 B1B2 B2B3 B3B4 B4top1" />
    </vehicle>
    <vehicle id="car1242" type="car" depart="745.20" departLane="best" departSpeed="max">
        <route edges="bottom3D0 D0C0 C0B0 B0A0 A0left0" />
    </vehicle>
    <vehicle id="car1243" type="car" depart="745.80" departLane="best" departSpeed="max">
        <route edges="D0D1 D1D2 D2C2 C2B2 B2A2 A2left2" />
    </vehicle>
    <vehicle id="car1244" type="car" depart="746.40" departLane="best" departSpeed="max">
        <route edges="C1C0 C0D0 D0E0 E0E1 E1E2 E2right2" />
    </vehicle>
    <vehicle id="car1245" type="car" depart="747.00" departLane="best" departSpeed="max">
        <route edges="right2E2 E2E1 E1E0 E0right0" />
    </vehicle>
    <vehicle id="truck83" type="truck_truck" depart="747.00" departLane="best" departSpeed="max">
        <route edges="right2E2 E2D2 D2C2 C2B2 B2B1 B1B0 B0C0" />
    </vehicle>
    <vehicle id="moto83" type="moto_motorcycle" depart="747.00" departLane="best" departSpeed="max">
        <route edges="bottom0A0 A0A1 A1left1" />
    </vehicle>
    <vehicle id="car1246" type="car" depart="747.60" departLane="best" departSpeed="max">
        <route edges="top4E4 E4E3 E3E2 E2E1 E1E0 E0right0" />
    </vehicle>
    <vehicle id="car1247" type="car" depart="748.20" departLane="best" departSpeed="max">
        <route edges="bottom1B0 B0B1 B1B2 B2B3 B3C3 C3D3 D3E3 E3right3" />
    </vehicle>
    <vehicle id="car1248" type="car" depart="748.80" departLane="best" departSpeed="max">
        <route edges="bottom2C0 C0C1 C1C2 C2C3 C3C4 C4B4 B4B3" />
    </vehicle>
    <vehicle id="car1249" type="car" depart="749.40" departLane="best" departSpeed="max">
        <route edges="C2C1 C1D1 D1D2 D2D3 D3E3 E3E2" />
    </vehicle>
    <vehicle id="car1250" type="car" depart="750.00" departLane="best" departSpeed="max">
        <route edges="right2E2 E2D2 D2C2 C2B2 B2A2 A2A1 A1A0 A0left0" />
    </vehicle>
    <vehicle id="bus50" type="bus_bus" depart="750.00" departLane="best" departSpeed="max">
        <route edges="E1D1 D1D2 D2D3 D3D4 D4E4 E4top4" />
    </vehicle>
    <vehicle id="car1251" type="car" depart="750.60" departLane="best" departSpeed="max">
        <route edges="top4E4 E4D4 D4C4 C4C3 C3D3" />
    </vehicle>
    <vehicle id="car1252" type="car" depart="751.20" departLane="best" departSpeed="max">
        <route edges="right1E1 E1E2 E2E3 E3E4 E4top4" />
    </vehicle>
    <vehicle id="car1253" type="car" depart="751.80" departLane="best" departSpeed="max">
        <route edges="top4E4 E4E3 E3E2 E2E1 E1D1 D1C1 C1B1 B1A1 A1left1" />
    </vehicle>
    <vehicle id="car1254" type="car" depart="752.40" departLane="best" departSpeed="max">
        <route edges="left2A2 A2A3 A3A4 A4top0" />
    </vehicle>
    <vehicle id="car1255" type="car" depart="753.00" departLane="best" departSpeed="max">
        <route edges="A3B3 B3C3 C3D3 D3E3 E3E4 E4top4" />
    </vehicle>
    <vehicle id="car1256" type="car" depart="753.60" departLane="best" departSpeed="max">
        <route edges="right2E2 E2D2 D2C2 C2C1 C1B1 B1B2 B2C2" />
    </vehicle>
    <vehicle id="car1257" type="car" depart="754.20" departLane="best" departSpeed="max">
        <route edges="right4E4 E4E3 E3E2 E2D2" />
    </vehicle>
    <vehicle id="car1258" type="car" depart="754.80" departLane="best" departSpeed="max">
        <route edges="C0B0 B0B1 B1C1 C1D1 D1D0 D0E0" />
    </vehicle>
    <vehicle id="car1259" type="car" depart="755.40" departLane="best" departSpeed="max">
        <route edges="right3E3 E3E4 E4D4 D4D3" />
    </vehicle>
    <vehicle id="car1260" type="car" depart="756.00" departLane="best" departSpeed="max">
        <route edges="top1B4 B4B3 B3B2 B2B1 B1B0 B0A0 A0bottom0" />
    </vehicle>
    <vehicle id="truck84" type="truck_truck" depart="756.00" departLane="best" departSpeed="max">
        <route edges="C1B1 B1B2 B2C2 C2D2 D2E2 E2E1 E1right1" />
    </vehicle>
    <vehicle id="moto84" type="moto_motorcycle" depart="756.00" departLane="best" departSpeed="max">
        <route edges="top1B4 B4B3 B3B2 B2C2 C2D2" />
    </vehicle>
    <vehicle id="car1261" type="car" depart="756.60" departLane="best" departSpeed="max">
        <route edges="left4A4 A4B4 B4C4 C4D4 D4E4 E4right4" />
    </vehicle>
    <vehicle id="car1262" type="car" depart="757.20" departLane="best" departSpeed="max">
        <route edges="bottom4E0 E0E1 E1E2 E2E3 E3E4 E4D4 D4C4 C4top2" />
    </vehicle>
    <vehicle id="car1263" type="car" depart="757.80" departLane="best" departSpeed="max">
        <route edges="C0D0 D0E0 E0E1 E1E2 E2E3 E3E4 E4top4" />
    </vehicle>
    <vehicle id="car1264" type="car" depart="758.40" departLane="best" departSpeed="max">
        <route edges="top0A4 A4B4 B4C4 C4C3 C3C2 C2B2" />
    </vehicle>
    <vehicle id="car1265" type="car" depart="759.00" departLane="best" departSpeed="max">
        <route edges="D1E1 E1E2 E2D2 D2C2 C2B2" />
    </vehicle>
    <vehicle id="car1266" type="car" depart="759.60" departLane="best" departSpeed="max">
        <route edges="B1A1 A1A2 A2A3 A3A4 A4left4" />
    </vehicle>
    <vehicle id="car1267" type="car" depart="760.20" departLane="best" departSpeed="max">
        <route edges="C2C1 C1B1 B1B2 B2B3 B3C3 C3C4" />
    </vehicle>
    <vehicle id="car1268" type="car" depart="760.80" departLane="best" departSpeed="max">
        <route edges="A0A1 A1A2 A2A3 A3B3 B3C3 C3D3 D3E3 E3right3" />
    </vehicle>
    <vehicle id="car1269" type="car" depart="761.40" departLane="best" departSpeed="max">
        <route edges="C1C2 C2B2 B2A2 A2left2" />
    </vehicle>
    <vehicle id="car1270" type="car" depart="762.00" departLane="best" departSpeed="max">
        <route edges="left4A4 A4B4 B4C4 C4D4 D4E4 E4E3 E3right3" />
    </vehicle>
    <vehicle id="car1271" type="car" depart="762.60" departLane="best" departSpeed="max">
        <route edges="right4E4 E4D4 D4C4 C4C3 C3C2 C2C1 C1B1 B1B2" />
    </vehicle>
    <vehicle id="car1272" type="car" depart="763.20" departLane="best" departSpeed="max">
        <route edges="A1A2 A2B2 B2C2 C2C1 C1C0 C0D0 D0D1" />
    </vehicle>
    <vehicle id="car1273" type="car" depart="763.80" departLane="best" departSpeed="max">
        <route edges="top2C4 C4C3 C3C2 C2C1 C1C0 C0D0 D0E0 E0right0" />
    </vehicle>
    <vehicle id="car1274" type="car" depart="764.40" departLane="best" departSpeed="max">
        <route edges="top3D4 D4C4 C4B4 B4B3 B3C3" />
    </vehicle>
    <vehicle id="car1275" type="car" depart="765.00" departLane="best" departSpeed="max">
        <route edges="B1B2 B2C2 C2C1 C1C0 C0B0 B0bottom1" />
    </vehicle>
    <vehicle id="bus51" type="bus_bus" depart="765.00" departLane="best" departSpeed="max">
        <route edges="C2C3 C3D3 D3D2 D2D1 D1D0 D0C0 C0bottom2" />
    </vehicle>
    <vehicle id="truck85" type="truck_truck" depart="765.00" departLane="best" departSpeed="max">
        <route edges="bottom1B0 B0B1 B1C1 C1D1 D1E1" />
    </vehicle>
    <vehicle id="moto85" type="moto_motorcycle" depart="765.00" departLane="best" departSpeed="max">
        <route edges="E3D3 D3C3 C3B3 B3A3 A3left3" />
    </vehicle>
    <vehicle id="car1276" type="car" depart="765.60" departLane="best" departSpeed="max">
        <route edges="top3D4 D4D3 D3D2 D2D1 D1D0 D0E0 E0right0" />
    </vehicle>
    <vehicle id="car1277" type="car" depart="766.20" departLane="best" departSpeed="max">
        <route edges="top3D4 D4D3 D3D2 D2C2" />
    </vehicle>
    <vehicle id="car1278" type="car" depart="766.80" departLane="best" departSpeed="max">
        <route edges="C0B0 B0B1 B1B2 B2B3 B3B4 B4C4 C4D4 D4E4 E4right4" />
    </vehicle>
    <vehicle id="car1279" type="car" depart="767.40" departLane="best" departSpeed="max">
        <route edges="left3A3 A3B3 B3C3 C3D3 D3E3 E3right3" />
    </vehicle>
    <vehicle id="car1280" type="car" depart="768.00" departLane="best" departSpeed="max">
        <route edges="right2E2 E2D2 D2C2 C2B2 B2A2 A2A3 A3A4 A4left4" />
    </vehicle>
    <vehicle id="car1281" type="car" depart="768.60" departLane="best" departSpeed="max">
        <route edges="left0A0 A0A1 A1A2 A2A3 A3left3" />
    </vehicle>
    <vehicle id="car1282" type="car" depart="769.20" departLane="best" departSpeed="max">
        <route edges="D1E1 E1E2 E2D2 D2D3 D3E3" />
    </vehicle>
    <vehicle id="car1283" type="car" depart="769.80" departLane="best" departSpeed="max">
        <route edges="B2B3 B3B4 B4C4 C4D4 D4top3" />
    </vehicle>
    <vehicle id="car1284" type="car" depart="770.40" departLane="best" departSpeed="max">
        <route edges="top3D4 D4E4 E4right4" />
    </vehicle>
    <vehicle id="car1285" type="car" depart="771.00" departLane="best" departSpeed="max">
        <route edges="E1E0 E0D0 D0D1 D1D2 D2D3 D3D4 D4E4 E4top4" />
    </vehicle>
    <vehicle id="car1286" type="car" depart="771.60" departLane="best" departSpeed="max">
        <route edges="top3D4 D4D3 D3D2 D2D1 D1D0 D0C0 C0B0 B0A0 A0bottom0" />
    </vehicle>
    <vehicle id="car1287" type="car" depart="772.20" departLane="best" departSpeed="max">
        <route edges="left0A0 A0B0 B0C0 C0D0 D0E0 E0E1 E1E2 E2E3 E3right3" />
    </vehicle>
    <vehicle id="car1288" type="car" depart="772.80" departLane="best" departSpeed="max">
        <route edges="top3D4 D4C4 C4B4 B4A4 A4left4" />
    </vehicle>
    <vehicle id="car1289" type="car" depart="773.40" departLane="best" departSpeed="max">
        <route edges="bottom4E0 E0E1 E1E2 E2E3 E3E4 E4D4" />
    </vehicle>
    <vehicle id="car1290" type="car" depart="774.00" departLane="best" departSpeed="max">
        <route edges="B3B2 B2B1 B1B0 B0C0 C0D0 D0E0 E0bottom4" />
    </vehicle>
    <vehicle id="truck86" type="truck_truck" depart="774.00" departLane="best" departSpeed="max">
        <route edges="C0B0 B0A0 A0left0" />
    </vehicle>
    <vehicle id="moto86" type="moto_motorcycle" depart="774.00" departLane="best" departSpeed="max">
        <route edges="bottom2C0 C0C1 C1C2 C2D2 D2E2 E2right2" />
    </vehicle>
    <vehicle id="car1291" type="car" depart="774.60" departLane="best" departSpeed="max">
        <route edges="C3B3 B3B4 B4C4 C4D4 D4E4 E4top4" />
    </vehicle>
    <vehicle id="car1292" type="car" depart="775.20" departLane="best" departSpeed="max">
        <route edges="B4C4 C4D4 D4E4 E4E3 E3E2 E2right2" />
    </vehicle>
    <vehicle id="car1293" type="car" depart="775.80" departLane="best" departSpeed="max">
        <route edges="B0C0 C0D0 D0D1 D1D2 D2D3 D3D4 D4top3" />
    </vehicle>
    <vehicle id="car1294" type="car" depart="776.40" departLane="best" departSpeed="max">
        <route edges="left2A2 A2B2 B2C2 C2D2 D2E2 E2right2" />
    </vehicle>
    <vehicle id="car1295" type="car" depart="777.00" departLane="best" departSpeed="max">
        <route edges="bottom0A0 A0A1 A1A2 A2A3 A3A4 A4top0" />
    </vehicle>
    <vehicle id="car1296" type="car" depart="777.60" departLane="best" departSpeed="max">
        <route edges="C3C4 C4B4 B4A4 A4A3 A3A2 A2A1 A1A0" />
    </vehicle>
    <vehicle id="car1297" type="car" depart="778.20" departLane="best" departSpeed="max">
        <route edges="C4B4 B4A4 A4A3 A3A2 A2A1 A1left1" />
    </vehicle>
    <vehicle id="car1298" type="car" depart="778.80" departLane="best" departSpeed="max">
        <route edges="A0A1 A1A2 A2A3 A3A4 A4B4 B4B3" />
    </vehicle>
    <vehicle id="car1299" type="car" depart="779.40" departLane="best" departSpeed="max">
        <route edges="right0E0 E0E1 E1E2 E2E3 E3E4 E4right4" />
    </vehicle>
    <vehicle id="car1300" type="car" depart="780.00" departLane="best" departSpeed="max">
        <route edges="top0A4 A4B4 B4C4 C4C3 C3C2 C2B2" />
    </vehicle>
    <vehicle id="bus52" type="bus_bus" depart="780.00" departLane="best" departSpeed="max">
        <route edges="A4A3 A3A2 A2A1 A1A0 A0bottom0" />
    </vehicle>
    <vehicle id="car1301" type="car" depart="780.60" departLane="best" departSpeed="max">
        <route edges="E0E1 E1E2 E2E3 E3D3 D3C3 C3C4 C4D4" />
    </vehicle>
    <vehicle id="car1302" type="car" depart="781.20" departLane="best" departSpeed="max">
        <route edges="top0A4 A4A3 A3A2 A2B2 B2C2 C2D2 D2D1" />
    </vehicle>
    <vehicle id="car1303" type="car" depart="781.80" departLane="best" departSpeed="max">
        <route edges="B0A0 A0A1 A1B1 B1C1 C1D1 D1E1 E1E2 E2D2" />
    </vehicle>
    <vehicle id="car1304" type="car" depart="782.40" departLane="best" departSpeed="max">
        <route edges="D1D0 D0C0 C0C1 C1B1 B1B0" />
    </vehicle>
    <vehicle id="car1305" type="car" depart="783.00" departLane="best" departSpeed="max">
        <route edges="top3D4 D4D3 D3D2 D2D1 D1C1 C1B1 B1A1 A1A2" />
    </vehicle>
    <vehicle id="truck87" type="truck_truck" depart="783.00" departLane="best" departSpeed="max">
        <route edges="top2C4 C4C3 C3C2 C2C1 C1C0 C0D0" />
    </vehicle>
    <vehicle id="moto87" type="moto_motorcycle" depart="783.00" departLane="best" departSpeed="max">
        <route edges="top2C4 C4C3 C3C2 C2B2 B2A2 A2left2" />
    </vehicle>
    <vehicle id="car1306" type="car" depart="783.60" departLane="best" departSpeed="max">
        <route edges="right0E0 E0D0 D0C0 C0C1 C1C2 C2C3 C3C4 C4D4" />
    </vehicle>
    <vehicle id="car1307" type="car" depart="784.20" departLane="best" departSpeed="max">
        <route edges="top1B4 B4B3 B3B2 B2B1 B1A1 A1left1" />
    </vehicle>
    <vehicle id="car1308" type="car" depart="784.80" departLane="best" departSpeed="max">
        <route edges="left0A0 A0B0 B0C0 C0D0 D0bottom3" />
    </vehicle>
    <vehicle id="car1309" type="car" depart="785.40" departLane="best" departSpeed="max">
        <route edges="top2C4 C4C3 C3B3 B3A3 A3A4" />
    </vehicle>
    <vehicle id="car1310" type="car" depart="786.00" departLane="best" departSpeed="max">
        <route edges="top1B4 B4B3 B3A3 A3A2" />
    </vehicle>
    <vehicle id="car1311" type="car" depart="786.60" departLane="best" departSpeed="max">
        <route edges="B1B2 B2B3 B3B4 B4A4 A4A3" />
    </vehicle>
    <vehicle id="car1312" type="car" depart="787.20" departLane="best" departSpeed="max">
        <route edges="C1B1 B1B2 B2B3 B3B4 B4C4 C4D4 D4D3" />
    </vehicle>
    <vehicle id="car1313" type="car" depart="787.80" departLane="best" departSpeed="max">
        <route edges="left4A4 A4B4 B4C4 C4D4 D4top3" />
    </vehicle>
    <vehicle id="car1314" type="car" depart="788.40" departLane="best" departSpeed="max">
        <route edges="C4C3 C3C2 C2C1 C1B1 B1B0 B0C0" />
    </vehicle>
    <vehicle id="car1315" type="car" depart="789.00" departLane="best" departSpeed="max">
        <route edges="C3B3 B3A3 A3A2 A2A1 A1A0 A0left0" />
    </vehicle>
    <vehicle id="car1316" type="car" depart="789.60" departLane="best" departSpeed="max">
        <route edges="bottom4E0 E0E1 E1right1" />
    </vehicle>
    <vehicle id="car1317" type="car" depart="790.20" departLane="best" departSpeed="max">
        <route edges="E3E2 E2E1 E1E0 E0D0 D0C0 C0B0 B0bottom1" />
    </vehicle>
    <vehicle id="car1318" type="car" depart="790.80" departLane="best" departSpeed="max">
        <route edges="left2A2 A2B2 B2C2 C2D2 D2D1 D1D0 D0bottom3" />
    </vehicle>
    <vehicle id="car1319" type="car" depart="791.40" departLane="best" departSpeed="max">
        <route edges="C1C0 C0B0 B0A0 A0bottom0" />
    </vehicle>
    <vehicle id="car1320" type="car" depart="792.00" departLane="best" departSpeed="max">
        <route edges="B4C4 C4C3 C3C2 C2C1 C1C0 C0B0 B0bottom1" />
    </vehicle>
    <vehicle id="truck88" type="truck_truck" depart="792.00" departLane="best" departSpeed="max">
        <route edges="A0A1 A1A2 A2B2 B2C2 C2D2 D2E2 E2E1 E1D1" />
    </vehicle>
    <vehicle id="moto88" type="moto_motorcycle" depart="792.00" departLane="best" departSpeed="max">
        <route edges="B2B1 B1C1 C1D1 D1E1 E1E2 E2E3 E3E4 E4top4" />
    </vehicle>
    <vehicle id="car1321" type="car" depart="792.60" departLane="best" departSpeed="max">
        <route edges="B0B1 B1C1 C1D1 D1E1 E1right1" />
    </vehicle>
    <vehicle id="car1322" type="car" depart="793.20" departLane="best" departSpeed="max">
        <route edges="D1E1 E1E2 E2E3 E3E4 E4D4 D4C4 C4B4 B4top1" />
    </vehicle>
    <vehicle id="car1323" type="car" depart="793.80" departLane="best" departSpeed="max">
        <route edges="bottom1B0 B0B1 B1B2 B2C2 C2D2 D2D3" />
    </vehicle>
    <vehicle id="car1324" type="car" depart="794.40" departLane="best" departSpeed="max">
        <route edges="B1A1 A1A2 A2A3 A3A4 A4B4 B4C4 C4C3" />
    </vehicle>
    <vehicle id="car1325" type="car" depart="795.00" departLane="best" departSpeed="max">
        <route edges="C0D0 D0E0 E0E1 E1E2 E2right2" />
    </vehicle>
    <vehicle id="bus53" type="bus_bus" depart="795.00" departLane="best" departSpeed="max">
        <route edges="bottom2C0 C0C1 C1C2 C2C3 C3D3 D3E3 E3right3" />
    </vehicle>
    <vehicle id="car1326" type="car" depart="795.60" departLane="best" departSpeed="max">
        <route edges="D4E4 E4E3 E3E2 E2E1 E1E0 E0D0 D0C0 C0bottom2" />
    </vehicle>
    <vehicle id="car1327" type="car" depart="796.20" departLane="best" departSpeed="max">
        <route edges="C4C3 C3C2 C2C1 C1C0 C0bottom2" />
    </vehicle>
    <vehicle id="car1328" type="car" depart="796.80" departLane="best" departSpeed="max">
        <route edges="C2C3 C3B3 B3B2 B2B1 B1B0 B0A0" />
    </vehicle>
    <vehicle id="car1329" type="car" depart="797.40" departLane="best" departSpeed="max">
        <route edges="A4A3 A3A2 A2A1 A1A0 A0B0 B0C0 C0D0 D0E0 E0bottom4" />
    </vehicle>
    <vehicle id="car1330" type="car" depart="798.00" departLane="best" departSpeed="max">
        <route edges="left3A3 A3A2 A2A1 A1left1" />
    </vehicle>
    <vehicle id="car1331" type="car" depart="798.60" departLane="best" departSpeed="max">
        <route edges="top3D4 D4D3 D3D2 D2D1 D1D0 D0E0" />
    </vehicle>
    <vehicle id="car1332" type="car" depart="799.20" departLane="best" departSpeed="max">
        <route edges="bottom3D0 D0D1 D1E1 E1right1" />
    </vehicle>
    <vehicle id="car1333" type="car" depart="799.80" departLane="best" departSpeed="max">
        <route edges="right3E3 E3D3 D3C3 C3B3 B3B4 B4top1" />
    </vehicle>
    <vehicle id="car1334" type="car" depart="800.40" departLane="best" departSpeed="max">
        <route edges="bottom3D0 D0D1 D1D2 D2E2 E2right2" />
    </vehicle>
    <vehicle id="car1335" type="car" depart="801.00" departLane="best" departSpeed="max">
        <route edges="bottom1B0 B0B1 B1B2 B2C2 C2D2 D2E2 E2right2" />
    </vehicle>
    <vehicle id="truck89" type="truck_truck" depart="801.00" departLane="best" departSpeed="max">
        <route edges="D1D2 D2D3 D3C3 C3B3 B3A3 A3left3" />
    </vehicle>
    <vehicle id="moto89" type="moto_motorcycle" depart="801.00" departLane="best" departSpeed="max">
        <route edges="bottom2C0 C0C1 C1D1 D1D2" />
    </vehicle>
    <vehicle id="car1336" type="car" depart="801.60" departLane="best" departSpeed="max">
        <route edges="bottom1B0 B0A0 A0A1 A1B1" />
    </vehicle>
    <vehicle id="car1337" type="car" depart="802.20" departLane="best" departSpeed="max">
        <route edges="top1B4 B4C4 C4D4 D4top3" />
    </vehicle>
    <vehicle id="car1338" type="car" depart="802.80" departLane="best" departSpeed="max">
        <route edges="bottom2C0 C0C1 C1C2 C2C3 C3D3 D3E3 E3E4" />
    </vehicle>
    <vehicle id="car1339" type="car" depart="803.40" departLane="best" departSpeed="max">
        <route edges="right2E2 E2E3 E3D3 D3D2" />
    </vehicle>
    <vehicle id="car1340" type="car" depart="804.00" departLane="best" departSpeed="max">
        <route edges="left1A1 A1A2 A2A3" />
    </vehicle>
    <vehicle id="car1341" type="car" depart="804.60" departLane="best" departSpeed="max">
        <route edges="right1E1 E1D1 D1C1 C1B1 B1A1 A1A2 A2A3 A3left3" />
    </vehicle>
    <vehicle id="car1342" type="car" depart="805.20" departLane="best" departSpeed="max">
        <route edges="right3E3 E3D3 D3C3 C3B3 B3A3 A3A2 A2B2" />
    </vehicle>
    <vehicle id="car1343" type="car" depart="805.80" departLane="best" departSpeed="max">
        <route edges="E3E2 E2D2 D2D3 D3D4 D4E4 E4top4" />
    </vehicle>
    <vehicle id="car1344" type="car" depart="806.40" departLane="best" departSpeed="max">
        <route edges="left1A1 A1B1 B1C1 C1D1 D1E1 E1right1" />
    </vehicle>
    <vehicle id="car1345" type="car" depart="807.00" departLane="best" departSpeed="max">
        <route edges="C4B4 B4B3 B3C3 C3D3 D3E3 E3right3" />
    </vehicle>
    <vehicle id="car1346" type="car" depart="807.60" departLane="best" departSpeed="max">
        <route edges="top1B4 B4B3 B3B2 B2B1 B1A1 A1A0" />
    </vehicle>
    <vehicle id="car1347" type="car" depart="808.20" departLane="best" departSpeed="max">
        <route edges="E1D1 D1C1 C1B1 B1B2 B2B3 B3B4 B4top1" />
    </vehicle>
    <vehicle id="car1348" type="car" depart="808.80" departLane="best" departSpeed="max">
        <route edges="D2D3 D3C3 C3C2 C2C1 C1C0 C0B0 B0B1" />
    </vehicle>
    <vehicle id="car1349" type="car" depart="809.40" departLane="best" departSpeed="max">
        <route edges="bottom0A0 A0A1 A1A2 A2B2 B2C2 C2D2 D2E2 E2right2" />
    </vehicle>
    <vehicle id="car1350" type="car" depart="810.00" departLane="best" departSpeed="max">
        <route edges="right2E2 E2E1 E1D1 D1C1" />
    </vehicle>
    <vehicle id="bus54" type="bus_bus" depart="810.00" departLane="best" departSpeed="max">
        <route edges="bottom4E0 E0E1 E1E2 E2E3 E3E4 E4D4 D4C4 C4B4 B4A4 A4top0" />
    </vehicle>
    <vehicle id="truck90" type="truck_truck" depart="810.00" departLane="best" departSpeed="max">
        <route edges="left1A1 A1B1 B1C1 C1D1 D1D2 D2E2" />
    </vehicle>
    <vehicle id="moto90" type="moto_motorcycle" depart="810.00" departLane="best" departSpeed="max">
        <route edges="left4A4 A4B4 B4top1" />
    </vehicle>
    <vehicle id="car1351" type="car" depart="810.60" departLane="best" departSpeed="max">
        <route edges="bottom2C0 C0C1 C1C2 C2C3 C3C4 C4B4 B4top1" />
    </vehicle>
    <vehicle id="car1352" type="car" depart="811.20" departLane="best" departSpeed="max">
        <route edges="E2E3 E3D3 D3C3 C3B3 B3A3 A3A2 A2left2" />
    </vehicle>
    <vehicle id="car1353" type="car" depart="811.80" departLane="best" departSpeed="max">
        <route edges="left0A0 A0B0 B0C0 C0D0 D0E0 E0bottom4" />
    </vehicle>
    <vehicle id="car1354" type="car" depart="812.40" departLane="best" departSpeed="max">
        <route edges="top2C4 C4C3 C3D3 D3E3 E3right3" />
    </vehicle>
    <vehicle id="car1355" type="car" depart="813.00" departLane="best" departSpeed="max">
        <route edges="bottom4E0 E0E1 E1D1 D1C1 C1B1 B1A1 A1left1" />
    </vehicle>
    <vehicle id="car1356" type="car" depart="813.60" departLane="best" departSpeed="max">
        <route edges="D0E0 E0E1 E1E2 E2E3 E3E4 E4D4 D4C4 C4B4" />
    </vehicle>
    <vehicle id="car1357" type="car" depart="814.20" departLane="best" departSpeed="max">
        <route edges="D3D2 D2C2 C2B2 B2B3 B3B4 B4top1" />
    </vehicle>
    <vehicle id="car1358" type="car" depart="814.80" departLane="best" departSpeed="max">
        <route edges="D0C0 C0B0 B0A0 A0A1 A1A2 A2left2" />
    </vehicle>
    <vehicle id="car1359" type="car" depart="815.40" departLane="best" departSpeed="max">
        <route edges="left0A0 A0B0 B0C0 C0D0 D0D1 D1D2 D2D3 D3D4 D4C4" />
    </vehicle>
    <vehicle id="car1360" type="car" depart="816.00" departLane="best" departSpeed="max">
        <route edges="A2A3 A3A4 A4B4 B4C4 C4D4 D4E4 E4E3 E3D3" />
    </vehicle>
    <vehicle id="car1361" type="car" depart="816.60" departLane="best" departSpeed="max">
        <route edges="D2E2 E2E3 E3E4 E4D4 D4C4 C4B4 B4A4 A4left4" />
    </vehicle>
    <vehicle id="car1362" type="car" depart="817.20" departLane="best" departSpeed="max">
        <route edges="right0E0 E0E1 E1E2 E2E3 E3right3" />
    </vehicle>
    <vehicle id="car1363" type="car" depart="817.80" departLane="best" departSpeed="max">
        <route edges="top1B4 B4B3 B3B2 B2B1 B1B0 B0A0 A0bottom0" />
    </vehicle>
    <vehicle id="car1364" type="car" depart="818.40" departLane="best" departSpeed="max">
        <route edges="right3E3 E3D3 D3C3 C3B3 B3B2 B2B1 B1B0 B0bottom1" />
    </vehicle>
    <vehicle id="car1365" type="car" depart="819.00" departLane="best" departSpeed="max">
        <route edges="D0D1 D1D2 D2C2 C2B2" />
    </vehicle>
    <vehicle id="truck91" type="truck_truck" depart="819.00" departLane="best" departSpeed="max">
        <route edges="D2D3 D3D4 D4top3" />
    </vehicle>
    <vehicle id="moto91" type="moto_motorcycle" depart="819.00" departLane="best" departSpeed="max">
        <route edges="left1A1 A1A0 A0bottom0" />
    </vehicle>
    <vehicle id="car1366" type="car" depart="819.60" departLane="best" departSpeed="max">
        <route edges="left4A4 A4A3 A3A2 A2A1 A1left1" />
    </vehicle>
    <vehicle id="car1367" type="car" depart="820.20" departLane="best" departSpeed="max">
        <route edges="top0A4 A4A3 A3A2 A2left2" />
    </vehicle>
    <vehicle id="car1368" type="car" depart="820.80" departLane="best" departSpeed="max">
        <route edges="top4E4 E4E3 E3E2 E2E1 E1E0 E0D0 D0C0 C0bottom2" />
    </vehicle>
    <vehicle id="car1369" type="car" depart="821.40" departLane="best" departSpeed="max">
        <route edges="right3E3 E3D3 D3C3 C3B3 B3B2 B2B1 B1B0 B0A0" />
    </vehicle>
    <vehicle id="car1370" type="car" depart="822.00" departLane="best" departSpeed="max">
        <route edges="E3D3 D3D2 D2C2" />
    </vehicle>
    <vehicle id="car1371" type="car" depart="822.60" departLane="best" departSpeed="max">
        <route edges="C0D0 D0D1 D1D2 D2D3 D3D4 D4C4 C4B4 B4A4 A4left4" />
    </vehicle>
    <vehicle id="car1372" type="car" depart="823.20" departLane="best" departSpeed="max">
        <route edges="right3E3 E3D3 D3D2 D2D1 D1D0 D0E0 E0E1" />
    </vehicle>
    <vehicle id="car1373" type="car" depart="823.80" departLane="best" departSpeed="max">
        <route edges="right3E3 E3D3 D3C3 C3B3" />
    </vehicle>
    <vehicle id="car1374" type="car" depart="824.40" departLane="best" departSpeed="max">
        <route edges="B4A4 A4A3 A3A2 A2B2 B2B1 B1A1" />
    </vehicle>
    <vehicle id="car1375" type="car" depart="825.00" departLane="best" departSpeed="max">
        <route edges="bottom2C0 C0C1 C1C2 C2B2 B2A2 A2left2" />
    </vehicle>
    <vehicle id="bus55" type="bus_bus" depart="825.00" departLane="best" departSpeed="max">
        <route edges="B2C2 C2D2 D2E2 E2E1 E1E0 E0bottom4" />
    </vehicle>
    <vehicle id="car1376" type="car" depart="825.60" departLane="best" departSpeed="max">
        <route edges="right4E4 E4E3 E3E2 E2right2" />
    </vehicle>
    <vehicle id="car1377" type="car" depart="826.20" departLane="best" departSpeed="max">
        <route edges="right3E3 E3E2 E2E1 E1right1" />
    </vehicle>
    <vehicle id="car1378" type="car" depart="826.80" departLane="best" departSpeed="max">
        <route edges="C3C4 C4D4 D4D3 D3D2 D2D1 D1D0 D0C0 C0bottom2" />
    </vehicle>
    <vehicle id="car1379" type="car" depart="827.40" departLane="best" departSpeed="max">
        <route edges="top2C4 C4D4 D4E4" />
    </vehicle>
    <vehicle id="car1380" type="car" depart="828.00" departLane="best" departSpeed="max">
        <route edges="D0C0 C0C1 C1D1 D1E1 E1right1" />
    </vehicle>
    <vehicle id="truck92" type="truck_truck" depart="828.00" departLane="best" departSpeed="max">
        <route edges="top0A4 A4A3 A3A2 A2B2 B2B1" />
    </vehicle>
    <vehicle id="moto92" type="moto_motorcycle" depart="828.00" departLane="best" departSpeed="max">
        <route edges="A2A3 A3B3 B3C3 C3D3 D3E3 E3E2 E2E1 E1right1" />
    </vehicle>
    <vehicle id="car1381" type="car" depart="828.60" departLane="best" departSpeed="max">
        <route edges="bottom2C0 C0C1 C1D1 D1D2" />
    </vehicle>
    <vehicle id="car1382" type="car" depart="829.20" departLane="best" departSpeed="max">
        <route edges="B2B3 B3A3 A3A2 A2A1 A1A0 A0bottom0" />
    </vehicle>
    <vehicle id="car1383" type="car" depart="829.80" departLane="best" departSpeed="max">
        <route edges="C0B0 B0B1 B1B2 B2C2 C2D2 D2E2 E2right2" />
    </vehicle>
    <vehicle id="car1384" type="car" depart="830.40" departLane="best" departSpeed="max">
        <route edges="left0A0 A0B0 B0B1 B1B2 B2B3" />
    </vehicle>
    <vehicle id="car1385" type="car" depart="831.00" departLane="best" departSpeed="max">
        <route edges="B4B3 B3C3 C3D3 D3E3 E3E2" />
    </vehicle>
    <vehicle id="car1386" type="car" depart="831.60" departLane="best" departSpeed="max">
        <route edges="right0E0 E0D0 D0D1 D1D2 D2D3 D3E3" />
    </vehicle>
    <vehicle id="car1387" type="car" depart="832.20" departLane="best" departSpeed="max">
        <route edges="D0E0 E0E1 E1E2 E2E3 E3E4 E4D4 D4C4 C4B4 B4B3" />
    </vehicle>
    <vehicle id="car1388" type="car" depart="832.80" departLane="best" departSpeed="max">
        <route edges="top3D4 D4D3 D3D2 D2E2 E2E3" />
    </vehicle>
    <vehicle id="car1389" type="car" depart="833.40" departLane="best" departSpeed="max">
        <route edges="left2A2 A2B2 B2C2 C2C3 C3D3 D3D2" />
    </vehicle>
    <vehicle id="car1390" type="car" depart="834.00" departLane="best" departSpeed="max">
        <route edges="A1A2 A2B2 B2C2 C2D2 D2E2 E2E1 E1E0 E0right0" />
    </vehicle>
    <vehicle id="car1391" type="car" depart="834.60" departLane="best" departSpeed="max">
        <route edges="right1E1 E1D1 D1C1 C1B1 B1A1 A1A0 A0B0" />
    </vehicle>
    <vehicle id="car1392" type="car" depart="835.20" departLane="best" departSpeed="max">
        <route edges="top1B4 B4C4 C4D4 D4D3 D3D2 D2C2" />
    </vehicle>
    <vehicle id="car1393" type="car" depart="835.80" departLane="best" departSpeed="max">
        <route edges="left0A0 A0B0" />
    </vehicle>
    <vehicle id="car1394" type="car" depart="836.40" departLane="best" departSpeed="max">
        <route edges="C3D3 D3E3 E3E2 E2E1 E1D1" />
    </vehicle>
    <vehicle id="car1395" type="car" depart="837.00" departLane="best" departSpeed="max">
        <route edges="D1D2 D2D3 D3D4 D4E4 E4right4" />
    </vehicle>
    <vehicle id="truck93" type="truck_truck" depart="837.00" departLane="best" departSpeed="max">
        <route edges="bottom1B0 B0A0 A0A1" />
    </vehicle>
    <vehicle id="moto93" type="moto_motorcycle" depart="837.00" departLane="best" departSpeed="max">
        <route edges="left0A0 A0B0 B0C0 C0D0 D0E0 E0bottom4" />
    </vehicle>
    <vehicle id="car1396" type="car" depart="837.60" departLane="best" departSpeed="max">
        <route edges="left2A2 A2B2 B2C2 C2C1 C1C0 C0B0" />
    </vehicle>
    <vehicle id="car1397" type="car" depart="838.20" departLane="best" departSpeed="max">
        <route edges="E0D0 D0C0 C0B0 B0B1 B1B2 B2B3" />
    </vehicle>
    <vehicle id="car1398" type="car" depart="838.80" departLane="best" departSpeed="max">
        <route edges="C3D3 D3D2 D2D1 D1C1 C1B1" />
    </vehicle>
    <vehicle id="car1399" type="car" depart="839.40" departLane="best" departSpeed="max">
        <route edges="left3A3 A3B3 B3C3 C3D3 D3E3 E3E2 E2E1 E1right1" />
    </vehicle>
    <vehicle id="car1400" type="car" depart="840.00" departLane="best" departSpeed="max">
        <route edges="E1E2 E2D2 D2C2 C2B2 B2A2 A2A1 A1left1" />
    </vehicle>
    <vehicle id="bus56" type="bus_bus" depart="840.00" departLane="best" departSpeed="max">
        <route edges="B3C3 C3C2 C2C1 C1B1 B1A1 A1A0 A0B0" />
    </vehicle>
    <vehicle id="car1401" type="car" depart="840.60" departLane="best" departSpeed="max">
        <route edges="bottom2C0 C0C1 C1C2 C2D2 D2E2" />
    </vehicle>
    <vehicle id="car1402" type="car" depart="841.20" departLane="best" departSpeed="max">
        <route edges="right4E4 E4D4 D4C4 C4B4 B4B3 B3C3" />
    </vehicle>
    <vehicle id="car1403" type="car" depart="841.80" departLane="best" departSpeed="max">
        <route edges="left2A2 A2B2 B2C2 C2D2 D2D1 D1D0 D0bottom3" />
    </vehicle>
    <vehicle id="car1404" type="car" depart="842.40" departLane="best" departSpeed="max">
        <route edges="D1D0 D0C0 C0B0 B0A0 A0A1 A1left1" />
    </vehicle>
    <vehicle id="car1405" type="car" depart="843.00" departLane="best" departSpeed="max">
        <route edges="A4A3 A3B3 B3C3 C3D3 D3E3 E3E4 E4top4" />
    </vehicle>
    <vehicle id="car1406" type="car" depart="843.60" departLane="best" departSpeed="max">
        <route edges="left2A2 A2B2 B2C2 C2D2 D2E2 E2right2" />
    </vehicle>
    <vehicle id="car1407" type="car" depart="844.20" departLane="best" departSpeed="max">
        <route edges="top1B4 B4B3 B3B2 B2B1 B1B0 B0bottom1" />
    </vehicle>
    <vehicle id="car1408" type="car" depart="844.80" departLane="best" departSpeed="max">
        <route edges="B3B4 B4C4 C4D4 D4E4 E4E3 E3E2 E2E1 E1E0 E0bottom4" />
    </vehicle>
    <vehicle id="car1409" type="car" depart="845.40" departLane="best" departSpeed="max">
        <route edges="top1B4 B4B3 B3B2 B2C2 C2D2 D2E2 E2E1 E1D1" />
    </vehicle>
    <vehicle id="car1410" type="car" depart="846.00" departLane="best" departSpeed="max">
        <route edges="right2E2 E2D2 D2D1 D1D0 D0bottom3" />
    </vehicle>
    <vehicle id="truck94" type="truck_truck" depart="846.00" departLane="best" departSpeed="max">
        <route edges="left0A0 A0B0 B0bottom1" />
    </vehicle>
    <vehicle id="moto94" type="moto_motorcycle" depart="846.00" departLane="best" departSpeed="max">
        <route edges="bottom1B0 B0B1 B1B2 B2B3 B3B4 B4C4 C4D4 D4top3" />
    </vehicle>
    <vehicle id="car1411" type="car" depart="846.60" departLane="best" departSpeed="max">
        <route edges="left2A2 A2B2 B2C2 C2D2 D2D3 D3D4" />
    </vehicle>
    <vehicle id="car1412" type="car" depart="847.20" departLane="best" departSpeed="max">
        <route edges="left4A4 A4B4 B4C4 C4D4 D4D3 D3D2 D2D1" />
    </vehicle>
    <vehicle id="car1413" type="car" depart="847.80" departLane="best" departSpeed="max">
        <route edges="top4E4 E4D4 D4C4 C4B4 B4A4 A4top0" />
    </vehicle>
    <vehicle id="car1414" type="car" depart="848.40" departLane="best" departSpeed="max">
        <route edges="E3D3 D3C3 C3C4 C4B4 B4B3" />
    </vehicle>
    <vehicle id="car1415" type="car" depart="849.00" departLane="best" departSpeed="max">
        <route edges="A2A3 A3A4 A4B4 B4C4 C4D4 D4top3" />
    </vehicle>
    <vehicle id="car1416" type="car" depart="849.60" departLane="best" departSpeed="max">
        <route edges="bottom4E0 E0E1 E1E2 E2E3 E3D3 D3C3 C3B3 B3A3 A3left3" />
    </vehicle>
    <vehicle id="car1417" type="car" depart="850.20" departLane="best" departSpeed="max">
        <route edges="right0E0 E0D0 D0C0 C0B0 B0A0 A0A1 A1A2 A2A3 A3A4 A4left4" />
    </vehicle>
    <vehicle id="car1418" type="car" depart="850.80" departLane="best" departSpeed="max">
        <route edges="bottom3D0 D0E0 E0right0" />
    </vehicle>
    <vehicle id="car1419" type="car" depart="851.40" departLane="best" departSpeed="max">
        <route edges="top1B4 B4C4 C4D4 D4D3 D3C3" />
    </vehicle>
    <vehicle id="car1420" type="car" depart="852.00" departLane="best" departSpeed="max">
        <route edges="bottom2C0 C0C1 C1D1 D1E1 E1E2 E2D2" />
    </vehicle>
    <vehicle id="car1421" type="car" depart="852.60" departLane="best" departSpeed="max">
        <route edges="right4E4 E4E3 E3E2 E2right2" />
    </vehicle>
    <vehicle id="car1422" type="car" depart="853.20" departLane="best" departSpeed="max">
        <route edges="C0C1 C1B1 B1A1 A1left1" />
    </vehicle>
    <vehicle id="car1423" type="car" depart="853.80" departLane="best" departSpeed="max">
        <route edges="B2C2 C2C3 C3C4 C4B4 B4A4 A4top0" />
    </vehicle>
    <vehicle id="car1424" type="car" depart="854.40" departLane="best" departSpeed="max">
        <route edges="right3E3 E3E2 E2E1 E1E0 E0bottom4" />
    </vehicle>
    <vehicle id="car1425" type="car" depart="855.00" departLane="best" departSpeed="max">
        <route edges="C0C1 C1C2 C2C3 C3D3 D3D4" />
    </vehicle>
    <vehicle id="bus57" type="bus_bus" depart="855.00" departLane="best" departSpeed="max">
        <route edges="left4A4 A4A3 A3A2 A2B2" />
    </vehicle>
    <vehicle id="truck95" type="truck_truck" depart="855.00" departLane="best" departSpeed="max">
        <route edges="left2A2 A2B2 B2C2 C2D2 D2E2 E2E1 E1E0 E0bottom4" />
    </vehicle>
    <vehicle id="moto95" type="moto_motorcycle" depart="855.00" departLane="best" departSpeed="max">
        <route edges="D3D4 D4C4 C4B4 B4B3 B3B2" />
    </vehicle>
    <vehicle id="car1426" type="car" depart="855.60" departLane="best" departSpeed="max">
        <route edges="D3C3 C3B3 B3A3 A3A2 A2A1 A1left1" />
    </vehicle>
    <vehicle id="car1427" type="car" depart="856.20" departLane="best" departSpeed="max">
        <route edges="D3E3 E3E2 E2E1 E1D1 D1D0 D0E0 E0E1" />
    </vehicle>
    <vehicle id="car1428" type="car" depart="856.80" departLane="best" departSpeed="max">
        <route edges="D1E1 E1E0 E0right0" />
    </vehicle>
    <vehicle id="car1429" type="car" depart="857.40" departLane="best" departSpeed="max">
        <route edges="D2E2 E2E3 E3E4 E4D4 D4C4 C4B4 B4A4 A4top0" />
    </vehicle>
    <vehicle id="car1430" type="car" depart="858.00" departLane="best" departSpeed="max">
        <route edges="bottom0A0 A0A1 A1A2 A2B2 B2C2 C2D2 D2E2 E2right2" />
    </vehicle>
    <vehicle id="car1431" type="car" depart="858.60" departLane="best" departSpeed="max">
        <route edges="left0A0 A0B0 B0C0 C0D0 D0D1 D1D2 D2D3 D3D4 D4E4 E4E3" />
    </vehicle>
    <vehicle id="car1432" type="car" depart="859.20" departLane="best" departSpeed="max">
        <route edges="A4B4 B4C4 C4D4 D4E4 E4E3 E3D3" />
    </vehicle>
    <vehicle id="car1433" type="car" depart="859.80" departLane="best" departSpeed="max">
        <route edges="bottom2C0 C0C1 C1C2 C2D2 D2E2 E2right2" />
    </vehicle>
    <vehicle id="car1434" type="car" depart="860.40" departLane="best" departSpeed="max">
        <route edges="E0E1 E1D1 D1C1 C1B1 B1B0 B0bottom1" />
    </vehicle>
    <vehicle id="car1435" type="car" depart="861.00" departLane="best" departSpeed="max">
        <route edges="A3A4 A4B4 B4C4 C4D4 D4E4 E4E3 E3E2 E2E1" />
    </vehicle>
    <vehicle id="car1436" type="car" depart="861.60" departLane="best" departSpeed="max">
        <route edges="E2E1 E1D1 D1C1 C1C2 C2C3 C3C4 C4top2" />
    </vehicle>
    <vehicle id="car1437" type="car" depart="862.20" departLane="best" departSpeed="max">
        <route edges="top1B4 B4B3 B3B2 B2B1 B1B0 B0C0 C0bottom2" />
    </vehicle>
    <vehicle id="car1438" type="car" depart="862.80" departLane="best" departSpeed="max">
        <route edges="D2C2 C2C3 C3C4 C4D4 D4top3" />
    </vehicle>
    <vehicle id="car1439" type="car" depart="863.40" departLane="best" departSpeed="max">
        <route edges="right2E2 E2D2 D2C2 C2C1 C1D1" />
    </vehicle>
    <vehicle id="car1440" type="car" depart="864.00" departLane="best" departSpeed="max">
        <route edges="left1A1 A1A2 A2A3 A3left3" />
    </vehicle>
    <vehicle id="truck96" type="truck_truck" depart="864.00" departLane="best" departSpeed="max">
        <route edges="top2C4 C4B4 B4A4 A4A3 A3B3" />
    </vehicle>
    <vehicle id="moto96" type="moto_motorcycle" depart="864.00" departLane="best" departSpeed="max">
        <route edges="D3D2 D2D1 D1D0 D0C0 C0B0 B0bottom1" />
    </vehicle>
    <vehicle id="car1441" type="car" depart="864.60" departLane="best" departSpeed="max">
        <route edges="B4C4 C4D4 D4E4 E4E3 E3E2 E2E1 E1E0 E0bottom4" />
    </vehicle>
    <vehicle id="car1442" type="car" depart="865.20" departLane="best" departSpeed="max">
        <route edges="bottom1B0 B0C0 C0D0 D0E0 E0bottom4" />
    </vehicle>
    <vehicle id="car1443" type="car" depart="865.80" departLane="best" departSpeed="max">
        <route edges="B0C0 C0D0 D0bottom3" />
    </vehicle>
    <vehicle id="car1444" type="car" depart="866.40" departLane="best" departSpeed="max">
        <route edges="left1A1 A1B1 B1B2 B2B3 B3B4 B4top1" />
    </vehicle>
    <vehicle id="car1445" type="car" depart="867.00" departLane="best" departSpeed="max">
        <route edges="top3D4 D4C4 C4B4 B4A4" />
    </vehicle>
    <vehicle id="car1446" type="car" depart="867.60" departLane="best" departSpeed="max">
        <route edges="E0D0 D0C0 C0B0 B0A0 A0bottom0" />
    </vehicle>
    <vehicle id="car1447" type="car" depart="868.20" departLane="best" departSpeed="max">
        <route edges="D2D1 D1E1 E1right1" />
    </vehicle>
    <vehicle id="car1448" type="car" depart="868.80" departLane="best" departSpeed="max">
        <route edges="left1A1 A1A2 A2A3 A3A4 A4top0" />
    </vehicle>
    <vehicle id="car1449" type="car" depart="869.40" departLane="best" departSpeed="max">
        <route edges="left3A3 A3B3 B3B2 B2B1" />
    </vehicle>
    <vehicle id="car1450" type="car" depart="870.00" departLane="best" departSpeed="max">
        <route edges="left0A0 A0A1 A1A2 A2A3 A3B3" />
    </vehicle>
    <vehicle id="bus58" type="bus_bus" depart="870.00" departLane="best" departSpeed="max">
        <route edges="left1A1 A1B1 B1B2 B2B3 B3B4 B4A4 A4A3" />
    </vehicle>
    <vehicle id="car1451" type="car" depart="870.60" departLane="best" departSpeed="max">
        <route edges="right3E3 E3D3 D3C3 C3B3 B3B2 B2B1 B1B0 B0bottom1" />
    </vehicle>
    <vehicle id="car1452" type="car" depart="871.20" departLane="best" departSpeed="max">
        <route edges="D1C1 C1C2 C2C3 C3C4 C4D4 D4top3" />
    </vehicle>
    <vehicle id="car1453" type="car" depart="871.80" departLane="best" departSpeed="max">
        <route edges="left0A0 A0B0 B0B1 B1B2 B2A2" />
    </vehicle>
    <vehicle id="car1454" type="car" depart="872.40" departLane="best" departSpeed="max">
        <route edges="top0A4 A4B4 B4C4 C4D4 D4E4 E4top4" />
    </vehicle>
    <vehicle id="car1455" type="car" depart="873.00" departLane="best" departSpeed="max">
        <route edges="D4C4 C4B4 B4A4 A4A3 A3left3" />
    </vehicle>
    <vehicle id="truck97" type="truck_truck" depart="873.00" departLane="best" departSpeed="max">
        <route edges="right2E2 E2D2 D2C2 C2C1 C1C0" />
    </vehicle>
    <vehicle id="moto97" type="moto_motorcycle" depart="873.00" departLane="best" departSpeed="max">
        <route edges="top3D4 D4D3 D3D2 D2E2 E2right2" />
    </vehicle>
    <vehicle id="car1456" type="car" depart="873.60" departLane="best" departSpeed="max">
        <route edges="top3D4 D4D3 D3E3 E3right3" />
    </vehicle>
    <vehicle id="car1457" type="car" depart="874.20" departLane="best" departSpeed="max">
        <route edges="E2D2 D2C2 C2B2 B2A2 A2A3 A3A4 A4left4" />
    </vehicle>
    <vehicle id="car1458" type="car" depart="874.80" departLane="best" departSpeed="max">
        <route edges="right0E0 E0D0 D0C0 C0B0 B0A0 A0A1 A1A2 A2left2" />
    </vehicle>
    <vehicle id="car1459" type="car" depart="875.40" departLane="best" departSpeed="max">
        <route edges="B4C4 C4C3 C3B3 B3B2" />
    </vehicle>
    <vehicle id="car1460" type="car" depart="876.00" departLane="best" departSpeed="max">
        <route edges="left2A2 A2A1 A1A0 A0bottom0" />
    </vehicle>
    <vehicle id="car1461" type="car" depart="876.60" departLane="best" departSpeed="max">
        <route edges="bottom3D0 D0C0 C0B0 B0A0 A0left0" />
    </vehicle>
    <vehicle id="car1462" type="car" depart="877.20" departLane="best" departSpeed="max">
        <route edges="top4E4 E4E3 E3D3 D3D2 D2E2" />
    </vehicle>
    <vehicle id="car1463" type="car" depart="877.80" departLane="best" departSpeed="max">
        <route edges="left2A2 A2A1 A1A0 A0bottom0" />
    </vehicle>
    <vehicle id="car1464" type="car" depart="878.40" departLane="best" departSpeed="max">
        <route edges="left3A3 A3B3 B3B4 B4top1" />
    </vehicle>
    <vehicle id="car1465" type="car" depart="879.00" departLane="best" departSpeed="max">
        <route edges="E0E1 E1E2 E2E3 E3D3 D3C3 C3C4 C4D4" />
    </vehicle>
    <vehicle id="car1466" type="car" depart="879.60" departLane="best" departSpeed="max">
        <route edges="bottom1B0 B0B1 B1B2 B2A2 A2left2" />
    </vehicle>
    <vehicle id="car1467" type="car" depart="880.20" departLane="best" departSpeed="max">
        <route edges="left4A4 A4B4 B4C4 C4D4 D4D3 D3D2 D2D1 D1D0" />
    </vehicle>
    <vehicle id="car1468" type="car" depart="880.80" departLane="best" departSpeed="max">
        <route edges="left2A2 A2B2 B2B1 B1B0 B0A0" />
    </vehicle>
    <vehicle id="car1469" type="car" depart="881.40" departLane="best" departSpeed="max">
        <route edges="left0A0 A0A1 A1A2 A2left2" />
    </vehicle>
    <vehicle id="car1470" type="car" depart="882.00" departLane="best" departSpeed="max">
        <route edges="right3E3 E3D3 D3C3 C3B3 B3A3 A3A2 A2A1 A1left1" />
    </vehicle>
    <vehicle id="truck98" type="truck_truck" depart="882.00" departLane="best" departSpeed="max">
        <route edges="top2C4 C4C3 C3C2 C2C1 C1B1 B1A1 A1A2" />
    </vehicle>
    <vehicle id="moto98" type="moto_motorcycle" depart="882.00" departLane="best" departSpeed="max">
        <route edges="bottom3D0 D0C0 C0B0 B0A0 A0left0" />
    </vehicle>
    <vehicle id="car1471" type="car" depart="882.60" departLane="best" departSpeed="max">
        <route edges="B2A2 A2A1 A1left1" />
    </vehicle>
    <vehicle id="car1472" type="car" depart="883.20" departLane="best" departSpeed="max">
        <route edges="C1C0 C0B0 B0A0 A0A1 A1A2 A2A3 A3left3" />
    </vehicle>
    <vehicle id="car1473" type="car" depart="883.80" departLane="best" departSpeed="max">
        <route edges="C1C2 C2C3 C3C4 C4D4 D4E4" />
    </vehicle>
    <vehicle id="car1474" type="car" depart="884.40" departLane="best" departSpeed="max">
        <route edges="D1D0 D0C0 C0B0 B0A0 A0left0" />
    </vehicle>
    <vehicle id="car1475" type="car" depart="885.00" departLane="best" departSpeed="max">
        <route edges="bottom1B0 B0B1 B1B2 B2B3 B3A3 A3A4 A4B4" />
    </vehicle>
    <vehicle id="bus59" type="bus_bus" depart="885.00" departLane="best" departSpeed="max">
        <route edges="E3E2 E2E1 E1E0 E0D0 D0C0 C0B0 B0A0 A0bottom0" />
    </vehicle>
    <vehicle id="car1476" type="car" depart="885.60" departLane="best" departSpeed="max">
        <route edges="top2C4 C4C3 C3C2 C2B2 B2B1 B1C1" />
    </vehicle>
    <vehicle id="car1477" type="car" depart="886.20" departLane="best" departSpeed="max">
        <route edges="A0A1 A1A2 A2B2 B2C2 C2D2 D2D3 D3C3" />
    </vehicle>
    <vehicle id="car1478" type="car" depart="886.80" departLane="best" departSpeed="max">
        <route edges="top1B4 B4B3 B3B2 B2B1 B1C1 C1D1 D1E1 E1right1" />
    </vehicle>
    <vehicle id="car1479" type="car" depart="887.40" departLane="best" departSpeed="max">
        <route edges="B1A1 A1A2 A2B2 B2C2 C2C3 C3B3" />
    </vehicle>
    <vehicle id="car1480" type="car" depart="888.00" departLane="best" departSpeed="max">
        <route edges="right0E0 E0D0 D0C0 C0B0 B0A0 A0A1 A1left1" />
    </vehicle>
    <vehicle id="car1481" type="car" depart="888.60" departLane="best" departSpeed="max">
        <route edges="C4B4 B4A4 A4left4" />
    </vehicle>
    <vehicle id="car1482" type="car" depart="889.20" departLane="best" departSpeed="max">
        <route edges="top4E4 E4E3 E3E2 E2E1 E1E0 E0D0 D0C0 C0B0 B0bottom1" />
    </vehicle>
    <vehicle id="car1483" type="car" depart="889.80" departLane="best" departSpeed="max">
        <route edges="bottom0A0 A0A1 A1left1" />
    </vehicle>
    <vehicle id="car1484" type="car" depart="890.40" departLane="best" departSpeed="max">
        <route edges="C0B0 B0A0 A0left0" />
    </vehicle>
    <vehicle id="car1485" type="car" depart="891.00" departLane="best" departSpeed="max">
        <route edges="D2C2 C2C1 C1D1 D1E1 E1E0 E0D0" />
    </vehicle>
    <vehicle id="truck99" type="truck_truck" depart="891.00" departLane="best" departSpeed="max">
        <route edges="E0E1 E1E2 E2E3 E3D3 D3C3 C3B3 B3A3 A3A4" />
    </vehicle>
    <vehicle id="moto99" type="moto_motorcycle" depart="891.00" departLane="best" departSpeed="max">
        <route edges="top2C4 C4C3 C3C2 C2C1 C1D1 D1E1 E1E0" />
    </vehicle>
    <vehicle id="car1486" type="car" depart="891.60" departLane="best" departSpeed="max">
        <route edges="B1B0 B0C0 C0D0 D0E0 E0bottom4" />
    </vehicle>
    <vehicle id="car1487" type="car" depart="892.20" departLane="best" departSpeed="max">
        <route edges="A3A2 A2B2 B2C2 C2D2 D2E2 E2E1" />
    </vehicle>
    <vehicle id="car1488" type="car" depart="892.80" departLane="best" departSpeed="max">
        <route edges="left2A2 A2A3 A3B3" />
    </vehicle>
    <vehicle id="car1489" type="car" depart="893.40" departLane="best" departSpeed="max">
        <route edges="D4C4 C4C3 C3C2 C2C1 C1C0 C0D0" />
    </vehicle>
    <vehicle id="car1490" type="car" depart="894.00" departLane="best" departSpeed="max">
        <route edges="left1A1 A1B1 B1C1 C1D1 D1E1 E1E2 E2right2" />
    </vehicle>
    <vehicle id="car1491" type="car" depart="894.60" departLane="best" departSpeed="max">
        <route edges="B1A1 A1A2 A2B2 B2C2 C2D2 D2D1 D1E1 E1E2" />
    </vehicle>
    <vehicle id="car1492" type="car" depart="895.20" departLane="best" departSpeed="max">
        <route edges="C0C1 C1C2 C2C3 C3C4 C4B4 B4top1" />
    </vehicle>
    <vehicle id="car1493" type="car" depart="895.80" departLane="best" departSpeed="max">
        <route edges="top3D4 D4D3 D3D2 D2D1 D1D0 D0C0 C0B0 B0A0" />
    </vehicle>
    <vehicle id="car1494" type="car" depart="896.40" departLane="best" departSpeed="max">
        <route edges="right2E2 E2D2 D2C2" />
    </vehicle>
    <vehicle id="car1495" type="car" depart="897.00" departLane="best" departSpeed="max">
        <route edges="right2E2 E2D2 D2C2 C2B2 B2A2 A2A1" />
    </vehicle>
    <vehicle id="car1496" type="car" depart="897.60" departLane="best" departSpeed="max">
        <route edges="left4A4 A4A3 A3A2 A2A1 A1A0 A0left0" />
    </vehicle>
    <vehicle id="car1497" type="car" depart="898.20" departLane="best" departSpeed="max">
        <route edges="top2C4 C4C3 C3B3 B3A3 A3A2" />
    </vehicle>
    <vehicle id="car1498" type="car" depart="898.80" departLane="best" departSpeed="max">
        <route edges="E2E3 E3D3 D3D2 D2D1 D1D0 D0E0" />
    </vehicle>
    <vehicle id="car1499" type="car" depart="899.40" departLane="best" departSpeed="max">
        <route edges="right2E2 E2D2 D2D3 D3D4" />
    </vehicle>
    <vehicle id="car1500" type="car" depart="900.00" departLane="best" departSpeed="max">
        <route edges="C0C1 C1C2 C2C3 C3C4 C4B4 B4A4" />
    </vehicle>
    <vehicle id="bus60" type="bus_bus" depart="900.00" departLane="best" departSpeed="max">
        <route edges="E0D0 D0C0 C0B0 B0B1 B1C1" />
    </vehicle>
    <vehicle id="truck100" type="truck_truck" depart="900.00" departLane="best" departSpeed="max">
        <route edges="bottom3D0 D0D1 D1D2 D2D3 D3C3 C3B3 B3A3" />
    </vehicle>
    <vehicle id="moto100" type="moto_motorcycle" depart="900.00" departLane="best" departSpeed="max">
        <route edges="left1A1 A1B1 B1C1 C1D1 D1E1 E1E2 E2E3 E3E4 E4right4" />
    </vehicle>
    <vehicle id="car1501" type="car" depart="900.60" departLane="best" departSpeed="max">
        <route edges="D4C4 C4B4 B4A4 A4A3 A3A2 A2A1 A1A0 A0bottom0" />
    </vehicle>
    <vehicle id="car1502" type="car" depart="901.20" departLane="best" departSpeed="max">
        <route edges="left3A3 A3B3 B3C3 C3D3 D3E3 E3E2 E2E1 E1right1" />
    </vehicle>
    <vehicle id="car1503" type="car" depart="901.80" departLane="best" departSpeed="max">
        <route edges="top4E4 E4E3 E3E2 E2D2 D2C2 C2B2 B2A2 A2left2" />
    </vehicle>
    <vehicle id="car1504" type="car" depart="902.40" departLane="best" departSpeed="max">
        <route edges="top2C4 C4C3 C3C2 C2B2 B2A2 A2A1" />
    </vehicle>
    <vehicle id="car1505" type="car" depart="903.00" departLane="best" departSpeed="max">
        <route edges="E2E3 E3D3 D3C3 C3B3 B3A3 A3A2 A2A1 A1A0 A0left0" />
    </vehicle>
    <vehicle id="car1506" type="car" depart="903.60" departLane="best" departSpeed="max">
        <route edges="C4C3 C3C2 C2C1 C1B1 B1A1" />
    </vehicle>
    <vehicle id="car1507" type="car" depart="904.20" departLane="best" departSpeed="max">
        <route edges="left4A4 A4B4 B4C4 C4C3 C3D3 D3D4" />
    </vehicle>
    <vehicle id="car1508" type="car" depart="904.80" departLane="best" departSpeed="max">
        <route edges="right1E1 E1D1 D1C1 C1C2 C2C3 C3C4 C4top2" />
    </vehicle>
    <vehicle id="car1509" type="car" depart="905.40" departLane="best" departSpeed="max">
        <route edges="bottom4E0 E0E1 E1E2 E2E3 E3E4 E4top4" />
    </vehicle>
    <vehicle id="car1510" type="car" depart="906.00" departLane="best" departSpeed="max">
        <route edges="bottom2C0 C0C1 C1C2 C2C3 C3C4 C4D4 D4E4" />
    </vehicle>
    <vehicle id="car1511" type="car" depart="906.60" departLane="best" departSpeed="max">
        <route edges="B1B0 B0C0 C0D0 D0D1 D1D2 D2E2" />
    </vehicle>
    <vehicle id="car1512" type="car" depart="907.20" departLane="best" departSpeed="max">
        <route edges="left3A3 A3A4 A4B4 B4B3" />
    </vehicle>
    <vehicle id="car1513" type="car" depart="907.80" departLane="best" departSpeed="max">
        <route edges="right4E4 E4D4 D4C4 C4top2" />
    </vehicle>
    <vehicle id="car1514" type="car" depart="908.40" departLane="best" departSpeed="max">
        <route edges="top4E4 E4E3 E3E2 E2E1 E1E0 E0D0 D0C0 C0B0 B0A0 A0left0" />
    </vehicle>
    <vehicle id="car1515" type="car" depart="909.00" departLane="best" departSpeed="max">
        <route edges="right4E4 E4E3 E3E2 E2E1" />
    </vehicle>
    <vehicle id="truck101" type="truck_truck" depart="909.00" departLane="best" departSpeed="max">
        <route edges="top3D4 D4D3 D3D2 D2D1 D1D0 D0C0 C0B0 B0A0 A0left0" />
    </vehicle>
    <vehicle id="moto101" type="moto_motorcycle" depart="909.00" departLane="best" departSpeed="max">
        <route edges="right1E1 E1D1 D1D0 D0bottom3" />
    </vehicle>
    <vehicle id="car1516" type="car" depart="909.60" departLane="best" departSpeed="max">
        <route edges="top0A4 A4A3 A3A2 A2B2 B2B1 B1A1 A1A2" />
    </vehicle>
    <vehicle id="car1517" type="car" depart="910.20" departLane="best" departSpeed="max">
        <route edges="bottom1B0 B0B1 B1B2 B2B3 B3B4 B4A4 A4top0" />
    </vehicle>
    <vehicle id="car1518" type="car" depart="910.80" departLane="best" departSpeed="max">
        <route edges="top3D4 D4D3 D3D2 D2D1 D1D0 D0C0 C0B0 B0A0 A0left0" />
    </vehicle>
    <vehicle id="car1519" type="car" depart="911.40" departLane="best" departSpeed="max">
        <route edges="C2C3 C3D3 D3D2 D2D1 D1E1" />
    </vehicle>
    <vehicle id="car1520" type="car" depart="912.00" departLane="best" departSpeed="max">
        <route edges="E2D2 D2C2 C2B2 B2A2 A2A3 A3A4 A4left4" />
    </vehicle>
    <vehicle id="car1521" type="car" depart="912.60" departLane="best" departSpeed="max">
        <route edges="bottom0A0 A0B0 B0C0 C0D0 D0E0 E0E1 E1D1" />
    </vehicle>
    <vehicle id="car1522" type="car" depart="913.20" departLane="best" departSpeed="max">
        <route edges="bottom0A0 A0A1 A1A2 A2B2 B2C2 C2D2 D2E2 E2E3" />
    </vehicle>
    <vehicle id="car1523" type="car" depart="913.80" departLane="best" departSpeed="max">
        <route edges="bottom0A0 A0A1 A1A2 A2A3" />
    </vehicle>
    <vehicle id="car1524" type="car" depart="914.40" departLane="best" departSpeed="max">
        <route edges="bottom1B0 B0B1 B1B2 B2C2 C2D2 D2D1" />
    </vehicle>
    <vehicle id="car1525" type="car" depart="915.00" departLane="best" departSpeed="max">
        <route edges="B1B2 B2B3 B3B4 B4top1" />
    </vehicle>
    <vehicle id="bus61" type="bus_bus" depart="915.00" departLane="best" departSpeed="max">
        <route edges="C4C3 C3C2 C2B2 B2A2 A2left2" />
    </vehicle>
    <vehicle id="car1526" type="car" depart="915.60" departLane="best" departSpeed="max">
        <route edges="bottom4E0 E0D0 D0C0 C0B0 B0A0 A0A1" />
    </vehicle>
    <vehicle id="car1527" type="car" depart="916.20" departLane="best" departSpeed="max">
        <route edges="B1A1 A1A0 A0B0 B0C0 C0D0 D0bottom3" />
    </vehicle>
    <vehicle id="car1528" type="car" depart="916.80" departLane="best" departSpeed="max">
        <route edges="left1A1 A1B1 B1B0 B0bottom1" />
    </vehicle>
    <vehicle id="car1529" type="car" depart="917.40" departLane="best" departSpeed="max">
        <route edges="bottom2C0 C0C1 C1C2 C2C3 C3B3 B3A3 A3A4 A4B4" />
    </vehicle>
    <vehicle id="car1530" type="car" depart="918.00" departLane="best" departSpeed="max">
        <route edges="left3A3 A3B3 B3C3 C3D3 D3E3 E3E4 E4right4" />
    </vehicle>
    <vehicle id="truck102" type="truck_truck" depart="918.00" departLane="best" departSpeed="max">
        <route edges="A1A2 A2B2 B2C2 C2D2 D2E2 E2E1 E1E0 E0bottom4" />
    </vehicle>
    <vehicle id="moto102" type="moto_motorcycle" depart="918.00" departLane="best" departSpeed="max">
        <route edges="D3C3 C3C2 C2D2 D2D1 D1C1" />
    </vehicle>
    <vehicle id="car1531" type="car" depart="918.60" departLane="best" departSpeed="max">
        <route edges="D4D3 D3D2 D2D1 D1D0 D0C0 C0B0 B0A0 A0left0" />
    </vehicle>
    <vehicle id="car1532" type="car" depart="919.20" departLane="best" departSpeed="max">
        <route edges="C2C3 C3D3 D3D2 D2D1 D1D0 D0C0 C0bottom2" />
    </vehicle>
    <vehicle id="car1533" type="car" depart="919.80" departLane="best" departSpeed="max">
        <route edges="bottom1B0 B0B1 B1B2 B2C2 C2D2 D2D3" />
    </vehicle>
    <vehicle id="car1534" type="car" depart="920.40" departLane="best" departSpeed="max">
        <route edges="left4A4 A4A3 A3A2 A2A1" />
    </vehicle>
    <vehicle id="car1535" type="car" depart="921.00" departLane="best" departSpeed="max">
        <route edges="right1E1 E1D1 D1C1 C1B1 B1A1 A1A2 A2A3 A3A4 A4left4" />
    </vehicle>
    <vehicle id="car1536" type="car" depart="921.60" departLane="best" departSpeed="max">
        <route edges="D3D2 D2D1 D1E1 E1right1" />
    </vehicle>
    <vehicle id="car1537" type="car" depart="922.20" departLane="best" departSpeed="max">
        <route edges="top3D4 D4D3 D3D2 D2D1 D1D0 D0C0 C0B0 B0bottom1" />
    </vehicle>
    <vehicle id="car1538" type="car" depart="922.80" departLane="best" departSpeed="max">
        <route edges="bottom2C0 C0C1 C1C2 C2C3 C3C4 C4D4 D4E4" />
    </vehicle>
    <vehicle id="car1539" type="car" depart="923.40" departLane="best" departSpeed="max">
        <route edges="B3B2 B2C2 C2D2 D2D3 D3D4 D4top3" />
    </vehicle>
    <vehicle id="car1540" type="car" depart="924.00" departLane="best" departSpeed="max">
        <route edges="left4A4 A4A3 A3A2 A2A1 A1left1" />
    </vehicle>
    <vehicle id="car1541" type="car" depart="924.60" departLane="best" departSpeed="max">
        <route edges="left0A0 A0A1 A1A2 A2A3 A3left3" />
    </vehicle>
    <vehicle id="car1542" type="car" depart="925.20" departLane="best" departSpeed="max">
        <route edges="bottom0A0 A0B0 B0C0 C0D0 D0E0 E0right0" />
    </vehicle>
    <vehicle id="car1543" type="car" depart="925.80" departLane="best" departSpeed="max">
        <route edges="left4A4 A4A3 A3A2 A2A1 A1left1" />
    </vehicle>
    <vehicle id="car1544" type="car" depart="926.40" departLane="best" departSpeed="max">
        <route edges="right4E4 E4E3 E3E2 E2E1 E1E0 E0D0 D0D1" />
    </vehicle>
    <vehicle id="car1545" type="car" depart="927.00" departLane="best" departSpeed="max">
        <route edges="right1E1 E1D1 D1C1 C1C0 C0bottom2" />
    </vehicle>
    <vehicle id="truck103" type="truck_truck" depart="927.00" departLane="best" departSpeed="max">
        <route edges="bottom4E0 E0E1 E1right1" />
    </vehicle>
    <vehicle id="moto103" type="moto_motorcycle" depart="927.00" departLane="best" departSpeed="max">
        <route edges="E3D3 D3C3 C3B3 B3A3 A3left3" />
    </vehicle>
    <vehicle id="car1546" type="car" depart="927.60" departLane="best" departSpeed="max">
        <route edges="left2A2 A2B2 B2C2 C2D2 D2E2 E2E3 E3E4 E4right4" />
    </vehicle>
    <vehicle id="car1547" type="car" depart="928.20" departLane="best" departSpeed="max">
        <route edges="B3A3 A3A2 A2B2 B2C2 C2C1" />
    </vehicle>
    <vehicle id="car1548" type="car" depart="928.80" departLane="best" departSpeed="max">
        <route edges="bottom3D0 D0C0 C0B0 B0A0 A0left0" />
    </vehicle>
    <vehicle id="car1549" type="car" depart="929.40" departLane="best" departSpeed="max">
        <route edges="top2C4 C4C3 C3C2 C2C1 C1D1 D1E1 E1right1" />
    </vehicle>
    <vehicle id="car1550" type="car" depart="930.00" departLane="best" departSpeed="max">
        <route edges="bottom1B0 B0B1 B1B2 B2C2 C2D2" />
    </vehicle>
    <vehicle id="bus62" type="bus_bus" depart="930.00" departLane="best" departSpeed="max">
        <route edges="bottom4E0 E0E1 E1E2 E2E3 E3E4 E4D4 D4C4" />
    </vehicle>
    <vehicle id="car1551" type="car" depart="930.60" departLane="best" departSpeed="max">
        <route edges="top2C4 C4C3 C3B3 B3A3 A3left3" />
    </vehicle>
    <vehicle id="car1552" type="car" depart="931.20" departLane="best" departSpeed="max">
        <route edges="bottom4E0 E0E1 E1E2 E2E3 E3E4 E4D4 D4top3" />
    </vehicle>
    <vehicle id="car1553" type="car" depart="931.80" departLane="best" departSpeed="max">
        <route edges="left0A0 A0B0 B0C0 C0D0 D0E0 E0E1 E1E2 E2right2" />
    </vehicle>
    <vehicle id="car1554" type="car" depart="932.40" departLane="best" departSpeed="max">
        <route edges="bottom2C0 C0C1 C1C2 C2C3 C3C4 C4B4 B4B3" />
    </vehicle>
    <vehicle id="car1555" type="car" depart="933.00" departLane="best" departSpeed="max">
        <route edges="top4E4 E4E3 E3right3" />
    </vehicle>
    <vehicle id="car1556" type="car" depart="933.60" departLane="best" departSpeed="max">
        <route edges="right1E1 E1D1 D1C1 C1C0 C0B0 B0B1" />
    </vehicle>
    <vehicle id="car1557" type="car" depart="934.20" departLane="best" departSpeed="max">
        <route edges="top3D4 D4E4 E4right4" />
    </vehicle>
    <vehicle id="car1558" type="car" depart="934.80" departLane="best" departSpeed="max">
        <route edges="bottom0A0 A0A1 A1A2 A2left2" />
    </vehicle>
    <vehicle id="car1559" type="car" depart="935.40" departLane="best" departSpeed="max">
        <route edges="E2E3 E3D3 D3D4 D4E4" />
    </vehicle>
    <vehicle id="car1560" type="car" depart="936.00" departLane="best" departSpeed="max">
        <route edges="right0E0 E0D0 D0C0 C0B0 B0bottom1" />
    </vehicle>
    <vehicle id="truck104" type="truck_truck" depart="936.00" departLane="best" departSpeed="max">
        <route edges="bottom1B0 B0B1 B1B2 B2B3 B3B4 B4C4 C4D4 D4E4 E4E3" />
    </vehicle>
    <vehicle id="moto104" type="moto_motorcycle" depart="936.00" departLane="best" departSpeed="max">
        <route edges="B4B3 B3B2 B2B1 B1A1 A1left1" />
    </vehicle>
    <vehicle id="car1561" type="car" depart="936.60" departLane="best" departSpeed="max">
        <route edges="left4A4 A4B4 B4C4 C4D4 D4D3 D3D2 D2E2 E2E3" />
    </vehicle>
    <vehicle id="car1562" type="car" depart="937.20" departLane="best" departSpeed="max">
        <route edges="left4A4 A4B4 B4C4 C4D4 D4D3 D3E3 E3E4 E4D4" />
    </vehicle>
    <vehicle id="car1563" type="car" depart="937.80" departLane="best" departSpeed="max">
        <route edges="left1A1 A1B1 B1B2 B2B3 B3B4 B4A4 A4A3" />
    </vehicle>
    <vehicle id="car1564" type="car" depart="938.40" departLane="best" departSpeed="max">
        <route edges="left1A1 A1B1 B1B0 B0bottom1" />
    </vehicle>
    <vehicle id="car1565" type="car" depart="939.00" departLane="best" departSpeed="max">
        <route edges="top4E4 E4E3 E3E2 E2D2 D2D1" />
    </vehicle>
    <vehicle id="car1566" type="car" depart="939.60" departLane="best" departSpeed="max">
        <route edges="top3D4 D4D3 D3D2 D2C2 C2C3" />
    </vehicle>
    <vehicle id="car1567" type="car" depart="940.20" departLane="best" departSpeed="max">
        <route edges="left3A3 A3A2 A2A1 A1B1 B1B2" />
    </vehicle>
    <vehicle id="car1568" type="car" depart="940.80" departLane="best" departSpeed="max">
        <route edges="bottom1B0 B0B1 B1B2 B2B3 B3B4 B4C4 C4top2" />
    </vehicle>
    <vehicle id="car1569" type="car" depart="941.40" departLane="best" departSpeed="max">
        <route edges="left3A3 A3B3 B3B4 B4top1" />
    </vehicle>
    <vehicle id="car1570" type="car" depart="942.00" departLane="best" departSpeed="max">
        <route edges="D0E0 E0E1 E1E2 E2D2" />
    </vehicle>
    <vehicle id="car1571" type="car" depart="942.60" departLane="best" departSpeed="max">
        <route edges="right3E3 E3D3 D3C3 C3C4" />
    </vehicle>
    <vehicle id="car1572" type="car" depart="943.20" departLane="best" departSpeed="max">
        <route edges="right1E1 E1D1 D1C1 C1B1 B1B2 B2B3 B3A3 A3A2" />
    </vehicle>
    <vehicle id="car1573" type="car" depart="943.80" departLane="best" departSpeed="max">
        <route edges="D0E0 E0E1 E1E2 E2E3 E3E4 E4D4 D4C4 C4B4 B4A4 A4top0" />
    </vehicle>
    <vehicle id="car1574" type="car" depart="944.40" departLane="best" departSpeed="max">
        <route edges="right4E4 E4D4 D4C4" />
    </vehicle>
    <vehicle id="car1575" type="car" depart="945.00" departLane="best" departSpeed="max">
        <route edges="D1D0 D0E0 E0bottom4" />
    </vehicle>
    <vehicle id="bus63" type="bus_bus" depart="945.00" departLane="best" departSpeed="max">
        <route edges="C1C0 C0B0 B0A0 A0left0" />
    </vehicle>
    <vehicle id="truck105" type="truck_truck" depart="945.00" departLane="best" departSpeed="max">
        <route edges="D2E2 E2E3 E3E4 E4D4 D4C4 C4B4 B4A4 A4left4" />
    </vehicle>
    <vehicle id="moto105" type="moto_motorcycle" depart="945.00" departLane="best" departSpeed="max">
        <route edges="left3A3 A3B3 B3C3" />
    </vehicle>
    <vehicle id="car1576" type="car" depart="945.60" departLane="best" departSpeed="max">
        <route edges="A2A1 A1B1 B1C1 C1D1 D1E1 E1E2" />
    </vehicle>
    <vehicle id="car1577" type="car" depart="946.20" departLane="best" departSpeed="max">
        <route edges="B1B2 B2C2 C2D2 D2E2 E2right2" />
    </vehicle>
    <vehicle id="car1578" type="car" depart="946.80" departLane="best" departSpeed="max">
        <route edges="right0E0 E0E1 E1E2 E2right2" />
    </vehicle>
    <vehicle id="car1579" type="car" depart="947.40" departLane="best" departSpeed="max">
        <route edges="right0E0 E0D0 D0C0 C0C1 C1C2 C2C3 C3C4 C4top2" />
    </vehicle>
    <vehicle id="car1580" type="car" depart="948.00" departLane="best" departSpeed="max">
        <route edges="C3B3 B3B2 B2B1 B1B0 B0C0 C0D0 D0E0 E0right0" />
    </vehicle>
    <vehicle id="car1581" type="car" depart="948.60" departLane="best" departSpeed="max">
        <route edges="right2E2 E2D2 D2C2 C2B2 B2B1 B1B0 B0bottom1" />
    </vehicle>
    <vehicle id="car1582" type="car" depart="949.20" departLane="best" departSpeed="max">
        <route edges="left2A2 A2B2 B2C2 C2D2 D2E2 E2E3 E3right3" />
    </vehicle>
    <vehicle id="car1583" type="car" depart="949.80" departLane="best" departSpeed="max">
        <route edges="E1D1 D1D2 D2D3 D3D4 D4E4 E4right4" />
    </vehicle>
    <vehicle id="car1584" type="car" depart="950.40" departLane="best" departSpeed="max">
        <route edges="top4E4 E4E3 E3E2 E2E1 E1D1 D1C1 C1B1 B1A1" />
    </vehicle>
    <vehicle id="car1585" type="car" depart="951.00" departLane="best" departSpeed="max">
        <route edges="bottom3D0 D0C0 C0B0 B0A0 A0bottom0" />
    </vehicle>
    <vehicle id="car1586" type="car" depart="951.60" departLane="best" departSpeed="max">
        <route edges="C3D3 D3D2 D2D1 D1D0 D0bottom3" />
    </vehicle>
    <vehicle id="car1587" type="car" depart="952.20" departLane="best" departSpeed="max">
        <route edges="left4A4 A4B4 B4C4 C4D4 D4D3 D3D2 D2C2" />
    </vehicle>
    <vehicle id="car1588" type="car" depart="952.80" departLane="best" departSpeed="max">
        <route edges="right1E1 E1D1 D1C1 C1C2 C2C3 C3C4 C4D4" />
    </vehicle>
    <vehicle id="car1589" type="car" depart="953.40" departLane="best" departSpeed="max">
        <route edges="left0A0 A0B0 B0C0 C0D0 D0E0 E0right0" />
    </vehicle>
    <vehicle id="car1590" type="car" depart="954.00" departLane="best" departSpeed="max">
        <route edges="top3D4 D4D3 D3D2 D2D1 D1D0 D0C0 C0B0 B0bottom1" />
    </vehicle>
    <vehicle id="truck106" type="truck_truck" depart="954.00" departLane="best" departSpeed="max">
        <route edges="top0A4 A4A3 A3B3 B3C3 C3D3" />
    </vehicle>
    <vehicle id="moto106" type="moto_motorcycle" depart="954.00" departLane="best" departSpeed="max">
        <route edges="top4E4 E4E3 E3right3" />
    </vehicle>
    <vehicle id="car1591" type="car" depart="954.60" departLane="best" departSpeed="max">
        <route edges="C0B0 B0B1 B1B2 B2B3 B3C3 C3D3 D3D4" />
    </vehicle>
    <vehicle id="car1592" type="car" depart="955.20" departLane="best" departSpeed="max">
        <route edges="C0D0 D0D1 D1D2 D2D3 D3C3 C3B3 B3A3 A3left3" />
    </vehicle>
    <vehicle id="car1593" type="car" depart="955.80" departLane="best" departSpeed="max">
        <route edges="bottom2C0 C0C1 C1C2 C2B2 B2B3 B3C3" />
    </vehicle>
    <vehicle id="car1594" type="car" depart="956.40" departLane="best" departSpeed="max">
        <route edges="E3E4 E4D4 D4C4 C4top2" />
    </vehicle>
    <vehicle id="car1595" type="car" depart="957.00" departLane="best" departSpeed="max">
        <route edges="B2C2 C2C1 C1C0 C0D0 D0D1" />
    </vehicle>
    <vehicle id="car1596" type="car" depart="957.60" departLane="best" departSpeed="max">
        <route edges="C3D3 D3D2 D2C2 C2B2 B2B1 B1C1" />
    </vehicle>
    <vehicle id="car1597" type="car" depart="958.20" departLane="best" departSpeed="max">
        <route edges="left4A4 A4A3 A3A2 A2left2" />
    </vehicle>
    <vehicle id="car1598" type="car" depart="958.80" departLane="best" departSpeed="max">
        <route edges="A3A4 A4B4 B4C4 C4D4 D4E4 E4E3 E3right3" />
    </vehicle>
    <vehicle id="car1599" type="car" depart="959.40" departLane="best" departSpeed="max">
        <route edges="left1A1 A1B1 B1C1 C1D1 D1D2 D2E2" />
    </vehicle>
    <vehicle id="car1600" type="car" depart="960.00" departLane="best" departSpeed="max">
        <route edges="bottom1B0 B0B1 B1B2 B2B3 B3B4 B4C4 C4top2" />
    </vehicle>
    <vehicle id="bus64" type="bus_bus" depart="960.00" departLane="best" departSpeed="max">
        <route edges="D0C0 C0C1 C1D1 D1D2 D2C2" />
    </vehicle>
    <vehicle id="car1601" type="car" depart="960.60" departLane="best" departSpeed="max">
        <route edges="D4C4 C4C3 C3C2 C2C1 C1C0 C0D0 D0E0 E0right0" />
    </vehicle>
    <vehicle id="car1602" type="car" depart="961.20" departLane="best" departSpeed="max">
        <route edges="D2D1 D1C1 C1B1 B1A1 A1A2 A2A3 A3A4 A4left4" />
    </vehicle>
    <vehicle id="car1603" type="car" depart="961.80" departLane="best" departSpeed="max">
        <route edges="C0D0 D0D1 D1C1 C1B1 B1A1 A1A0" />
    </vehicle>
    <vehicle id="car1604" type="car" depart="962.40" departLane="best" departSpeed="max">
        <route edges="bottom2C0 C0C1 C1C2 C2C3 C3C4 C4B4 B4top1" />
    </vehicle>
    <vehicle id="car1605" type="car" depart="963.00" departLane="best" departSpeed="max">
        <route edges="bottom3D0 D0D1 D1C1 C1B1 B1A1 A1left1" />
    </vehicle>
    <vehicle id="truck107" type="truck_truck" depart="963.00" departLane="best" departSpeed="max">
        <route edges="A2A1 A1A0 A0B0" />
    </vehicle>
    <vehicle id="moto107" type="moto_motorcycle" depart="963.00" departLane="best" departSpeed="max">
        <route edges="D0E0 E0E1 E1D1 D1C1 C1B1 B1A1 A1left1" />
    </vehicle>
    <vehicle id="car1606" type="car" depart="963.60" departLane="best" departSpeed="max">
        <route edges="C2C1 C1B1 B1A1 A1A2 A2A3 A3A4 A4left4" />
    </vehicle>
    <vehicle id="car1607" type="car" depart="964.20" departLane="best" departSpeed="max">
        <route edges="D2E2 E2E3 E3D3 D3C3 C3B3 B3A3" />
    </vehicle>
    <vehicle id="car1608" type="car" depart="964.80" departLane="best" departSpeed="max">
        <route edges="C2C1 C1C0 C0D0 D0E0 E0bottom4" />
    </vehicle>
    <vehicle id="car1609" type="car" depart="965.40" departLane="best" departSpeed="max">
        <route edges="bottom3D0 D0D1 D1D2 D2D3 D3D4 D4E4 E4top4" />
    </vehicle>
    <vehicle id="car1610" type="car" depart="966.00" departLane="best" departSpeed="max">
        <route edges="right3E3 E3E4 E4top4" />
    </vehicle>
    <vehicle id="car1611" type="car" depart="966.60" departLane="best" departSpeed="max">
        <route edges="A0B0 B0C0 C0D0 D0D1 D1D2 D2D3 D3C3" />
    </vehicle>
    <vehicle id="car1612" type="car" depart="967.20" departLane="best" departSpeed="max">
        <route edges="bottom0A0 A0A1 A1A2 A2A3 A3B3 B3C3 C3D3 D3E3 E3E4" />
    </vehicle>
    <vehicle id="car1613" type="car" depart="967.80" departLane="best" departSpeed="max">
        <route edges="left1A1 A1B1 B1C1 C1D1 D1D0 D0bottom3" />
    </vehicle>
    <vehicle id="car1614" type="car" depart="968.40" departLane="best" departSpeed="max">
        <route edges="D2D1 D1E1 E1E2 E2E3 E3right3" />
    </vehicle>
    <vehicle id="car1615" type="car" depart="969.00" departLane="best" departSpeed="max">
        <route edges="top3D4 D4C4 C4B4 B4B3" />
    </vehicle>
    <vehicle id="car1616" type="car" depart="969.60" departLane="best" departSpeed="max">
        <route edges="top1B4 B4B3 B3B2 B2B1 B1C1 C1D1 D1E1 E1right1" />
    </vehicle>
    <vehicle id="car1617" type="car" depart="970.20" departLane="best" departSpeed="max">
        <route edges="top1B4 B4B3 B3A3 A3left3" />
    </vehicle>
    <vehicle id="car1618" type="car" depart="970.80" departLane="best" departSpeed="max">
        <route edges="bottom2C0 C0C1 C1C2 C2C3 C3C4 C4D4 D4E4 E4right4" />
    </vehicle>
    <vehicle id="car1619" type="car" depart="971.40" departLane="best" departSpeed="max">
        <route edges="B4C4 C4D4 D4E4 E4right4" />
    </vehicle>
    <vehicle id="car1620" type="car" depart="972.00" departLane="best" departSpeed="max">
        <route edges="bottom3D0 D0D1 D1C1 C1B1 B1A1 A1A0 A0B0" />
    </vehicle>
    <vehicle id="truck108" type="truck_truck" depart="972.00" departLane="best" departSpeed="max">
        <route edges="A1A0 A0B0 B0C0 C0D0 D0D1 D1D2 D2D3 D3D4 D4top3" />
    </vehicle>
    <vehicle id="moto108" type="moto_motorcycle" depart="972.00" departLane="best" departSpeed="max">
        <route edges="right3E3 E3E2 E2D2" />
    </vehicle>
    <vehicle id="car1621" type="car" depart="972.60" departLane="best" departSpeed="max">
        <route edges="A4A3 A3B3 B3C3 C3C4 C4D4 D4D3 D3C3" />
    </vehicle>
    <vehicle id="car1622" type="car" depart="973.20" departLane="best" departSpeed="max">
        <route edges="E3E2 E2E1 E1D1 D1C1 C1B1 B1A1 A1left1" />
    </vehicle>
    <vehicle id="car1623" type="car" depart="973.80" departLane="best" departSpeed="max">
        <route edges="bottom3D0 D0D1 D1D2 D2D3 D3D4 D4E4" />
    </vehicle>
    <vehicle id="car1624" type="car" depart="974.40" departLane="best" departSpeed="max">
        <route edges="top4E4 E4E3 E3E2 E2E1 E1E0 E0right0" />
    </vehicle>
    <vehicle id="car1625" type="car" depart="975.00" departLane="best" departSpeed="max">
        <route edges="left2A2 A2B2 B2C2 C2D2 D2D3 D3D4 D4E4 E4E3" />
    </vehicle>
    <vehicle id="bus65" type="bus_bus" depart="975.00" departLane="best" departSpeed="max">
        <route edges="B0A0 A0A1 A1A2 A2A3 A3A4 A4B4 B4C4 C4D4 D4E4" />
    </vehicle>
    <vehicle id="car1626" type="car" depart="975.60" departLane="best" departSpeed="max">
        <route edges="right0E0 E0D0 D0C0 C0B0 B0A0 A0A1 A1A2 A2left2" />
    </vehicle>
    <vehicle id="car1627" type="car" depart="976.20" departLane="best" departSpeed="max">
        <route edges="bottom0A0 A0A1 A1B1 B1C1" />
    </vehicle>
    <vehicle id="car1628" type="car" depart="976.80" departLane="best" departSpeed="max">
        <route edges="B0C0 C0C1 C1B1 B1A1 A1A0 A0left0" />
    </vehicle>
    <vehicle id="car1629" type="car" depart="977.40" departLane="best" departSpeed="max">
        <route edges="right2E2 E2D2 D2C2 C2C3 C3C4 C4top2" />
    </vehicle>
    <vehicle id="car1630" type="car" depart="978.00" departLane="best" departSpeed="max">
        <route edges="bottom4E0 E0E1 E1E2 E2E3 E3E4 E4D4 D4C4 C4B4 B4A4 A4left4" />
    </vehicle>
    <vehicle id="car1631" type="car" depart="978.60" departLane="best" departSpeed="max">
        <route edges="left1A1 A1B1 B1B0 B0C0 C0C1" />
    </vehicle>
    <vehicle id="car1632" type="car" depart="979.20" departLane="best" departSpeed="max">
        <route edges="A1A2 A2A3 A3B3 B3C3 C3D3 D3D2" />
    </vehicle>
    <vehicle id="car1633" type="car" depart="979.80" departLane="best" departSpeed="max">
        <route edges="bottom3D0 D0D1 D1E1" />
    </vehicle>
    <vehicle id="car1634" type="car" depart="980.40" departLane="best" departSpeed="max">
        <route edges="left1A1 A1B1 B1C1 C1D1 D1E1 E1E0 E0bottom4" />
    </vehicle>
    <vehicle id="car1635" type="car" depart="981.00" departLane="best" departSpeed="max">
        <route edges="left0A0 A0B0 B0C0 C0D0 D0D1 D1D2 D2D3 D3D4 D4E4" />
    </vehicle>
    <vehicle id="truck109" type="truck_truck" depart="981.00" departLane="best" departSpeed="max">
        <route edges="right2E2 E2E1 E1E0 E0right0" />
    </vehicle>
    <vehicle id="moto109" type="moto_motorcycle" depart="981.00" departLane="best" departSpeed="max">
        <route edges="D4E4 E4E3 E3E2 E2E1 E1E0 E0bottom4" />
    </vehicle>
    <vehicle id="car1636" type="car" depart="981.60" departLane="best" departSpeed="max">
        <route edges="B0A0 A0A1 A1A2 A2A3 A3B3 B3C3 C3D3 D3E3 E3right3" />
    </vehicle>
    <vehicle id="car1637" type="car" depart="982.20" departLane="best" departSpeed="max">
        <route edges="B1C1 C1D1 D1E1 E1E0 E0right0" />
    </vehicle>
    <vehicle id="car1638" type="car" depart="982.80" departLane="best" departSpeed="max">
        <route edges="D1D2 D2C2 C2B2 B2A2 A2A1 A1left1" />
    </vehicle>
    <vehicle id="car1639" type="car" depart="983.40" departLane="best" departSpeed="max">
        <route edges="right1E1 E1D1 D1C1 C1C0 C0D0" />
    </vehicle>
    <vehicle id="car1640" type="car" depart="984.00" departLane="best" departSpeed="max">
        <route edges="E1E2 E2D2 D2D3" />
    </vehicle>
    <vehicle id="car1641" type="car" depart="984.60" departLane="best" departSpeed="max">
        <route edges="bottom1B0 B0B1 B1B2 B2B3 B3C3 C3C4 C4B4" />
    </vehicle>
    <vehicle id="car1642" type="car" depart="985.20" departLane="best" departSpeed="max">
        <route edges="right2E2 E2D2 D2C2 C2C3 C3C4 C4D4" />
    </vehicle>
    <vehicle id="car1643" type="car" depart="985.80" departLane="best" departSpeed="max">
        <route edges="top3D4 D4D3 D3D2 D2C2 C2B2 B2A2 A2left2" />
    </vehicle>
    <vehicle id="car1644" type="car" depart="986.40" departLane="best" departSpeed="max">
        <route edges="left3A3 A3B3 B3C3 C3D3 D3E3 E3right3" />
    </vehicle>
    <vehicle id="car1645" type="car" depart="987.00" departLane="best" departSpeed="max">
        <route edges="right2E2 E2D2 D2D3 D3D4 D4top3" />
    </vehicle>
    <vehicle id="car1646" type="car" depart="987.60" departLane="best" departSpeed="max">
        <route edges="E0D0 D0D1 D1D2 D2D3 D3D4 D4E4 E4right4" />
    </vehicle>
    <vehicle id="car1647" type="car" depart="988.20" departLane="best" departSpeed="max">
        <route edges="bottom3D0 D0D1 D1D2 D2D3 D3D4 D4C4 C4top2" />
    </vehicle>
    <vehicle id="car1648" type="car" depart="988.80" departLane="best" departSpeed="max">
        <route edges="left0A0 A0B0 B0C0 C0C1 C1C2 C2C3 C3C4 C4B4" />
    </vehicle>
    <vehicle id="car1649" type="car" depart="989.40" departLane="best" departSpeed="max">
        <route edges="top3D4 D4D3 D3D2 D2D1 D1D0 D0C0 C0B0 B0bottom1" />
    </vehicle>
    <vehicle id="car1650" type="car" depart="990.00" departLane="best" departSpeed="max">
        <route edges="right0E0 E0E1 E1E2 E2E3 E3E4" />
    </vehicle>
    <vehicle id="bus66" type="bus_bus" depart="990.00" departLane="best" departSpeed="max">
        <route edges="B3B2 B2A2 A2A3 A3A4 A4left4" />
    </vehicle>
    <vehicle id="truck110" type="truck_truck" depart="990.00" departLane="best" departSpeed="max">
        <route edges="left1A1 A1B1 B1C1 C1D1 D1D0 D0C0" />
    </vehicle>
    <vehicle id="moto110" type="moto_motorcycle" depart="990.00" departLane="best" departSpeed="max">
        <route edges="top2C4 C4C3 C3C2 C2C1 C1C0 C0bottom2" />
    </vehicle>
    <vehicle id="car1651" type="car" depart="990.60" departLane="best" departSpeed="max">
        <route edges="D3D2 D2C2 C2B2 B2B3 B3B4 B4top1" />
    </vehicle>
    <vehicle id="car1652" type="car" depart="991.20" departLane="best" departSpeed="max">
        <route edges="left2A2 A2B2 B2C2 C2C3 C3B3" />
    </vehicle>
    <vehicle id="car1653" type="car" depart="991.80" departLane="best" departSpeed="max">
        <route edges="B4A4 A4left4" />
    </vehicle>
    <vehicle id="car1654" type="car" depart="992.40" departLane="best" departSpeed="max">
        <route edges="right4E4 E4D4 D4C4 C4B4 B4A4 A4A3 A3left3" />
    </vehicle>
    <vehicle id="car1655" type="car" depart="993.00" departLane="best" departSpeed="max">
        <route edges="C0C1 C1D1 D1E1 E1E0 E0right0" />
    </vehicle>
    <vehicle id="car1656" type="car" depart="993.60" departLane="best" departSpeed="max">
        <route edges="right4E4 E4E3 E3E2 E2E1" />
    </vehicle>
    <vehicle id="car1657" type="car" depart="994.20" departLane="best" departSpeed="max">
        <route edges="top2C4 C4D4 D4E4 E4top4" />
    </vehicle>
    <vehicle id="car1658" type="car" depart="994.80" departLane="best" departSpeed="max">
        <route edges="bottom0A0 A0A1 A1A2 A2A3 A3A4 A4B4 B4C4 C4D4" />
    </vehicle>
    <vehicle id="car1659" type="car" depart="995.40" departLane="best" departSpeed="max">
        <route edges="D1C1 C1B1 B1A1 A1A0" />
    </vehicle>
    <vehicle id="car1660" type="car" depart="996.00" departLane="best" departSpeed="max">
        <route edges="B1B0 B0C0 C0D0 D0D1 D1D2 D2D3 D3D4 D4top3" />
    </vehicle>
    <vehicle id="car1661" type="car" depart="996.60" departLane="best" departSpeed="max">
        <route edges="bottom1B0 B0B1 B1C1" />
    </vehicle>
    <vehicle id="car1662" type="car" depart="997.20" departLane="best" departSpeed="max">
        <route edges="B2C2 C2D2 D2D1" />
    </vehicle>
    <vehicle id="car1663" type="car" depart="997.80" departLane="best" departSpeed="max">
        <route edges="B1B2 B2C2 C2D2 D2D1 D1D0 D0bottom3" />
    </vehicle>
    <vehicle id="car1664" type="car" depart="998.40" departLane="best" departSpeed="max">
        <route edges="top1B4 B4B3 B3B2 B2B1 B1B0" />
    </vehicle>
    <vehicle id="car1665" type="car" depart="999.00" departLane="best" departSpeed="max">
        <route edges="bottom0A0 A0B0 B0C0 C0D0 D0bottom3" />
    </vehicle>
    <vehicle id="truck111" type="truck_truck" depart="999.00" departLane="best" departSpeed="max">
        <route edges="E4D4 D4C4" />
    </vehicle>
    <vehicle id="moto111" type="moto_motorcycle" depart="999.00" departLane="best" departSpeed="max">
        <route edges="E4E3 E3E2 E2E1 E1E0 E0D0 D0bottom3" />
    </vehicle>
    <vehicle id="car1666" type="car" depart="999.60" departLane="best" departSpeed="max">
        <route edges="bottom4E0 E0E1 E1E2 E2E3 E3D3 D3C3 C3B3 B3B2" />
    </vehicle>
    <vehicle id="car1667" type="car" depart="1000.20" departLane="best" departSpeed="max">
        <route edges="A0A1 A1A2 A2A3 A3A4 A4top0" />
    </vehicle>
    <vehicle id="car1668" type="car" depart="1000.80" departLane="best" departSpeed="max">
        <route edges="C2C1 C1C0 C0D0 D0E0 E0E1" />
    </vehicle>
    <vehicle id="car1669" type="car" depart="1001.40" departLane="best" departSpeed="max">
        <route edges="E4D4 D4D3 D3D2 D2D1 D1E1 E1right1" />
    </vehicle>
    <vehicle id="car1670" type="car" depart="1002.00" departLane="best" departSpeed="max">
        <route edges="B3A3 A3A4 A4B4 B4C4 C4D4 D4top3" />
    </vehicle>
    <vehicle id="car1671" type="car" depart="1002.60" departLane="best" departSpeed="max">
        <route edges="top0A4 A4A3 A3A2 A2A1 A1A0 A0B0 B0C0 C0bottom2" />
    </vehicle>
    <vehicle id="car1672" type="car" depart="1003.20" departLane="best" departSpeed="max">
        <route edges="D4C4 C4B4 B4B3 B3B2 B2B1 B1B0 B0bottom1" />
    </vehicle>
    <vehicle id="car1673" type="car" depart="1003.80" departLane="best" departSpeed="max">
        <route edges="bottom3D0 D0D1 D1D2 D2D3 D3C3 C3B3 B3A3 A3left3" />
    </vehicle>
    <vehicle id="car1674" type="car" depart="1004.40" departLane="best" departSpeed="max">
        <route edges="left0A0 A0B0 B0C0 C0D0 D0E0 E0E1 E1right1" />
    </vehicle>
    <vehicle id="car1675" type="car" depart="1005.00" departLane="best" departSpeed="max">
        <route edges="right4E4 E4D4 D4C4 C4B4 B4A4 A4A3 A3A2 A2left2" />
    </vehicle>
    <vehicle id="bus67" type="bus_bus" depart="1005.00" departLane="best" departSpeed="max">
        <route edges="right0E0 E0D0 D0D1 D1C1 C1C0" />
    </vehicle>
    <vehicle id="car1676" type="car" depart="1005.60" departLane="best" departSpeed="max">
        <route edges="bottom3D0 D0D1 D1D2 D2D3 D3D4 D4C4 C4B4 B4A4 A4top0" />
    </vehicle>
    <vehicle id="car1677" type="car" depart="1006.20" departLane="best" departSpeed="max">
        <route edges="top0A4 A4A3 A3A2 A2B2 B2B1 B1A1 A1A2" />
    </vehicle>
    <vehicle id="car1678" type="car" depart="1006.80" departLane="best" departSpeed="max">
        <route edges="bottom2C0 C0B0 B0A0 A0bottom0" />
    </vehicle>
    <vehicle id="car1679" type="car" depart="1007.40" departLane="best" departSpeed="max">
        <route edges="bottom4E0 E0E1 E1E2 E2E3 E3E4 E4D4 D4C4 C4B4 B4top1" />
    </vehicle>
    <vehicle id="car1680" type="car" depart="1008.00" departLane="best" departSpeed="max">
        <route edges="left0A0 A0B0 B0C0 C0D0 D0E0 E0E1 E1E2 E2E3 E3right3" />
    </vehicle>
    <vehicle id="truck112" type="truck_truck" depart="1008.00" departLane="best" departSpeed="max">
        <route edges="E1D1 D1D2 D2D3 D3E3 E3right3" />
    </vehicle>
    <vehicle id="moto112" type="moto_motorcycle" depart="1008.00" departLane="best" departSpeed="max">
        <route edges="top4E4 E4E3 E3E2 E2D2 D2C2 C2B2 B2A2 A2left2" />
    </vehicle>
    <vehicle id="car1681" type="car" depart="1008.60" departLane="best" departSpeed="max">
        <route edges="bottom3D0 D0D1 D1D2 D2D3 D3D4 D4C4 C4C3" />
    </vehicle>
    <vehicle id="car1682" type="car" depart="1009.20" departLane="best" departSpeed="max">
        <route edges="top4E4 E4E3 E3E2 E2E1 E1D1 D1C1 C1B1" />
    </vehicle>
    <vehicle id="car1683" type="car" depart="1009.80" departLane="best" departSpeed="max">
        <route edges="right1E1 E1D1 D1C1 C1C2 C2C3 C3B3 B3B2" />
    </vehicle>
    <vehicle id="car1684" type="car" depart="1010.40" departLane="best" departSpeed="max">
        <route edges="C2C3 C3D3 D3E3 E3E2 E2E1 E1E0 E0bottom4" />
    </vehicle>
    <vehicle id="car1685" type="car" depart="1011.00" departLane="best" departSpeed="max">
        <route edges="right0E0 E0D0 D0C0 C0B0 B0bottom1" />
    </vehicle>
    <vehicle id="car1686" type="car" depart="1011.60" departLane="best" departSpeed="max">
        <route edges="bottom0A0 A0A1 A1A2 A2B2 B2C2 C2D2" />
    </vehicle>
    <vehicle id="car1687" type="car" depart="1012.20" departLane="best" departSpeed="max">
        <route edges="E1E2 E2D2 D2C2 C2C3" />
    </vehicle>
    <vehicle id="car1688" type="car" depart="1012.80" departLane="best" departSpeed="max">
        <route edges="left2A2 A2B2 B2C2 C2D2 D2D3 D3E3 E3E2 E2D2" />
    </vehicle>
    <vehicle id="car1689" type="car" depart="1013.40" departLane="best" departSpeed="max">
        <route edges="right3E3 E3D3 D3D2 D2D1 D1D0 D0bottom3" />
    </vehicle>
    <vehicle id="car1690" type="car" depart="1014.00" departLane="best" departSpeed="max">
        <route edges="bottom0A0 A0A1 A1A2 A2A3 A3left3" />
    </vehicle>
    <vehicle id="car1691" type="car" depart="1014.60" departLane="best" departSpeed="max">
        <route edges="top3D4 D4E4 E4E3 E3E2 E2D2 D2D3" />
    </vehicle>
    <vehicle id="car1692" type="car" depart="1015.20" departLane="best" departSpeed="max">
        <route edges="top3D4 D4D3 D3D2 D2D1 D1E1 E1E0 E0D0" />
    </vehicle>
    <vehicle id="car1693" type="car" depart="1015.80" departLane="best" departSpeed="max">
        <route edges="bottom1B0 B0B1 B1B2 B2B3 B3A3" />
    </vehicle>
    <vehicle id="car1694" type="car" depart="1016.40" departLane="best" departSpeed="max">
        <route edges="A2B2 B2B3 B3A3 A3A4 A4B4" />
    </vehicle>
    <vehicle id="car1695" type="car" depart="1017.00" departLane="best" departSpeed="max">
        <route edges="top1B4 B4B3 B3B2" />
    </vehicle>
    <vehicle id="truck113" type="truck_truck" depart="1017.00" departLane="best" departSpeed="max">
        <route edges="left0A0 A0B0 B0C0 C0C1 C1C2 C2C3 C3D3 D3D2" />
    </vehicle>
    <vehicle id="moto113" type="moto_motorcycle" depart="1017.00" departLane="best" departSpeed="max">
        <route edges="B1B0 B0A0 A0A1 A1A2 A2A3" />
    </vehicle>
    <vehicle id="car1696" type="car" depart="1017.60" departLane="best" departSpeed="max">
        <route edges="bottom0A0 A0B0 B0C0 C0bottom2" />
    </vehicle>
    <vehicle id="car1697" type="car" depart="1018.20" departLane="best" departSpeed="max">
        <route edges="A3A2 A2B2 B2C2 C2D2 D2E2 E2E3 E3E4 E4top4" />
    </vehicle>
    <vehicle id="car1698" type="car" depart="1018.80" departLane="best" departSpeed="max">
        <route edges="D2D3 D3D4 D4E4" />
    </vehicle>
    <vehicle id="car1699" type="car" depart="1019.40" departLane="best" departSpeed="max">
        <route edges="bottom2C0 C0C1 C1D1 D1E1 E1right1" />
    </vehicle>
    <vehicle id="car1700" type="car" depart="1020.00" departLane="best" departSpeed="max">
        <route edges="right4E4 E4D4 D4C4 C4B4 B4A4 A4top0" />
    </vehicle>
    <vehicle id="bus68" type="bus_bus" depart="1020.00" departLane="best" departSpeed="max">
        <route edges="left2A2 A2B2 B2B1 B1B0 B0bottom1" />
    </vehicle>
    <vehicle id="car1701" type="car" depart="1020.60" departLane="best" departSpeed="max">
        <route edges="bottom3D0 D0D1 D1D2 D2D3 D3C3 C3B3 B3A3 A3left3" />
    </vehicle>
    <vehicle id="car1702" type="car" depart="1021.20" departLane="best" departSpeed="max">
        <route edges="left2A2 A2A3 A3B3 B3B2" />
    </vehicle>
    <vehicle id="car1703" type="car" depart="1021.80" departLane="best" departSpeed="max">
        <route edges="left2A2 A2B2 B2C2 C2D2 D2E2 E2E1 E1right1" />
    </vehicle>
    <vehicle id="car1704" type="car" depart="1022.40" departLane="best" departSpeed="max">
        <route edges="bottom2C0 C0C1 C1C2 C2B2 B2B3 B3C3" />
    </vehicle>
    <vehicle id="car1705" type="car" depart="1023.00" departLane="best" departSpeed="max">
        <route edges="top1B4 B4C4 C4C3 C3B3" />
    </vehicle>
    <vehicle id="car1706" type="car" depart="1023.60" departLane="best" departSpeed="max">
        <route edges="D3E3 E3E2 E2right2" />
    </vehicle>
    <vehicle id="car1707" type="car" depart="1024.20" departLane="best" departSpeed="max">
        <route edges="bottom1B0 B0B1 B1C1 C1C2" />
    </vehicle>
    <vehicle id="car1708" type="car" depart="1024.80" departLane="best" departSpeed="max">
        <route edges="left0A0 A0B0 B0C0 C0C1 C1C2 C2C3" />
    </vehicle>
    <vehicle id="car1709" type="car" depart="1025.40" departLane="best" departSpeed="max">
        <route edges="B0A0 A0A1 A1B1 B1C1 C1D1 D1E1" />
    </vehicle>
    <vehicle id="car1710" type="car" depart="1026.00" departLane="best" departSpeed="max">
        <route edges="C2B2 B2A2 A2A3 A3left3" />
    </vehicle>
    <vehicle id="truck114" type="truck_truck" depart="1026.00" departLane="best" departSpeed="max">
        <route edges="top2C4 C4D4 D4E4 E4top4" />
    </vehicle>
    <vehicle id="moto114" type="moto_motorcycle" depart="1026.00" departLane="best" departSpeed="max">
        <route edges="top2C4 C4C3 C3C2 C2C1 C1C0 C0B0 B0bottom1" />
    </vehicle>
    <vehicle id="car1711" type="car" depart="1026.60" departLane="best" departSpeed="max">
        <route edges="B2B1 B1A1 A1A2 A2A3 A3A4 A4left4" />
    </vehicle>
    <vehicle id="car1712" type="car" depart="1027.20" departLane="best" departSpeed="max">
        <route edges="right3E3 E3D3 D3D4 D4top3" />
    </vehicle>
    <vehicle id="car1713" type="car" depart="1027.80" departLane="best" departSpeed="max">
        <route edges="bottom1B0 B0B1 B1C1 C1C2" />
    </vehicle>
    <vehicle id="car1714" type="car" depart="1028.40" departLane="best" departSpeed="max">
        <route edges="C1D1 D1D2 D2D3 D3C3 C3B3 B3A3 A3A4" />
    </vehicle>
    <vehicle id="car1715" type="car" depart="1029.00" departLane="best" departSpeed="max">
        <route edges="right4E4 E4D4 D4C4 C4B4 B4A4 A4A3 A3A2 A2A1 A1A0 A0bottom0" />
    </vehicle>
    <vehicle id="car1716" type="car" depart="1029.60" departLane="best" departSpeed="max">
        <route edges="A2B2 B2C2 C2C3 C3C4 C4top2" />
    </vehicle>
    <vehicle id="car1717" type="car" depart="1030.20" departLane="best" departSpeed="max">
        <route edges="B4B3 B3B2 B2B1 B1C1 C1D1 D1D0" />
    </vehicle>
    <vehicle id="car1718" type="car" depart="1030.80" departLane="best" departSpeed="max">
        <route edges="A2B2 B2C2 C2C3 C3C4 C4top2" />
    </vehicle>
    <vehicle id="car1719" type="car" depart="1031.40" departLane="best" departSpeed="max">
        <route edges="A3B3 B3B4 B4A4 A4top0" />
    </vehicle>
    <vehicle id="car1720" type="car" depart="1032.00" departLane="best" departSpeed="max">
        <route edges="C0C1 C1C2 C2C3 C3C4 C4D4 D4E4 E4right4" />
    </vehicle>
    <vehicle id="car1721" type="car" depart="1032.60" departLane="best" departSpeed="max">
        <route edges="left0A0 A0B0 B0C0 C0C1 C1C2 C2C3 C3C4 C4top2" />
    </vehicle>
    <vehicle id="car1722" type="car" depart="1033.20" departLane="best" departSpeed="max">
        <route edges="A1A2 A2A3 A3A4 A4B4 B4C4 C4D4 D4top3" />
    </vehicle>
    <vehicle id="car1723" type="car" depart="1033.80" departLane="best" departSpeed="max">
        <route edges="left2A2 A2B2 B2B1 B1B0 B0bottom1" />
    </vehicle>
    <vehicle id="car1724" type="car" depart="1034.40" departLane="best" departSpeed="max">
        <route edges="top4E4 E4E3 E3E2 E2right2" />
    </vehicle>
    <vehicle id="car1725" type="car" depart="1035.00" departLane="best" departSpeed="max">
        <route edges="B4C4 C4D4 D4E4 E4E3 E3E2 E2E1 E1right1" />
    </vehicle>
    <vehicle id="bus69" type="bus_bus" depart="1035.00" departLane="best" departSpeed="max">
        <route edges="left3A3 A3B3 B3B2 B2B1 B1B0 B0bottom1" />
    </vehicle>
    <vehicle id="truck115" type="truck_truck" depart="1035.00" departLane="best" departSpeed="max">
        <route edges="bottom3D0 D0D1 D1D2 D2C2 C2B2 B2A2 A2A1" />
    </vehicle>
    <vehicle id="moto115" type="moto_motorcycle" depart="1035.00" departLane="best" departSpeed="max">
        <route edges="B0A0 A0A1 A1A2 A2left2" />
    </vehicle>
    <vehicle id="car1726" type="car" depart="1035.60" departLane="best" departSpeed="max">
        <route edges="left0A0 A0B0 B0C0 C0D0 D0E0 E0right0" />
    </vehicle>
    <vehicle id="car1727" type="car" depart="1036.20" departLane="best" departSpeed="max">
        <route edges="right3E3 E3D3 D3C3 C3B3 B3A3 A3left3" />
    </vehicle>
    <vehicle id="car1728" type="car" depart="1036.80" departLane="best" departSpeed="max">
        <route edges="left2A2 A2A3 A3A4 A4top0" />
    </vehicle>
    <vehicle id="car1729" type="car" depart="1037.40" departLane="best" departSpeed="max">
        <route edges="right0E0 E0D0 D0C0 C0C1 C1C2 C2B2 B2B1" />
    </vehicle>
    <vehicle id="car1730" type="car" depart="1038.00" departLane="best" departSpeed="max">
        <route edges="bottom0A0 A0B0 B0C0 C0D0 D0E0" />
    </vehicle>
    <vehicle id="car1731" type="car" depart="1038.60" departLane="best" departSpeed="max">
        <route edges="B1C1 C1C2 C2C3 C3C4 C4B4 B4A4 A4A3" />
    </vehicle>
    <vehicle id="car1732" type="car" depart="1039.20" departLane="best" departSpeed="max">
        <route edges="right4E4 E4E3 E3E2 E2D2 D2C2 C2C3" />
    </vehicle>
    <vehicle id="car1733" type="car" depart="1039.80" departLane="best" departSpeed="max">
        <route edges="E3D3 D3C3 C3B3 B3A3 A3A2 A2left2" />
    </vehicle>
    <vehicle id="car1734" type="car" depart="1040.40" departLane="best" departSpeed="max">
        <route edges="right2E2 E2D2 D2C2 C2C3" />
    </vehicle>
    <vehicle id="car1735" type="car" depart="1041.00" departLane="best" departSpeed="max">
        <route edges="B2C2 C2D2 D2D1 D1D0 D0bottom3" />
    </vehicle>
    <vehicle id="car1736" type="car" depart="1041.60" departLane="best" departSpeed="max">
        <route edges="right1E1 E1D1 D1D2 D2C2" />
    </vehicle>
    <vehicle id="car1737" type="car" depart="1042.20" departLane="best" departSpeed="max">
        <route edges="bottom2C0 C0C1 C1C2 C2C3 C3B3 B3B4" />
    </vehicle>
    <vehicle id="car1738" type="car" depart="1042.80" departLane="best" departSpeed="max">
        <route edges="A2B2 B2C2 C2C3 C3D3" />
    </vehicle>
    <vehicle id="car1739" type="car" depart="1043.40" departLane="best" departSpeed="max">
        <route edges="right2E2 E2D2 D2C2 C2B2 B2B3 B3B4 B4A4" />
    </vehicle>
    <vehicle id="car1740" type="car" depart="1044.00" departLane="best" departSpeed="max">
        <route edges="left0A0 A0B0 B0C0 C0D0 D0E0 E0E1" />
    </vehicle>
    <vehicle id="truck116" type="truck_truck" depart="1044.00" departLane="best" departSpeed="max">
        <route edges="bottom2C0 C0C1 C1C2 C2C3 C3D3 D3E3 E3right3" />
    </vehicle>
    <vehicle id="moto116" type="moto_motorcycle" depart="1044.00" departLane="best" departSpeed="max">
        <route edges="A1A2 A2A3 A3B3 B3C3 C3D3" />
    </vehicle>
    <vehicle id="car1741" type="car" depart="1044.60" departLane="best" departSpeed="max">
        <route edges="right1E1 E1E2 E2E3 E3E4 E4D4 D4D3" />
    </vehicle>
    <vehicle id="car1742" type="car" depart="1045.20" departLane="best" departSpeed="max">
        <route edges="B1B0 B0A0 A0A1 A1A2 A2left2" />
    </vehicle>
    <vehicle id="car1743" type="car" depart="1045.80" departLane="best" departSpeed="max">
        <route edges="bottom1B0 B0B1 B1B2 B2B3 B3B4 B4A4 A4left4" />
    </vehicle>
    <vehicle id="car1744" type="car" depart="1046.40" departLane="best" departSpeed="max">
        <route edges="right4E4 E4D4 D4C4 C4B4 B4B3 B3B2 B2B1 B1B0 B0C0" />
    </vehicle>
    <vehicle id="car1745" type="car" depart="1047.00" departLane="best" departSpeed="max">
        <route edges="C1B1 B1B2 B2B3 B3B4 B4C4 C4D4 D4top3" />
    </vehicle>
    <vehicle id="car1746" type="car" depart="1047.60" departLane="best" departSpeed="max">
        <route edges="right2E2 E2E1 E1E0 E0D0 D0C0" />
    </vehicle>
    <vehicle id="car1747" type="car" depart="1048.20" departLane="best" departSpeed="max">
        <route edges="B2B1 B1A1 A1A0 A0B0" />
    </vehicle>
    <vehicle id="car1748" type="car" depart="1048.80" departLane="best" departSpeed="max">
        <route edges="left2A2 A2B2 B2C2 C2D2 D2D3 D3E3" />
    </vehicle>
    <vehicle id="car1749" type="car" depart="1049.40" departLane="best" departSpeed="max">
        <route edges="D2C2 C2C3 C3B3 B3B2" />
    </vehicle>
    <vehicle id="car1750" type="car" depart="1050.00" departLane="best" departSpeed="max">
        <route edges="B3C3 C3D3 D3D2 D2D1" />
    </vehicle>
    <vehicle id="bus70" type="bus_bus" depart="1050.00" departLane="best" departSpeed="max">
        <route edges="top1B4 B4B3 B3B2 B2B1 B1B0 B0C0 C0D0 D0E0 E0bottom4" />
    </vehicle>
    <vehicle id="car1751" type="car" depart="1050.60" departLane="best" departSpeed="max">
        <route edges="C3D3 D3E3 E3E2 E2E1" />
    </vehicle>
    <vehicle id="car1752" type="car" depart="1051.20" departLane="best" departSpeed="max">
        <route edges="E3E2 E2D2 D2C2 C2C3 C3B3 B3B2" />
    </vehicle>
    <vehicle id="car1753" type="car" depart="1051.80" departLane="best" departSpeed="max">
        <route edges="D0C0 C0C1 C1C2 C2C3 C3D3 D3D4" />
    </vehicle>
    <vehicle id="car1754" type="car" depart="1052.40" departLane="best" departSpeed="max">
        <route edges="right1E1 E1D1 D1C1 C1B1 B1B2 B2B3 B3B4 B4top1" />
    </vehicle>
    <vehicle id="car1755" type="car" depart="1053.00" departLane="best" departSpeed="max">
        <route edges="right2E2 E2E1 E1D1 D1C1 C1C2" />
    </vehicle>
    <vehicle id="truck117" type="truck_truck" depart="1053.00" departLane="best" departSpeed="max">
        <route edges="C1D1 D1D2 D2D3 D3D4 D4C4 C4B4 B4A4 A4top0" />
    </vehicle>
    <vehicle id="moto117" type="moto_motorcycle" depart="1053.00" departLane="best" departSpeed="max">
        <route edges="left1A1 A1B1 B1B0 B0bottom1" />
    </vehicle>
    <vehicle id="car1756" type="car" depart="1053.60" departLane="best" departSpeed="max">
        <route edges="C3D3 D3D2 D2D1 D1D0 D0C0 C0B0 B0bottom1" />
    </vehicle>
    <vehicle id="car1757" type="car" depart="1054.20" departLane="best" departSpeed="max">
        <route edges="left2A2 A2B2 B2C2 C2D2 D2E2 E2E1 E1E0 E0bottom4" />
    </vehicle>
    <vehicle id="car1758" type="car" depart="1054.80" departLane="best" departSpeed="max">
        <route edges="bottom0A0 A0A1 A1A2 A2A3 A3A4 A4B4 B4C4 C4D4 D4D3" />
    </vehicle>
    <vehicle id="car1759" type="car" depart="1055.40" departLane="best" departSpeed="max">
        <route edges="B4B3 B3A3 A3A4 A4left4" />
    </vehicle>
    <vehicle id="car1760" type="car" depart="1056.00" departLane="best" departSpeed="max">
        <route edges="E2D2 D2C2 C2B2 B2A2" />
    </vehicle>
    <vehicle id="car1761" type="car" depart="1056.60" departLane="best" departSpeed="max">
        <route edges="bottom3D0 D0D1 D1D2 D2D3 D3C3 C3C4 C4D4 D4D3" />
    </vehicle>
    <vehicle id="car1762" type="car" depart="1057.20" departLane="best" departSpeed="max">
        <route edges="left4A4 A4A3 A3A2" />
    </vehicle>
    <vehicle id="car1763" type="car" depart="1057.80" departLane="best" departSpeed="max">
        <route edges="top3D4 D4D3 D3D2 D2D1 D1D0 D0C0 C0B0 B0A0 A0A1" />
    </vehicle>
    <vehicle id="car1764" type="car" depart="1058.40" departLane="best" departSpeed="max">
        <route edges="B1A1 A1A2 A2left2" />
    </vehicle>
    <vehicle id="car1765" type="car" depart="1059.00" departLane="best" departSpeed="max">
        <route edges="top2C4 C4C3 C3C2 C2C1 C1C0 C0D0" />
    </vehicle>
    <vehicle id="car1766" type="car" depart="1059.60" departLane="best" departSpeed="max">
        <route edges="E1D1 D1D2 D2D3 D3D4 D4E4 E4top4" />
    </vehicle>
    <vehicle id="car1767" type="car" depart="1060.20" departLane="best" departSpeed="max">
        <route edges="left1A1 A1A2 A2A3 A3B3 B3C3 C3C2" />
    </vehicle>
    <vehicle id="car1768" type="car" depart="1060.80" departLane="best" departSpeed="max">
        <route edges="left4A4 A4B4 B4C4 C4D4 D4D3 D3D2 D2D1 D1D0 D0bottom3" />
    </vehicle>
    <vehicle id="car1769" type="car" depart="1061.40" departLane="best" departSpeed="max">
        <route edges="top3D4 D4D3 D3D2 D2D1 D1E1 E1right1" />
    </vehicle>
    <vehicle id="car1770" type="car" depart="1062.00" departLane="best" departSpeed="max">
        <route edges="left2A2 A2B2 B2C2 C2C1 C1C0 C0bottom2" />
    </vehicle>
    <vehicle id="truck118" type="truck_truck" depart="1062.00" departLane="best" departSpeed="max">
        <route edges="D0C0 C0B0 B0A0 A0A1 A1A2 A2A3 A3A4 A4left4" />
    </vehicle>
    <vehicle id="moto118" type="moto_motorcycle" depart="1062.00" departLane="best" departSpeed="max">
        <route edges="A1A2 A2B2 B2B1 B1B0 B0A0 A0bottom0" />
    </vehicle>
    <vehicle id="car1771" type="car" depart="1062.60" departLane="best" departSpeed="max">
        <route edges="C1C2 C2D2 D2D3" />
    </vehicle>
    <vehicle id="car1772" type="car" depart="1063.20" departLane="best" departSpeed="max">
        <route edges="right2E2 E2D2 D2C2 C2B2 B2B1 B1B0 B0bottom1" />
    </vehicle>
    <vehicle id="car1773" type="car" depart="1063.80" departLane="best" departSpeed="max">
        <route edges="A2A3 A3B3 B3C3 C3D3 D3D2 D2D1 D1D0 D0bottom3" />
    </vehicle>
    <vehicle id="car1774" type="car" depart="1064.40" departLane="best" departSpeed="max">
        <route edges="bottom2C0 C0C1 C1C2 C2C3 C3C4 C4B4 B4A4 A4left4" />
    </vehicle>
    <vehicle id="car1775" type="car" depart="1065.00" departLane="best" departSpeed="max">
        <route edges="B4C4 C4C3 C3C2 C2C1 C1C0 C0B0 B0A0 A0bottom0" />
    </vehicle>
    <vehicle id="bus71" type="bus_bus" depart="1065.00" departLane="best" departSpeed="max">
        <route edges="bottom3D0 D0D1 D1E1 E1E2 E2D2" />
    </vehicle>
    <vehicle id="car1776" type="car" depart="1065.60" departLane="best" departSpeed="max">
        <route edges="C3C2 C2C1 C1C0 C0B0 B0A0 A0A1" />
    </vehicle>
    <vehicle id="car1777" type="car" depart="1066.20" departLane="best" departSpeed="max">
        <route edges="B4A4 A4A3 A3B3 B3C3 C3D3 D3E3 E3E4 E4top4" />
    </vehicle>
    <vehicle id="car1778" type="car" depart="1066.80" departLane="best" departSpeed="max">
        <route edges="right2E2 E2D2 D2C2 C2C1 C1B1 B1B2 B2C2" />
    </vehicle>
    <vehicle id="car1779" type="car" depart="1067.40" departLane="best" departSpeed="max">
        <route edges="A4B4 B4B3 B3B2 B2B1 B1A1 A1left1" />
    </vehicle>
    <vehicle id="car1780" type="car" depart="1068.00" departLane="best" departSpeed="max">
        <route edges="D0E0 E0E1 E1right1" />
    </vehicle>
    <vehicle id="car1781" type="car" depart="1068.60" departLane="best" departSpeed="max">
        <route edges="top1B4 B4C4 C4C3 C3C2 C2B2 B2B3" />
    </vehicle>
    <vehicle id="car1782" type="car" depart="1069.20" departLane="best" departSpeed="max">
        <route edges="top3D4 D4D3 D3D2 D2D1 D1D0 D0C0 C0B0 B0B1" />
    </vehicle>
    <vehicle id="car1783" type="car" depart="1069.80" departLane="best" departSpeed="max">
        <route edges="left0A0 A0A1 A1A2 A2A3 A3left3" />
    </vehicle>
    <vehicle id="car1784" type="car" depart="1070.40" departLane="best" departSpeed="max">
        <route edges="D1C1 C1C2 C2C3 C3C4 C4D4 D4E4 E4right4" />
    </vehicle>
    <vehicle id="car1785" type="car" depart="1071.00" departLane="best" departSpeed="max">
        <route edges="right2E2 E2E3 E3E4 E4right4" />
    </vehicle>
    <vehicle id="truck119" type="truck_truck" depart="1071.00" departLane="best" departSpeed="max">
        <route edges="right3E3 E3D3 D3C3 C3C4 C4B4" />
    </vehicle>
    <vehicle id="moto119" type="moto_motorcycle" depart="1071.00" departLane="best" departSpeed="max">
        <route edges="left3A3 A3B3 B3B2 B2B1 B1B0 B0A0 A0A1" />
    </vehicle>
    <vehicle id="car1786" type="car" depart="1071.60" departLane="best" departSpeed="max">
        <route edges="top0A4 A4A3 A3A2 A2A1 A1B1 B1C1 C1D1 D1E1 E1E2" />
    </vehicle>
    <vehicle id="car1787" type="car" depart="1072.20" departLane="best" departSpeed="max">
        <route edges="bottom4E0 E0E1 E1E2 E2E3 E3E4 E4D4 D4C4" />
    </vehicle>
    <vehicle id="car1788" type="car" depart="1072.80" departLane="best" departSpeed="max">
        <route edges="right1E1 E1E0 E0bottom4" />
    </vehicle>
    <vehicle id="car1789" type="car" depart="1073.40" departLane="best" departSpeed="max">
        <route edges="top3D4 D4D3 D3D2 D2D1 D1D0 D0C0 C0bottom2" />
    </vehicle>
    <vehicle id="car1790" type="car" depart="1074.00" departLane="best" departSpeed="max">
        <route edges="bottom0A0 A0B0 B0C0 C0D0 D0D1" />
    </vehicle>
    <vehicle id="car1791" type="car" depart="1074.60" departLane="best" departSpeed="max">
        <route edges="A4B4 B4C4 C4C3 C3C2 C2C1 C1D1 D1D2" />
    </vehicle>
    <vehicle id="car1792" type="car" depart="1075.20" departLane="best" departSpeed="max">
        <route edges="top4E4 E4E3 E3D3 D3D2" />
    </vehicle>
    <vehicle id="car1793" type="car" depart="1075.80" departLane="best" departSpeed="max">
        <route edges="C2D2 D2D1 D1C1 C1B1 B1A1" />
    </vehicle>
    <vehicle id="car1794" type="car" depart="1076.40" departLane="best" departSpeed="max">
        <route edges="top3D4 D4D3 D3C3 C3B3" />
    </vehicle>
    <vehicle id="car1795" type="car" depart="1077.00" departLane="best" departSpeed="max">
        <route edges="A0B0 B0C0 C0D0 D0E0 E0E1 E1right1" />
    </vehicle>
    <vehicle id="car1796" type="car" depart="1077.60" departLane="best" departSpeed="max">
        <route edges="C3C4 C4B4 B4A4 A4A3 A3A2 A2A1 A1left1" />
    </vehicle>
    <vehicle id="car1797" type="car" depart="1078.20" departLane="best" departSpeed="max">
        <route edges="left3A3 A3B3 B3C3 C3D3 D3E3 E3E2 E2E1 E1right1" />
    </vehicle>
    <vehicle id="car1798" type="car" depart="1078.80" departLane="best" departSpeed="max">
        <route edges="B0A0 A0A1 A1A2 A2A3 A3B3 B3C3 C3D3 D3E3 E3right3" />
    </vehicle>
    <vehicle id="car1799" type="car" depart="1079.40" departLane="best" departSpeed="max">
        <route edges="bottom1B0 B0B1 B1B2 B2C2" />
    </vehicle>
    <vehicle id="car1800" type="car" depart="1080.00" departLane="best" departSpeed="max">
        <route edges="top1B4 B4B3 B3B2 B2B1 B1B0 B0A0" />
    </vehicle>
    <vehicle id="bus72" type="bus_bus" depart="1080.00" departLane="best" departSpeed="max">
        <route edges="left0A0 A0B0 B0C0 C0D0 D0D1 D1D2 D2D3 D3D4 D4top3" />
    </vehicle>
    <vehicle id="truck120" type="truck_truck" depart="1080.00" departLane="best" departSpeed="max">
        <route edges="B0C0 C0C1 C1C2 C2C3 C3B3" />
    </vehicle>
    <vehicle id="moto120" type="moto_motorcycle" depart="1080.00" departLane="best" departSpeed="max">
        <route edges="C3B3 B3B2 B2B1 B1B0 B0C0 C0bottom2" />
    </vehicle>
    <vehicle id="car1801" type="car" depart="1080.60" departLane="best" departSpeed="max">
        <route edges="top1B4 B4B3 B3B2 B2C2 C2C1" />
    </vehicle>
    <vehicle id="car1802" type="car" depart="1081.20" departLane="best" departSpeed="max">
        <route edges="C1C2 C2C3 C3C4 C4B4 B4A4 A4top0" />
    </vehicle>
    <vehicle id="car1803" type="car" depart="1081.80" departLane="best" departSpeed="max">
        <route edges="B1C1 C1D1 D1E1 E1E2 E2E3 E3right3" />
    </vehicle>
    <vehicle id="car1804" type="car" depart="1082.40" departLane="best" departSpeed="max">
        <route edges="left3A3 A3B3 B3C3 C3D3 D3D2 D2E2" />
    </vehicle>
    <vehicle id="car1805" type="car" depart="1083.00" departLane="best" departSpeed="max">
        <route edges="left1A1 A1B1 B1C1 C1D1 D1E1 E1E0 E0bottom4" />
    </vehicle>
    <vehicle id="car1806" type="car" depart="1083.60" departLane="best" departSpeed="max">
        <route edges="bottom3D0 D0C0 C0B0 B0A0 A0left0" />
    </vehicle>
    <vehicle id="car1807" type="car" depart="1084.20" departLane="best" departSpeed="max">
        <route edges="bottom1B0 B0C0 C0D0 D0bottom3" />
    </vehicle>
    <vehicle id="car1808" type="car" depart="1084.80" departLane="best" departSpeed="max">
        <route edges="bottom1B0 B0B1 B1B2 B2B3 B3B4 B4C4 C4D4 D4E4 E4top4" />
    </vehicle>
    <vehicle id="car1809" type="car" depart="1085.40" departLane="best" departSpeed="max">
        <route edges="top1B4 B4B3 B3B2 B2C2 C2D2 D2E2 E2right2" />
    </vehicle>
    <vehicle id="car1810" type="car" depart="1086.00" departLane="best" departSpeed="max">
        <route edges="bottom1B0 B0B1 B1B2 B2B3 B3B4 B4C4 C4D4 D4E4 E4top4" />
    </vehicle>
    <vehicle id="car1811" type="car" depart="1086.60" departLane="best" departSpeed="max">
        <route edges="top1B4 B4B3 B3B2 B2B1 B1B0 B0C0" />
    </vehicle>
    <vehicle id="car1812" type="car" depart="1087.20" departLane="best" departSpeed="max">
        <route edges="C2C1 C1B1 B1B2 B2B3 B3B4 B4C4 C4top2" />
    </vehicle>
    <vehicle id="car1813" type="car" depart="1087.80" departLane="best" departSpeed="max">
        <route edges="A3A4 A4B4 B4C4 C4D4 D4E4 E4E3 E3E2 E2E1 E1E0 E0right0" />
    </vehicle>
    <vehicle id="car1814" type="car" depart="1088.40" departLane="best" departSpeed="max">
        <route edges="bottom1B0 B0B1 B1B2 B2B3 B3B4 B4C4 C4C3" />
    </vehicle>
    <vehicle id="car1815" type="car" depart="1089.00" departLane="best" departSpeed="max">
        <route edges="bottom2C0 C0C1 C1C2 C2C3 C3B3 B3B4 B4C4" />
    </vehicle>
    <vehicle id="truck121" type="truck_truck" depart="1089.00" departLane="best" departSpeed="max">
        <route edges="left4A4 A4A3 A3A2 A2A1 A1A0 A0bottom0" />
    </vehicle>
    <vehicle id="moto121" type="moto_motorcycle" depart="1089.00" departLane="best" departSpeed="max">
        <route edges="top2C4 C4D4 D4D3 D3D2 D2C2 C2C3" />
    </vehicle>
    <vehicle id="car1816" type="car" depart="1089.60" departLane="best" departSpeed="max">
        <route edges="top4E4 E4D4 D4D3" />
    </vehicle>
    <vehicle id="car1817" type="car" depart="1090.20" departLane="best" departSpeed="max">
        <route edges="bottom0A0 A0A1 A1A2 A2A3 A3B3 B3C3 C3D3 D3D4 D4C4" />
    </vehicle>
    <vehicle id="car1818" type="car" depart="1090.80" departLane="best" departSpeed="max">
        <route edges="A1A0 A0B0 B0B1 B1B2 B2B3 B3A3 A3A4 A4B4" />
    </vehicle>
    <vehicle id="car1819" type="car" depart="1091.40" departLane="best" departSpeed="max">
        <route edges="bottom4E0 E0D0 D0C0 C0B0 B0B1 B1B2" />
    </vehicle>
    <vehicle id="car1820" type="car" depart="1092.00" departLane="best" departSpeed="max">
        <route edges="left1A1 A1A2 A2A3 A3A4 A4top0" />
    </vehicle>
    <vehicle id="car1821" type="car" depart="1092.60" departLane="best" departSpeed="max">
        <route edges="bottom3D0 D0D1 D1D2 D2D3 D3D4 D4C4 C4B4 B4A4 A4left4" />
    </vehicle>
    <vehicle id="car1822" type="car" depart="1093.20" departLane="best" departSpeed="max">
        <route edges="bottom0A0 A0B0 B0C0 C0D0 D0bottom3" />
    </vehicle>
    <vehicle id="car1823" type="car" depart="1093.80" departLane="best" departSpeed="max">
        <route edges="D4D3 D3D2 D2C2 C2C1" />
    </vehicle>
    <vehicle id="car1824" type="car" depart="1094.40" departLane="best" departSpeed="max">
        <route edges="C1D1 D1D2 D2D3 D3D4 D4E4" />
    </vehicle>
    <vehicle id="car1825" type="car" depart="1095.00" departLane="best" departSpeed="max">
        <route edges="D0D1 D1D2 D2D3 D3C3 C3B3 B3A3 A3left3" />
    </vehicle>
    <vehicle id="bus73" type="bus_bus" depart="1095.00" departLane="best" departSpeed="max">
        <route edges="bottom2C0 C0C1 C1C2 C2C3 C3C4 C4top2" />
    </vehicle>
    <vehicle id="car1826" type="car" depart="1095.60" departLane="best" departSpeed="max">
        <route edges="B2C2 C2C3 C3C4 C4top2" />
    </vehicle>
    <vehicle id="car1827" type="car" depart="1096.20" departLane="best" departSpeed="max">
        <route edges="C2D2 D2D1 D1C1 C1B1 B1A1 A1left1" />
    </vehicle>
    <vehicle id="car1828" type="car" depart="1096.80" departLane="best" departSpeed="max">
        <route edges="C4D4 D4D3 D3C3 C3B3 B3A3 A3A4 A4left4" />
    </vehicle>
    <vehicle id="car1829" type="car" depart="1097.40" departLane="best" departSpeed="max">
        <route edges="E3E4 E4D4 D4C4 C4B4 B4A4" />
    </vehicle>
    <vehicle id="car1830" type="car" depart="1098.00" departLane="best" departSpeed="max">
        <route edges="B3B4 B4C4 C4D4 D4E4 E4right4" />
    </vehicle>
    <vehicle id="truck122" type="truck_truck" depart="1098.00" departLane="best" departSpeed="max">
        <route edges="C1C0 C0B0 B0A0 A0bottom0" />
    </vehicle>
    <vehicle id="moto122" type="moto_motorcycle" depart="1098.00" departLane="best" departSpeed="max">
        <route edges="left1A1 A1B1 B1B2 B2B3 B3A3" />
    </vehicle>
    <vehicle id="car1831" type="car" depart="1098.60" departLane="best" departSpeed="max">
        <route edges="B3B4 B4C4 C4D4 D4E4 E4E3 E3E2 E2E1 E1E0" />
    </vehicle>
    <vehicle id="car1832" type="car" depart="1099.20" departLane="best" departSpeed="max">
        <route edges="top4E4 E4E3 E3E2 E2D2" />
    </vehicle>
    <vehicle id="car1833" type="car" depart="1099.80" departLane="best" departSpeed="max">
        <route edges="bottom2C0 C0C1 C1C2 C2C3 C3C4 C4D4 D4top3" />
    </vehicle>
    <vehicle id="car1834" type="car" depart="1100.40" departLane="best" departSpeed="max">
        <route edges="right2E2 E2D2 D2C2 C2B2 B2B1 B1B0 B0bottom1" />
    </vehicle>
    <vehicle id="car1835" type="car" depart="1101.00" departLane="best" departSpeed="max">
        <route edges="bottom4E0 E0E1 E1E2 E2E3 E3E4 E4D4 D4C4 C4top2" />
    </vehicle>
    <vehicle id="car1836" type="car" depart="1101.60" departLane="best" departSpeed="max">
        <route edges="E1E2 E2E3 E3E4 E4D4 D4C4" />
    </vehicle>
    <vehicle id="car1837" type="car" depart="1102.20" departLane="best" departSpeed="max">
        <route edges="A3B3 B3C3 C3D3 D3D2 D2D1 D1E1 E1E2" />
    </vehicle>
    <vehicle id="car1838" type="car" depart="1102.80" departLane="best" departSpeed="max">
        <route edges="bottom1B0 B0B1 B1C1 C1D1 D1D0" />
    </vehicle>
    <vehicle id="car1839" type="car" depart="1103.40" departLane="best" departSpeed="max">
        <route edges="bottom0A0 A0A1 A1B1 B1B2 B2A2" />
    </vehicle>
    <vehicle id="car1840" type="car" depart="1104.00" departLane="best" departSpeed="max">
        <route edges="top2C4 C4B4 B4A4 A4top0" />
    </vehicle>
    <vehicle id="car1841" type="car" depart="1104.60" departLane="best" departSpeed="max">
        <route edges="A1A2 A2A3" />
    </vehicle>
    <vehicle id="car1842" type="car" depart="1105.20" departLane="best" departSpeed="max">
        <route edges="top0A4 A4B4 B4C4 C4D4 D4E4 E4right4" />
    </vehicle>
    <vehicle id="car1843" type="car" depart="1105.80" departLane="best" departSpeed="max">
        <route edges="C1C0 C0B0 B0B1 B1B2 B2B3 B3B4 B4C4 C4top2" />
    </vehicle>
    <vehicle id="car1844" type="car" depart="1106.40" departLane="best" departSpeed="max">
        <route edges="right2E2 E2D2 D2C2 C2C1 C1B1 B1B2 B2C2" />
    </vehicle>
    <vehicle id="car1845" type="car" depart="1107.00" departLane="best" departSpeed="max">
        <route edges="left3A3 A3B3 B3C3 C3C2 C2C1 C1D1" />
    </vehicle>
    <vehicle id="truck123" type="truck_truck" depart="1107.00" departLane="best" departSpeed="max">
        <route edges="left4A4 A4B4 B4top1" />
    </vehicle>
    <vehicle id="moto123" type="moto_motorcycle" depart="1107.00" departLane="best" departSpeed="max">
        <route edges="left2A2 A2A1 A1A0 A0left0" />
    </vehicle>
    <vehicle id="car1846" type="car" depart="1107.60" departLane="best" departSpeed="max">
        <route edges="right0E0 E0E1 E1E2 E2E3 E3D3" />
    </vehicle>
    <vehicle id="car1847" type="car" depart="1108.20" departLane="best" departSpeed="max">
        <route edges="E0E1 E1D1 D1C1 C1B1 B1B0 B0bottom1" />
    </vehicle>
    <vehicle id="car1848" type="car" depart="1108.80" departLane="best" departSpeed="max">
        <route edges="B4C4 C4D4 D4E4 E4E3 E3E2 E2E1 E1E0" />
    </vehicle>
    <vehicle id="car1849" type="car" depart="1109.40" departLane="best" departSpeed="max">
        <route edges="D3C3 C3C2 C2C1 C1D1 D1D0" />
    </vehicle>
    <vehicle id="car1850" type="car" depart="1110.00" departLane="best" departSpeed="max">
        <route edges="bottom4E0 E0E1 E1E2 E2D2" />
    </vehicle>
    <vehicle id="bus74" type="bus_bus" depart="1110.00" departLane="best" departSpeed="max">
        <route edges="C2B2 B2B3 B3C3 C3D3 D3E3 E3right3" />
    </vehicle>
    <vehicle id="car1851" type="car" depart="1110.60" departLane="best" departSpeed="max">
        <route edges="C2D2 D2D1 D1C1 C1B1 B1B0" />
    </vehicle>
    <vehicle id="car1852" type="car" depart="1111.20" departLane="best" departSpeed="max">
        <route edges="D1C1 C1B1 B1B0 B0A0" />
    </vehicle>
    <vehicle id="car1853" type="car" depart="1111.80" departLane="best" departSpeed="max">
        <route edges="left2A2 A2B2 B2B1 B1B0 B0A0" />
    </vehicle>
    <vehicle id="car1854" type="car" depart="1112.40" departLane="best" departSpeed="max">
        <route edges="bottom0A0 A0A1 A1A2 A2B2 B2C2 C2D2 D2E2 E2right2" />
    </vehicle>
    <vehicle id="car1855" type="car" depart="1113.00" departLane="best" departSpeed="max">
        <route edges="D4D3 D3D2 D2D1 D1E1 E1E0 E0D0 D0D1" />
    </vehicle>
    <vehicle id="car1856" type="car" depart="1113.60" departLane="best" departSpeed="max">
        <route edges="top3D4 D4C4 C4B4 B4top1" />
    </vehicle>
    <vehicle id="car1857" type="car" depart="1114.20" departLane="best" departSpeed="max">
        <route edges="C0D0 D0D1 D1C1 C1B1 B1A1 A1A0 A0bottom0" />
    </vehicle>
    <vehicle id="car1858" type="car" depart="1114.80" departLane="best" departSpeed="max">
        <route edges="right0E0 E0D0 D0D1 D1D2 D2E2" />
    </vehicle>
    <vehicle id="car1859" type="car" depart="1115.40" departLane="best" departSpeed="max">
        <route edges="top2C4 C4D4 D4E4" />
    </vehicle>
    <vehicle id="car1860" type="car" depart="1116.00" departLane="best" departSpeed="max">
        <route edges="B0B1 B1B2 B2A2 A2A3 A3B3" />
    </vehicle>
    <vehicle id="truck124" type="truck_truck" depart="1116.00" departLane="best" departSpeed="max">
        <route edges="A1A0 A0B0 B0B1 B1B2 B2B3 B3B4 B4A4 A4top0" />
    </vehicle>
    <vehicle id="moto124" type="moto_motorcycle" depart="1116.00" departLane="best" departSpeed="max">
        <route edges="C0D0 D0E0 E0E1 E1right1" />
    </vehicle>
    <vehicle id="car1861" type="car" depart="1116.60" departLane="best" departSpeed="max">
        <route edges="B1B2 B2A2 A2A1 A1A0 A0left0" />
    </vehicle>
    <vehicle id="car1862" type="car" depart="1117.20" departLane="best" departSpeed="max">
        <route edges="top0A4 A4B4 B4C4 C4D4" />
    </vehicle>
    <vehicle id="car1863" type="car" depart="1117.80" departLane="best" departSpeed="max">
        <route edges="A1B1 B1B2 B2B3 B3B4 B4top1" />
    </vehicle>
    <vehicle id="car1864" type="car" depart="1118.40" departLane="best" departSpeed="max">
        <route edges="right1E1 E1D1 D1C1 C1B1 B1B0 B0A0 A0A1 A1B1" />
    </vehicle>
    <vehicle id="car1865" type="car" depart="1119.00" departLane="best" departSpeed="max">
        <route edges="C4C3 C3C2 C2B2 B2A2 A2left2" />
    </vehicle>
    <vehicle id="car1866" type="car" depart="1119.60" departLane="best" departSpeed="max">
        <route edges="left2A2 A2B2 B2C2 C2D2 D2E2 E2right2" />
    </vehicle>
    <vehicle id="car1867" type="car" depart="1120.20" departLane="best" departSpeed="max">
        <route edges="D1E1 E1E2 E2E3 E3E4 E4D4 D4C4 C4B4 B4A4 A4top0" />
    </vehicle>
    <vehicle id="car1868" type="car" depart="1120.80" departLane="best" departSpeed="max">
        <route edges="B2C2 C2D2 D2E2 E2E1 E1right1" />
    </vehicle>
    <vehicle id="car1869" type="car" depart="1121.40" departLane="best" departSpeed="max">
        <route edges="A2A1 A1B1 B1C1 C1D1 D1D2 D2E2" />
    </vehicle>
    <vehicle id="car1870" type="car" depart="1122.00" departLane="best" departSpeed="max">
        <route edges="right4E4 E4D4 D4C4 C4C3 C3C2 C2C1 C1B1 B1B2" />
    </vehicle>
    <vehicle id="car1871" type="car" depart="1122.60" departLane="best" departSpeed="max">
        <route edges="bottom1B0 B0B1 B1B2 B2B3 B3B4 B4C4 C4D4 D4E4 E4top4" />
    </vehicle>
    <vehicle id="car1872" type="car" depart="1123.20" departLane="best" departSpeed="max">
        <route edges="bottom3D0 D0C0 C0B0 B0B1" />
    </vehicle>
    <vehicle id="car1873" type="car" depart="1123.80" departLane="best" departSpeed="max">
        <route edges="bottom0A0 A0A1 A1A2 A2A3 A3A4 A4B4 B4C4 C4D4 D4E4 E4right4" />
    </vehicle>
    <vehicle id="car1874" type="car" depart="1124.40" departLane="best" departSpeed="max">
        <route edges="left0A0 A0B0 B0C0 C0C1 C1D1 D1D0" />
    </vehicle>
    <vehicle id="car1875" type="car" depart="1125.00" departLane="best" departSpeed="max">
        <route edges="left1A1 A1B1 B1C1 C1C2 C2C3 C3C4 C4top2" />
    </vehicle>
    <vehicle id="bus75" type="bus_bus" depart="1125.00" departLane="best" departSpeed="max">
        <route edges="left2A2 A2B2 B2C2 C2D2 D2E2 E2E1 E1right1" />
    </vehicle>
    <vehicle id="truck125" type="truck_truck" depart="1125.00" departLane="best" departSpeed="max">
        <route edges="C1B1 B1B2 B2B3 B3B4 B4C4 C4top2" />
    </vehicle>
    <vehicle id="moto125" type="moto_motorcycle" depart="1125.00" departLane="best" departSpeed="max">
        <route edges="bottom0A0 A0A1 A1B1 B1C1 C1C2 C2B2" />
    </vehicle>
    <vehicle id="car1876" type="car" depart="1125.60" departLane="best" departSpeed="max">
        <route edges="bottom2C0 C0C1 C1D1 D1E1" />
    </vehicle>
    <vehicle id="car1877" type="car" depart="1126.20" departLane="best" departSpeed="max">
        <route edges="D1E1 E1E2 E2D2 D2C2 C2B2 B2B3" />
    </vehicle>
    <vehicle id="car1878" type="car" depart="1126.80" departLane="best" departSpeed="max">
        <route edges="bottom3D0 D0E0 E0E1 E1D1" />
    </vehicle>
    <vehicle id="car1879" type="car" depart="1127.40" departLane="best" departSpeed="max">
        <route edges="E4E3 E3D3 D3C3 C3B3 B3B2" />
    </vehicle>
    <vehicle id="car1880" type="car" depart="1128.00" departLane="best" departSpeed="max">
        <route edges="C4B4 B4B3 B3B2 B2B1 B1B0 B0bottom1" />
    </vehicle>
    <vehicle id="car1881" type="car" depart="1128.60" departLane="best" departSpeed="max">
        <route edges="A0A1 A1B1 B1C1 C1D1 D1E1 E1E2" />
    </vehicle>
    <vehicle id="car1882" type="car" depart="1129.20" departLane="best" departSpeed="max">
        <route edges="right4E4 E4D4 D4C4 C4B4 B4B3 B3B2 B2B1" />
    </vehicle>
    <vehicle id="car1883" type="car" depart="1129.80" departLane="best" departSpeed="max">
        <route edges="top2C4 C4D4 D4E4 E4right4" />
    </vehicle>
    <vehicle id="car1884" type="car" depart="1130.40" departLane="best" departSpeed="max">
        <route edges="E3E4 E4D4 D4C4 C4B4 B4B3 B3B2 B2B1 B1B0 B0bottom1" />
    </vehicle>
    <vehicle id="car1885" type="car" depart="1131.00" departLane="best" departSpeed="max">
        <route edges="C2D2 D2D1 D1C1 C1B1 B1A1 A1A0 A0B0" />
    </vehicle>
    <vehicle id="car1886" type="car" depart="1131.60" departLane="best" departSpeed="max">
        <route edges="E0D0 D0C0 C0B0 B0B1 B1B2 B2B3 B3B4 B4top1" />
    </vehicle>
    <vehicle id="car1887" type="car" depart="1132.20" departLane="best" departSpeed="max">
        <route edges="bottom4E0 E0E1 E1E2 E2E3 E3E4 E4D4 D4C4 C4B4 B4top1" />
    </vehicle>
    <vehicle id="car1888" type="car" depart="1132.80" departLane="best" departSpeed="max">
        <route edges="B4B3 B3B2 B2B1 B1C1 C1D1 D1E1 E1E0 E0D0" />
    </vehicle>
    <vehicle id="car1889" type="car" depart="1133.40" departLane="best" departSpeed="max">
        <route edges="E1E0 E0D0 D0C0 C0B0 B0B1 B1B2 B2B3 B3B4 B4A4" />
    </vehicle>
    <vehicle id="car1890" type="car" depart="1134.00" departLane="best" departSpeed="max">
        <route edges="C4C3 C3C2 C2C1 C1C0 C0B0" />
    </vehicle>
    <vehicle id="truck126" type="truck_truck" depart="1134.00" departLane="best" departSpeed="max">
        <route edges="E3E2 E2D2 D2C2 C2B2 B2B3 B3B4 B4top1" />
    </vehicle>
    <vehicle id="moto126" type="moto_motorcycle" depart="1134.00" departLane="best" departSpeed="max">
        <route edges="right3E3 E3D3 D3D2 D2D1" />
    </vehicle>
    <vehicle id="car1891" type="car" depart="1134.60" departLane="best" departSpeed="max">
        <route edges="C3C2 C2C1 C1C0 C0D0 D0E0 E0bottom4" />
    </vehicle>
    <vehicle id="car1892" type="car" depart="1135.20" departLane="best" departSpeed="max">
        <route edges="top1B4 B4B3 B3B2 B2B1 B1C1 C1D1 D1E1 E1E0" />
    </vehicle>
    <vehicle id="car1893" type="car" depart="1135.80" departLane="best" departSpeed="max">
        <route edges="left3A3 A3B3 B3B2 B2B1 B1B0 B0bottom1" />
    </vehicle>
    <vehicle id="car1894" type="car" depart="1136.40" departLane="best" departSpeed="max">
        <route edges="left1A1 A1B1 B1C1 C1D1 D1D0 D0bottom3" />
    </vehicle>
    <vehicle id="car1895" type="car" depart="1137.00" departLane="best" departSpeed="max">
        <route edges="C4D4 D4D3 D3D2 D2D1 D1C1" />
    </vehicle>
    <vehicle id="car1896" type="car" depart="1137.60" departLane="best" departSpeed="max">
        <route edges="C0D0 D0D1 D1C1 C1B1 B1A1 A1A0 A0bottom0" />
    </vehicle>
    <vehicle id="car1897" type="car" depart="1138.20" departLane="best" departSpeed="max">
        <route edges="C0D0 D0D1 D1C1 C1B1 B1A1 A1left1" />
    </vehicle>
    <vehicle id="car1898" type="car" depart="1138.80" departLane="best" departSpeed="max">
        <route edges="right0E0 E0D0 D0C0 C0B0 B0A0 A0A1 A1A2 A2A3 A3A4 A4left4" />
    </vehicle>
    <vehicle id="car1899" type="car" depart="1139.40" departLane="best" departSpeed="max">
        <route edges="D3D2 D2D1 D1C1 C1B1 B1A1" />
    </vehicle>
    <vehicle id="car1900" type="car" depart="1140.00" departLane="best" departSpeed="max">
        <route edges="right2E2 E2E3 E3E4 E4top4" />
    </vehicle>
    <vehicle id="bus76" type="bus_bus" depart="1140.00" departLane="best" departSpeed="max">
        <route edges="B1C1 C1D1 D1E1 E1E2 E2right2" />
    </vehicle>
    <vehicle id="car1901" type="car" depart="1140.60" departLane="best" departSpeed="max">
        <route edges="bottom0A0 A0B0 B0C0 C0D0 D0E0 E0right0" />
    </vehicle>
    <vehicle id="car1902" type="car" depart="1141.20" departLane="best" departSpeed="max">
        <route edges="D2E2 E2E1 E1right1" />
    </vehicle>
    <vehicle id="car1903" type="car" depart="1141.80" departLane="best" departSpeed="max">
        <route edges="top3D4 D4D3 D3D2 D2D1 D1D0 D0C0 C0B0 B0A0 A0left0" />
    </vehicle>
    <vehicle id="car1904" type="car" depart="1142.40" departLane="best" departSpeed="max">
        <route edges="right1E1 E1D1 D1C1 C1B1 B1A1 A1A0" />
    </vehicle>
    <vehicle id="car1905" type="car" depart="1143.00" departLane="best" departSpeed="max">
        <route edges="bottom0A0 A0A1 A1A2 A2A3 A3left3" />
    </vehicle>
    <vehicle id="truck127" type="truck_truck" depart="1143.00" departLane="best" departSpeed="max">
        <route edges="D2E2 E2E1 E1E0 E0D0 D0C0 C0B0 B0A0 A0left0" />
    </vehicle>
    <vehicle id="moto127" type="moto_motorcycle" depart="1143.00" departLane="best" departSpeed="max">
        <route edges="B4C4 C4C3 C3C2 C2C1 C1C0 C0bottom2" />
    </vehicle>
    <vehicle id="car1906" type="car" depart="1143.60" departLane="best" departSpeed="max">
        <route edges="right4E4 E4E3 E3E2 E2E1 E1right1" />
    </vehicle>
    <vehicle id="car1907" type="car" depart="1144.20" departLane="best" departSpeed="max">
        <route edges="right3E3 E3D3 D3C3 C3B3 B3B2 B2A2 A2A3" />
    </vehicle>
    <vehicle id="car1908" type="car" depart="1144.80" departLane="best" departSpeed="max">
        <route edges="right1E1 E1D1 D1C1 C1B1 B1A1 A1A2 A2A3 A3A4 A4top0" />
    </vehicle>
    <vehicle id="car1909" type="car" depart="1145.40" departLane="best" departSpeed="max">
        <route edges="right1E1 E1D1 D1C1 C1C0 C0bottom2" />
    </vehicle>
    <vehicle id="car1910" type="car" depart="1146.00" departLane="best" departSpeed="max">
        <route edges="right0E0 E0D0 D0C0 C0B0 B0A0 A0bottom0" />
    </vehicle>
    <vehicle id="car1911" type="car" depart="1146.60" departLane="best" departSpeed="max">
        <route edges="bottom0A0 A0B0 B0C0 C0D0 D0E0 E0bottom4" />
    </vehicle>
    <vehicle id="car1912" type="car" depart="1147.20" departLane="best" departSpeed="max">
        <route edges="bottom2C0 C0C1 C1C2 C2C3 C3C4 C4D4 D4E4 E4top4" />
    </vehicle>
    <vehicle id="car1913" type="car" depart="1147.80" departLane="best" departSpeed="max">
        <route edges="bottom1B0 B0B1 B1B2 B2B3 B3C3 C3D3 D3D4" />
    </vehicle>
    <vehicle id="car1914" type="car" depart="1148.40" departLane="best" departSpeed="max">
        <route edges="D2C2 C2C1 C1B1 B1B2" />
    </vehicle>
    <vehicle id="car1915" type="car" depart="1149.00" departLane="best" departSpeed="max">
        <route edges="top2C4 C4C3 C3C2" />
    </vehicle>
    <vehicle id="car1916" type="car" depart="1149.60" departLane="best" departSpeed="max">
        <route edges="C1C0 C0D0 D0E0 E0E1 E1E2 E2right2" />
    </vehicle>
    <vehicle id="car1917" type="car" depart="1150.20" departLane="best" departSpeed="max">
        <route edges="B2A2 A2A1 A1B1 B1C1 C1D1 D1D0" />
    </vehicle>
    <vehicle id="car1918" type="car" depart="1150.80" departLane="best" departSpeed="max">
        <route edges="D2D3 D3C3 C3B3 B3B2 B2A2 A2A3 A3B3" />
    </vehicle>
    <vehicle id="car1919" type="car" depart="1151.40" departLane="best" departSpeed="max">
        <route edges="D0C0 C0B0 B0A0 A0A1 A1A2 A2A3" />
    </vehicle>
    <vehicle id="car1920" type="car" depart="1152.00" departLane="best" departSpeed="max">
        <route edges="right2E2 E2D2 D2C2 C2B2 B2A2 A2A1 A1A0 A0B0" />
    </vehicle>
    <vehicle id="truck128" type="truck_truck" depart="1152.00" departLane="best" departSpeed="max">
        <route edges="bottom3D0 D0D1" />
    </vehicle>
    <vehicle id="moto128" type="moto_motorcycle" depart="1152.00" departLane="best" departSpeed="max">
        <route edges="right4E4 E4D4 D4C4 C4C3 C3C2 C2B2 B2B3" />
    </vehicle>
    <vehicle id="car1921" type="car" depart="1152.60" departLane="best" departSpeed="max">
        <route edges="A2B2 B2C2 C2D2 D2E2 E2E1 E1E0 E0right0" />
    </vehicle>
    <vehicle id="car1922" type="car" depart="1153.20" departLane="best" departSpeed="max">
        <route edges="bottom1B0 B0C0 C0D0 D0bottom3" />
    </vehicle>
    <vehicle id="car1923" type="car" depart="1153.80" departLane="best" departSpeed="max">
        <route edges="D4E4 E4E3 E3E2 E2E1 E1D1 D1C1 C1B1 B1A1 A1left1" />
    </vehicle>
    <vehicle id="car1924" type="car" depart="1154.40" departLane="best" departSpeed="max">
        <route edges="B4A4 A4A3 A3A2 A2A1 A1left1" />
    </vehicle>
    <vehicle id="car1925" type="car" depart="1155.00" departLane="best" departSpeed="max">
        <route edges="left1A1 A1B1 B1C1 C1D1 D1E1 E1E2 E2E3 E3right3" />
    </vehicle>
    <vehicle id="bus77" type="bus_bus" depart="1155.00" departLane="best" departSpeed="max">
        <route edges="left4A4 A4B4 B4C4 C4D4 D4D3 D3E3 E3E4" />
    </vehicle>
    <vehicle id="car1926" type="car" depart="1155.60" departLane="best" departSpeed="max">
        <route edges="top4E4 E4E3 E3E2 E2E1 E1D1 D1C1" />
    </vehicle>
    <vehicle id="car1927" type="car" depart="1156.20" departLane="best" departSpeed="max">
        <route edges="A3B3 B3C3 C3D3 D3D2 D2C2" />
    </vehicle>
    <vehicle id="car1928" type="car" depart="1156.80" departLane="best" departSpeed="max">
        <route edges="left4A4 A4B4 B4C4 C4D4 D4E4 E4E3 E3E2 E2E1 E1E0 E0right0" />
    </vehicle>
    <vehicle id="car1929" type="car" depart="1157.40" departLane="best" departSpeed="max">
        <route edges="B2B3 B3B4 B4A4 A4left4" />
    </vehicle>
    <vehicle id="car1930" type="car" depart="1158.00" departLane="best" departSpeed="max">
        <route edges="top4E4 E4E3 E3E2 E2E1 E1E0 E0right0" />
    </vehicle>
    <vehicle id="car1931" type="car" depart="1158.60" departLane="best" departSpeed="max">
        <route edges="right1E1 E1D1" />
    </vehicle>
    <vehicle id="car1932" type="car" depart="1159.20" departLane="best" departSpeed="max">
        <route edges="E4D4 D4C4 C4B4 B4A4 A4A3 A3left3" />
    </vehicle>
    <vehicle id="car1933" type="car" depart="1159.80" departLane="best" departSpeed="max">
        <route edges="B3A3 A3A4 A4B4 B4C4 C4D4 D4E4 E4E3 E3E2" />
    </vehicle>
    <vehicle id="car1934" type="car" depart="1160.40" departLane="best" departSpeed="max">
        <route edges="bottom1B0 B0C0 C0D0" />
    </vehicle>
    <vehicle id="car1935" type="car" depart="1161.00" departLane="best" departSpeed="max">
        <route edges="D1D0 D0C0 C0C1 C1C2 C2C3 C3C4 C4D4 D4D3" />
    </vehicle>
    <vehicle id="truck129" type="truck_truck" depart="1161.00" departLane="best" departSpeed="max">
        <route edges="B4A4 A4A3 A3A2 A2A1 A1A0 A0left0" />
    </vehicle>
    <vehicle id="moto129" type="moto_motorcycle" depart="1161.00" departLane="best" departSpeed="max">
        <route edges="top3D4 D4D3 D3C3 C3B3 B3A3 A3left3" />
    </vehicle>
    <vehicle id="car1936" type="car" depart="1161.60" departLane="best" departSpeed="max">
        <route edges="C1B1 B1A1 A1A2 A2A3 A3left3" />
    </vehicle>
    <vehicle id="car1937" type="car" depart="1162.20" departLane="best" departSpeed="max">
        <route edges="D3D4 D4top3" />
    </vehicle>
    <vehicle id="car1938" type="car" depart="1162.80" departLane="best" departSpeed="max">
        <route edges="D0C0 C0C1 C1D1 D1E1 E1right1" />
    </vehicle>
    <vehicle id="car1939" type="car" depart="1163.40" departLane="best" departSpeed="max">
        <route edges="A4B4 B4B3 B3B2 B2A2 A2left2" />
    </vehicle>
    <vehicle id="car1940" type="car" depart="1164.00" departLane="best" departSpeed="max">
        <route edges="D1D0 D0C0 C0B0 B0A0 A0A1 A1A2 A2A3 A3A4 A4top0" />
    </vehicle>
    <vehicle id="car1941" type="car" depart="1164.60" departLane="best" departSpeed="max">
        <route edges="D4E4 E4E3 E3E2 E2E1 E1E0 E0D0 D0C0 C0B0 B0A0 A0A1" />
    </vehicle>
    <vehicle id="car1942" type="car" depart="1165.20" departLane="best" departSpeed="max">
        <route edges="left1A1 A1B1 B1B2 B2B3 B3B4 B4A4" />
    </vehicle>
    <vehicle id="car1943" type="car" depart="1165.80" departLane="best" departSpeed="max">
        <route edges="C0D0 D0D1 D1C1 C1B1 B1A1 A1A0 A0bottom0" />
    </vehicle>
    <vehicle id="car1944" type="car" depart="1166.40" departLane="best" departSpeed="max">
        <route edges="right4E4 E4E3 E3E2 E2E1 E1E0 E0right0" />
    </vehicle>
    <vehicle id="car1945" type="car" depart="1167.00" departLane="best" departSpeed="max">
        <route edges="C3B3 B3B4 B4C4 C4D4 D4top3" />
    </vehicle>
    <vehicle id="car1946" type="car" depart="1167.60" departLane="best" departSpeed="max">
        <route edges="left2A2 A2A3 A3A4 A4B4 B4C4 C4C3" />
    </vehicle>
    <vehicle id="car1947" type="car" depart="1168.20" departLane="best" departSpeed="max">
        <route edges="E1D1 D1C1 C1C2 C2C3 C3C4" />
    </vehicle>
    <vehicle id="car1948" type="car" depart="1168.80" departLane="best" departSpeed="max">
        <route edges="bottom1B0 B0B1 B1B2 B2B3 B3B4 B4C4 C4top2" />
    </vehicle>
    <vehicle id="car1949" type="car" depart="1169.40" departLane="best" departSpeed="max">
        <route edges="left1A1 A1B1 B1B2" />
    </vehicle>
    <vehicle id="car1950" type="car" depart="1170.00" departLane="best" departSpeed="max">
        <route edges="bottom2C0 C0C1 C1B1 B1A1 A1A0" />
    </vehicle>
    <vehicle id="bus78" type="bus_bus" depart="1170.00" departLane="best" departSpeed="max">
        <route edges="top1B4 B4A4 A4left4" />
    </vehicle>
    <vehicle id="truck130" type="truck_truck" depart="1170.00" departLane="best" departSpeed="max">
        <route edges="right1E1 E1D1 D1D2 D2D3 D3D4 D4top3" />
    </vehicle>
    <vehicle id="moto130" type="moto_motorcycle" depart="1170.00" departLane="best" departSpeed="max">
        <route edges="E1E2 E2E3 E3D3 D3C3 C3B3 B3A3 A3left3" />
    </vehicle>
    <vehicle id="car1951" type="car" depart="1170.60" departLane="best" departSpeed="max">
        <route edges="right4E4 E4D4 D4C4 C4B4 B4A4 A4A3 A3A2 A2left2" />
    </vehicle>
    <vehicle id="car1952" type="car" depart="1171.20" departLane="best" departSpeed="max">
        <route edges="top0A4 A4A3" />
    </vehicle>
    <vehicle id="car1953" type="car" depart="1171.80" departLane="best" departSpeed="max">
        <route edges="bottom1B0 B0B1 B1A1 A1left1" />
    </vehicle>
    <vehicle id="car1954" type="car" depart="1172.40" departLane="best" departSpeed="max">
        <route edges="bottom4E0 E0E1 E1right1" />
    </vehicle>
    <vehicle id="car1955" type="car" depart="1173.00" departLane="best" departSpeed="max">
        <route edges="left2A2 A2B2 B2C2 C2C3 C3C4" />
    </vehicle>
    <vehicle id="car1956" type="car" depart="1173.60" departLane="best" departSpeed="max">
        <route edges="D4D3 D3D2 D2D1 D1D0 D0bottom3" />
    </vehicle>
    <vehicle id="car1957" type="car" depart="1174.20" departLane="best" departSpeed="max">
        <route edges="A4B4 B4C4 C4D4 D4E4 E4E3 E3right3" />
    </vehicle>
    <vehicle id="car1958" type="car" depart="1174.80" departLane="best" departSpeed="max">
        <route edges="top1B4 B4B3 B3B2 B2A2 A2A1 A1B1" />
    </vehicle>
    <vehicle id="car1959" type="car" depart="1175.40" departLane="best" departSpeed="max">
        <route edges="right2E2 E2D2 D2C2 C2B2 B2A2 A2A1 A1A0 A0left0" />
    </vehicle>
    <vehicle id="car1960" type="car" depart="1176.00" departLane="best" departSpeed="max">
        <route edges="bottom4E0 E0E1 E1E2 E2E3 E3E4 E4D4" />
    </vehicle>
    <vehicle id="car1961" type="car" depart="1176.60" departLane="best" departSpeed="max">
        <route edges="E2E3 E3D3 D3C3 C3B3 B3B4" />
    </vehicle>
    <vehicle id="car1962" type="car" depart="1177.20" departLane="best" departSpeed="max">
        <route edges="left4A4 A4B4 B4C4 C4D4 D4E4 E4E3 E3E2 E2E1 E1right1" />
    </vehicle>
    <vehicle id="car1963" type="car" depart="1177.80" departLane="best" departSpeed="max">
        <route edges="C4C3 C3C2 C2C1 C1C0 C0B0 B0A0 A0left0" />
    </vehicle>
    <vehicle id="car1964" type="car" depart="1178.40" departLane="best" departSpeed="max">
        <route edges="A4B4 B4B3 B3B2 B2B1 B1B0 B0bottom1" />
    </vehicle>
    <vehicle id="car1965" type="car" depart="1179.00" departLane="best" departSpeed="max">
        <route edges="top3D4 D4E4 E4right4" />
    </vehicle>
    <vehicle id="truck131" type="truck_truck" depart="1179.00" departLane="best" departSpeed="max">
        <route edges="left2A2 A2B2 B2C2 C2D2 D2E2 E2E3 E3E4 E4right4" />
    </vehicle>
    <vehicle id="moto131" type="moto_motorcycle" depart="1179.00" departLane="best" departSpeed="max">
        <route edges="D0D1 D1D2 D2D3 D3D4 D4C4 C4B4 B4A4 A4left4" />
    </vehicle>
    <vehicle id="car1966" type="car" depart="1179.60" departLane="best" departSpeed="max">
        <route edges="B1B0 B0C0 C0D0 D0D1 D1D2 D2D3 D3D4 D4top3" />
    </vehicle>
    <vehicle id="car1967" type="car" depart="1180.20" departLane="best" departSpeed="max">
        <route edges="bottom3D0 D0D1 D1D2 D2D3 D3C3 C3B3 B3A3 A3left3" />
    </vehicle>
    <vehicle id="car1968" type="car" depart="1180.80" departLane="best" departSpeed="max">
        <route edges="bottom2C0 C0C1 C1C2 C2C3 C3C4 C4B4 B4A4 A4top0" />
    </vehicle>
    <vehicle id="car1969" type="car" depart="1181.40" departLane="best" departSpeed="max">
        <route edges="left1A1 A1A2 A2A3 A3left3" />
    </vehicle>
    <vehicle id="car1970" type="car" depart="1182.00" departLane="best" departSpeed="max">
        <route edges="right0E0 E0D0 D0C0 C0B0 B0B1 B1B2 B2B3 B3B4 B4top1" />
    </vehicle>
    <vehicle id="car1971" type="car" depart="1182.60" departLane="best" departSpeed="max">
        <route edges="B1B2 B2C2 C2C1 C1D1 D1D2" />
    </vehicle>
    <vehicle id="car1972" type="car" depart="1183.20" departLane="best" departSpeed="max">
        <route edges="D4C4 C4C3 C3C2 C2C1 C1C0 C0bottom2" />
    </vehicle>
    <vehicle id="car1973" type="car" depart="1183.80" departLane="best" departSpeed="max">
        <route edges="left2A2 A2B2 B2C2 C2D2 D2E2 E2right2" />
    </vehicle>
    <vehicle id="car1974" type="car" depart="1184.40" departLane="best" departSpeed="max">
        <route edges="B4C4 C4C3 C3B3 B3A3 A3left3" />
    </vehicle>
    <vehicle id="car1975" type="car" depart="1185.00" departLane="best" departSpeed="max">
        <route edges="E2D2 D2C2 C2B2 B2A2" />
    </vehicle>
    <vehicle id="bus79" type="bus_bus" depart="1185.00" departLane="best" departSpeed="max">
        <route edges="top4E4 E4E3 E3E2 E2E1 E1E0 E0D0 D0bottom3" />
    </vehicle>
    <vehicle id="car1976" type="car" depart="1185.60" departLane="best" departSpeed="max">
        <route edges="B4A4 A4A3 A3B3 B3C3 C3D3 D3E3 E3E4 E4top4" />
    </vehicle>
    <vehicle id="car1977" type="car" depart="1186.20" departLane="best" departSpeed="max">
        <route edges="E4E3 E3D3 D3C3 C3B3 B3B2 B2C2" />
    </vehicle>
    <vehicle id="car1978" type="car" depart="1186.80" departLane="best" departSpeed="max">
        <route edges="D2C2 C2C3 C3C4 C4D4 D4E4 E4top4" />
    </vehicle>
    <vehicle id="car1979" type="car" depart="1187.40" departLane="best" departSpeed="max">
        <route edges="D2D3 D3C3 C3B3 B3B4" />
    </vehicle>
    <vehicle id="car1980" type="car" depart="1188.00" departLane="best" departSpeed="max">
        <route edges="right1E1 E1E0 E0D0 D0C0 C0C1" />
    </vehicle>
    <vehicle id="truck132" type="truck_truck" depart="1188.00" departLane="best" departSpeed="max">
        <route edges="D1E1 E1E2 E2E3 E3E4 E4D4 D4top3" />
    </vehicle>
    <vehicle id="moto132" type="moto_motorcycle" depart="1188.00" departLane="best" departSpeed="max">
        <route edges="left2A2 A2B2 B2C2 C2D2 D2E2 E2E1 E1E0 E0bottom4" />
    </vehicle>
    <vehicle id="car1981" type="car" depart="1188.60" departLane="best" departSpeed="max">
        <route edges="right0E0 E0D0 D0bottom3" />
    </vehicle>
    <vehicle id="car1982" type="car" depart="1189.20" departLane="best" departSpeed="max">
        <route edges="bottom4E0 E0E1 E1E2 E2E3 E3E4 E4D4 D4C4 C4B4 B4A4 A4left4" />
    </vehicle>
    <vehicle id="car1983" type="car" depart="1189.80" departLane="best" departSpeed="max">
        <route edges="right1E1 E1E2 E2E3 E3right3" />
    </vehicle>
    <vehicle id="car1984" type="car" depart="1190.40" departLane="best" departSpeed="max">
        <route edges="C3D3 D3E3 E3E4 E4right4" />
    </vehicle>
    <vehicle id="car1985" type="car" depart="1191.00" departLane="best" departSpeed="max">
        <route edges="bottom0A0 A0A1 A1A2 A2A3 A3A4 A4B4 B4top1" />
    </vehicle>
    <vehicle id="car1986" type="car" depart="1191.60" departLane="best" departSpeed="max">
        <route edges="right0E0 E0E1 E1E2 E2E3 E3E4 E4top4" />
    </vehicle>
    <vehicle id="car1987" type="car" depart="1192.20" departLane="best" departSpeed="max">
        <route edges="left0A0 A0A1 A1A2 A2A3 A3B3 B3C3 C3C2" />
    </vehicle>
    <vehicle id="car1988" type="car" depart="1192.80" departLane="best" departSpeed="max">
        <route edges="top4E4 E4E3 E3E2 E2E1 E1E0 E0D0 D0C0 C0B0 B0bottom1" />
    </vehicle>
    <vehicle id="car1989" type="car" depart="1193.40" departLane="best" departSpeed="max">
        <route edges="D1D2 D2D3 D3D4 D4C4 C4B4 B4A4 A4left4" />
    </vehicle>
    <vehicle id="car1990" type="car" depart="1194.00" departLane="best" departSpeed="max">
        <route edges="right4E4 E4D4 D4C4 C4B4 B4A4 A4A3 A3A2 A2A1 A1A0 A0bottom0" />
    </vehicle>
    <vehicle id="car1991" type="car" depart="1194.60" departLane="best" departSpeed="max">
        <route edges="right3E3 E3D3 D3D4 D4C4" />
    </vehicle>
    <vehicle id="car1992" type="car" depart="1195.20" departLane="best" departSpeed="max">
        <route edges="D0C0 C0C1 C1C2 C2C3 C3C4 C4top2" />
    </vehicle>
    <vehicle id="car1993" type="car" depart="1195.80" departLane="best" departSpeed="max">
        <route edges="bottom4E0 E0E1 E1E2 E2E3 E3right3" />
    </vehicle>
    <vehicle id="car1994" type="car" depart="1196.40" departLane="best" departSpeed="max">
        <route edges="B3C3 C3C2 C2C1 C1C0 C0B0 B0A0 A0bottom0" />
    </vehicle>
    <vehicle id="car1995" type="car" depart="1197.00" departLane="best" departSpeed="max">
        <route edges="D4C4 C4B4 B4A4 A4A3 A3A2 A2left2" />
    </vehicle>
    <vehicle id="truck133" type="truck_truck" depart="1197.00" departLane="best" departSpeed="max">
        <route edges="top1B4 B4B3 B3B2 B2B1 B1B0 B0C0 C0bottom2" />
    </vehicle>
    <vehicle id="moto133" type="moto_motorcycle" depart="1197.00" departLane="best" departSpeed="max">
        <route edges="top0A4 A4A3 A3A2 A2left2" />
    </vehicle>
    <vehicle id="car1996" type="car" depart="1197.60" departLane="best" departSpeed="max">
        <route edges="D4E4 E4E3 E3E2 E2E1 E1E0 E0D0 D0C0" />
    </vehicle>
    <vehicle id="car1997" type="car" depart="1198.20" departLane="best" departSpeed="max">
        <route edges="C2D2 D2E2 E2E1 E1E0" />
    </vehicle>
    <vehicle id="car1998" type="car" depart="1198.80" departLane="best" departSpeed="max">
        <route edges="B1A1 A1A2 A2A3 A3A4 A4B4 B4top1" />
    </vehicle>
    <vehicle id="car1999" type="car" depart="1199.40" departLane="best" departSpeed="max">
        <route edges="top2C4 C4C3 C3C2 C2C1 C1D1 D1E1 E1E0 E0D0" />
    </vehicle>
    <vehicle id="car2000" type="car" depart="1200.00" departLane="best" departSpeed="max">
        <route edges="C0B0 B0B1 B1C1 C1D1 D1E1 E1right1" />
    </vehicle>
    <vehicle id="bus80" type="bus_bus" depart="1200.00" departLane="best" departSpeed="max">
        <route edges="right0E0 E0D0 D0C0 C0C1 C1C2 C2C3 C3B3" />
    </vehicle>
    <vehicle id="car2001" type="car" depart="1200.60" departLane="best" departSpeed="max">
        <route edges="left3A3 A3B3 B3C3 C3C4 C4top2" />
    </vehicle>
    <vehicle id="car2002" type="car" depart="1201.20" departLane="best" departSpeed="max">
        <route edges="top1B4 B4B3 B3B2 B2B1 B1B0 B0C0 C0D0 D0bottom3" />
    </vehicle>
    <vehicle id="car2003" type="car" depart="1201.80" departLane="best" departSpeed="max">
        <route edges="D1D2 D2D3 D3D4 D4top3" />
    </vehicle>
    <vehicle id="car2004" type="car" depart="1202.40" departLane="best" departSpeed="max">
        <route edges="bottom4E0 E0D0 D0C0 C0B0 B0A0 A0A1 A1B1" />
    </vehicle>
    <vehicle id="car2005" type="car" depart="1203.00" departLane="best" departSpeed="max">
        <route edges="A3B3 B3C3 C3D3 D3E3 E3E2 E2E1 E1E0 E0bottom4" />
    </vehicle>
    <vehicle id="car2006" type="car" depart="1203.60" departLane="best" departSpeed="max">
        <route edges="D3D4 D4E4 E4E3 E3E2 E2E1 E1right1" />
    </vehicle>
    <vehicle id="car2007" type="car" depart="1204.20" departLane="best" departSpeed="max">
        <route edges="left2A2 A2B2 B2C2 C2D2 D2D1 D1D0 D0bottom3" />
    </vehicle>
    <vehicle id="car2008" type="car" depart="1204.80" departLane="best" departSpeed="max">
        <route edges="A1A0 A0B0 B0C0 C0D0 D0E0 E0right0" />
    </vehicle>
    <vehicle id="car2009" type="car" depart="1205.40" departLane="best" departSpeed="max">
        <route edges="E0E1 E1D1 D1C1 C1B1 B1B0 B0bottom1" />
    </vehicle>
    <vehicle id="car2010" type="car" depart="1206.00" departLane="best" departSpeed="max">
        <route edges="A2B2 B2B3 B3B4 B4C4 C4C3" />
    </vehicle>
    <vehicle id="truck134" type="truck_truck" depart="1206.00" departLane="best" departSpeed="max">
        <route edges="left1A1 A1B1 B1C1 C1D1 D1E1 E1E2 E2E3 E3E4 E4top4" />
    </vehicle>
    <vehicle id="moto134" type="moto_motorcycle" depart="1206.00" departLane="best" departSpeed="max">
        <route edges="top4E4 E4D4 D4D3 D3E3" />
    </vehicle>
    <vehicle id="car2011" type="car" depart="1206.60" departLane="best" departSpeed="max">
        <route edges="C2C1 C1C0 C0B0 B0A0 A0left0" />
    </vehicle>
    <vehicle id="car2012" type="car" depart="1207.20" departLane="best" departSpeed="max">
        <route edges="right0E0 E0D0 D0C0 C0B0 B0B1 B1B2 B2B3 B3B4 B4C4" />
    </vehicle>
    <vehicle id="car2013" type="car" depart="1207.80" departLane="best" departSpeed="max">
        <route edges="bottom0A0 A0B0 B0C0 C0D0 D0bottom3" />
    </vehicle>
    <vehicle id="car2014" type="car" depart="1208.40" departLane="best" departSpeed="max">
        <route edges="bottom2C0 C0C1 C1C2 C2C3 C3C4 C4B4 B4A4 A4left4" />
    </vehicle>
    <vehicle id="car2015" type="car" depart="1209.00" departLane="best" departSpeed="max">
        <route edges="D1C1 C1B1 B1B2 B2B3 B3B4 B4C4" />
    </vehicle>
    <vehicle id="car2016" type="car" depart="1209.60" departLane="best" departSpeed="max">
        <route edges="bottom4E0 E0D0 D0C0 C0B0 B0A0 A0left0" />
    </vehicle>
    <vehicle id="car2017" type="car" depart="1210.20" departLane="best" departSpeed="max">
        <route edges="E1E2 E2D2 D2C2 C2B2 B2A2 A2A1 A1left1" />
    </vehicle>
    <vehicle id="car2018" type="car" depart="1210.80" departLane="best" departSpeed="max">
        <route edges="bottom2C0 C0D0 D0E0 E0right0" />
    </vehicle>
    <vehicle id="car2019" type="car" depart="1211.40" departLane="best" departSpeed="max">
        <route edges="B2C2 C2C1 C1B1 B1A1 A1A2 A2left2" />
    </vehicle>
    <vehicle id="car2020" type="car" depart="1212.00" departLane="best" departSpeed="max">
        <route edges="bottom4E0 E0D0 D0C0 C0C1 C1D1" />
    </vehicle>
    <vehicle id="car2021" type="car" depart="1212.60" departLane="best" departSpeed="max">
        <route edges="left1A1 A1B1 B1C1 C1D1 D1E1 E1E0 E0D0" />
    </vehicle>
    <vehicle id="car2022" type="car" depart="1213.20" departLane="best" departSpeed="max">
        <route edges="C3C4 C4B4 B4A4 A4A3 A3A2 A2A1 A1A0" />
    </vehicle>
    <vehicle id="car2023" type="car" depart="1213.80" departLane="best" departSpeed="max">
        <route edges="right1E1 E1D1 D1C1 C1B1 B1B2" />
    </vehicle>
    <vehicle id="car2024" type="car" depart="1214.40" departLane="best" departSpeed="max">
        <route edges="top2C4 C4C3 C3C2 C2C1 C1B1 B1A1 A1left1" />
    </vehicle>
    <vehicle id="car2025" type="car" depart="1215.00" departLane="best" departSpeed="max">
        <route edges="left3A3 A3B3 B3C3 C3C2 C2C1 C1C0 C0B0" />
    </vehicle>
    <vehicle id="bus81" type="bus_bus" depart="1215.00" departLane="best" departSpeed="max">
        <route edges="C4B4 B4B3 B3B2 B2B1 B1C1 C1D1" />
    </vehicle>
    <vehicle id="truck135" type="truck_truck" depart="1215.00" departLane="best" departSpeed="max">
        <route edges="bottom1B0 B0B1 B1B2 B2B3 B3B4 B4A4 A4top0" />
    </vehicle>
    <vehicle id="moto135" type="moto_motorcycle" depart="1215.00" departLane="best" departSpeed="max">
        <route edges="C4D4 D4D3 D3D2" />
    </vehicle>
    <vehicle id="car2026" type="car" depart="1215.60" departLane="best" departSpeed="max">
        <route edges="D3D4 D4C4 C4B4 B4B3 B3B2 B2B1 B1B0" />
    </vehicle>
    <vehicle id="car2027" type="car" depart="1216.20" departLane="best" departSpeed="max">
        <route edges="D1D2 D2D3 D3D4 D4E4 E4top4" />
    </vehicle>
    <vehicle id="car2028" type="car" depart="1216.80" departLane="best" departSpeed="max">
        <route edges="left1A1 A1B1 B1C1 C1D1 D1E1 E1E2 E2E3 E3E4 E4top4" />
    </vehicle>
    <vehicle id="car2029" type="car" depart="1217.40" departLane="best" departSpeed="max">
        <route edges="E4E3 E3E2 E2D2 D2C2 C2B2 B2A2 A2left2" />
    </vehicle>
    <vehicle id="car2030" type="car" depart="1218.00" departLane="best" departSpeed="max">
        <route edges="A3A2 A2A1 A1B1 B1C1 C1D1 D1E1 E1right1" />
    </vehicle>
    <vehicle id="car2031" type="car" depart="1218.60" departLane="best" departSpeed="max">
        <route edges="C1C0 C0B0 B0B1 B1B2 B2B3 B3C3" />
    </vehicle>
    <vehicle id="car2032" type="car" depart="1219.20" departLane="best" departSpeed="max">
        <route edges="B2A2 A2A1 A1A0 A0left0" />
    </vehicle>
    <vehicle id="car2033" type="car" depart="1219.80" departLane="best" departSpeed="max">
        <route edges="top3D4 D4D3 D3E3 E3right3" />
    </vehicle>
    <vehicle id="car2034" type="car" depart="1220.40" departLane="best" departSpeed="max">
        <route edges="top0A4 A4A3 A3A2 A2A1 A1B1 B1C1 C1D1 D1E1 E1right1" />
    </vehicle>
    <vehicle id="car2035" type="car" depart="1221.00" departLane="best" departSpeed="max">
        <route edges="A1A0 A0B0 B0C0 C0D0 D0D1 D1D2 D2D3 D3D4 D4C4" />
    </vehicle>
    <vehicle id="car2036" type="car" depart="1221.60" departLane="best" departSpeed="max">
        <route edges="B2A2 A2A1 A1A0 A0B0 B0C0 C0bottom2" />
    </vehicle>
    <vehicle id="car2037" type="car" depart="1222.20" departLane="best" departSpeed="max">
        <route edges="A1B1 B1B2 B2B3 B3A3 A3A4 A4B4" />
    </vehicle>
    <vehicle id="car2038" type="car" depart="1222.80" departLane="best" departSpeed="max">
        <route edges="bottom3D0 D0D1 D1D2 D2D3 D3D4 D4C4 C4B4 B4A4 A4A3" />
    </vehicle>
    <vehicle id="car2039" type="car" depart="1223.40" departLane="best" departSpeed="max">
        <route edges="bottom2C0 C0C1 C1C2 C2C3 C3C4 C4B4 B4A4 A4top0" />
    </vehicle>
    <vehicle id="car2040" type="car" depart="1224.00" departLane="best" departSpeed="max">
        <route edges="bottom1B0 B0B1 B1B2 B2B3 B3B4 B4C4 C4D4 D4top3" />
    </vehicle>
    <vehicle id="truck136" type="truck_truck" depart="1224.00" departLane="best" departSpeed="max">
        <route edges="top3D4 D4D3 D3D2" />
    </vehicle>
    <vehicle id="moto136" type="moto_motorcycle" depart="1224.00" departLane="best" departSpeed="max">
        <route edges="left1A1 A1A2 A2B2 B2C2" />
    </vehicle>
    <vehicle id="car2041" type="car" depart="1224.60" departLane="best" departSpeed="max">
        <route edges="B3B2 B2C2 C2C3 C3C4 C4D4 D4D3" />
    </vehicle>
    <vehicle id="car2042" type="car" depart="1225.20" departLane="best" departSpeed="max">
        <route edges="A1A2 A2B2 B2C2 C2D2 D2D1 D1D0 D0C0" />
    </vehicle>
    <vehicle id="car2043" type="car" depart="1225.80" departLane="best" departSpeed="max">
        <route edges="left2A2 A2A1 A1A0 A0left0" />
    </vehicle>
    <vehicle id="car2044" type="car" depart="1226.40" departLane="best" departSpeed="max">
        <route edges="B4C4 C4C3 C3C2 C2C1 C1C0 C0B0 B0bottom1" />
    </vehicle>
    <vehicle id="car2045" type="car" depart="1227.00" departLane="best" departSpeed="max">
        <route edges="right2E2 E2D2 D2D1 D1D0 D0bottom3" />
    </vehicle>
    <vehicle id="car2046" type="car" depart="1227.60" departLane="best" departSpeed="max">
        <route edges="A3A4 A4B4 B4C4 C4D4 D4D3 D3D2 D2D1" />
    </vehicle>
    <vehicle id="car2047" type="car" depart="1228.20" departLane="best" departSpeed="max">
        <route edges="A0B0 B0B1 B1B2 B2B3 B3A3 A3A4 A4B4 B4B3" />
    </vehicle>
    <vehicle id="car2048" type="car" depart="1228.80" departLane="best" departSpeed="max">
        <route edges="C4D4 D4E4 E4E3 E3E2 E2E1" />
    </vehicle>
    <vehicle id="car2049" type="car" depart="1229.40" departLane="best" departSpeed="max">
        <route edges="left2A2 A2B2 B2C2 C2D2 D2E2 E2right2" />
    </vehicle>
    <vehicle id="car2050" type="car" depart="1230.00" departLane="best" departSpeed="max">
        <route edges="A1A2 A2B2 B2C2 C2D2 D2E2 E2right2" />
    </vehicle>
    <vehicle id="bus82" type="bus_bus" depart="1230.00" departLane="best" departSpeed="max">
        <route edges="D3D2 D2D1 D1D0 D0C0 C0bottom2" />
    </vehicle>
    <vehicle id="car2051" type="car" depart="1230.60" departLane="best" departSpeed="max">
        <route edges="left2A2 A2A3 A3A4 A4left4" />
    </vehicle>
    <vehicle id="car2052" type="car" depart="1231.20" departLane="best" departSpeed="max">
        <route edges="E0E1 E1E2 E2E3 E3E4 E4top4" />
    </vehicle>
    <vehicle id="car2053" type="car" depart="1231.80" departLane="best" departSpeed="max">
        <route edges="top0A4 A4A3 A3B3 B3C3 C3D3" />
    </vehicle>
    <vehicle id="car2054" type="car" depart="1232.40" departLane="best" departSpeed="max">
        <route edges="C0D0 D0D1 D1D2 D2C2 C2C3" />
    </vehicle>
    <vehicle id="car2055" type="car" depart="1233.00" departLane="best" departSpeed="max">
        <route edges="bottom0A0 A0A1 A1A2 A2A3 A3B3 B3C3 C3D3 D3E3 E3right3" />
    </vehicle>
    <vehicle id="truck137" type="truck_truck" depart="1233.00" departLane="best" departSpeed="max">
        <route edges="D2D3 D3C3 C3C2 C2C1 C1C0 C0B0 B0B1" />
    </vehicle>
    <vehicle id="moto137" type="moto_motorcycle" depart="1233.00" departLane="best" departSpeed="max">
        <route edges="D0C0 C0B0 B0A0 A0A1 A1left1" />
    </vehicle>
    <vehicle id="car2056" type="car" depart="1233.60" departLane="best" departSpeed="max">
        <route edges="A1A2 A2A3 A3A4 A4top0" />
    </vehicle>
    <vehicle id="car2057" type="car" depart="1234.20" departLane="best" departSpeed="max">
        <route edges="bottom3D0 D0D1 D1D2 D2C2 C2B2 B2A2" />
    </vehicle>
    <vehicle id="car2058" type="car" depart="1234.80" departLane="best" departSpeed="max">
        <route edges="E1E0 E0D0 D0C0 C0B0 B0B1 B1B2 B2B3 B3A3 A3A2" />
    </vehicle>
    <vehicle id="car2059" type="car" depart="1235.40" departLane="best" departSpeed="max">
        <route edges="left1A1 A1A2 A2A3 A3A4 A4left4" />
    </vehicle>
    <vehicle id="car2060" type="car" depart="1236.00" departLane="best" departSpeed="max">
        <route edges="top4E4 E4E3 E3E2 E2D2 D2C2 C2C3" />
    </vehicle>
    <vehicle id="car2061" type="car" depart="1236.60" departLane="best" departSpeed="max">
        <route edges="right3E3 E3E2 E2E1 E1D1 D1C1" />
    </vehicle>
    <vehicle id="car2062" type="car" depart="1237.20" departLane="best" departSpeed="max">
        <route edges="top0A4 A4B4 B4C4 C4D4 D4E4 E4E3 E3D3" />
    </vehicle>
    <vehicle id="car2063" type="car" depart="1237.80" departLane="best" departSpeed="max">
        <route edges="right3E3 E3D3 D3C3 C3B3 B3A3 A3A2 A2A1 A1A0 A0bottom0" />
    </vehicle>
    <vehicle id="car2064" type="car" depart="1238.40" departLane="best" departSpeed="max">
        <route edges="B3C3 C3D3 D3E3 E3E2" />
    </vehicle>
    <vehicle id="car2065" type="car" depart="1239.00" departLane="best" departSpeed="max">
        <route edges="E0E1 E1E2 E2E3 E3E4 E4right4" />
    </vehicle>
    <vehicle id="car2066" type="car" depart="1239.60" departLane="best" departSpeed="max">
        <route edges="left1A1 A1B1 B1C1 C1C2 C2D2 D2D1 D1C1" />
    </vehicle>
    <vehicle id="car2067" type="car" depart="1240.20" departLane="best" departSpeed="max">
        <route edges="C2C3 C3C4 C4B4 B4A4 A4top0" />
    </vehicle>
    <vehicle id="car2068" type="car" depart="1240.80" departLane="best" departSpeed="max">
        <route edges="B3C3 C3D3 D3E3 E3E4 E4right4" />
    </vehicle>
    <vehicle id="car2069" type="car" depart="1241.40" departLane="best" departSpeed="max">
        <route edges="top1B4 B4B3 B3B2 B2B1 B1C1" />
    </vehicle>
    <vehicle id="car2070" type="car" depart="1242.00" departLane="best" departSpeed="max">
        <route edges="bottom3D0 D0D1 D1D2 D2D3 D3C3 C3B3 B3A3 A3A4 A4B4" />
    </vehicle>
    <vehicle id="truck138" type="truck_truck" depart="1242.00" departLane="best" departSpeed="max">
        <route edges="top4E4 E4D4 D4C4 C4top2" />
    </vehicle>
    <vehicle id="moto138" type="moto_motorcycle" depart="1242.00" departLane="best" departSpeed="max">
        <route edges="C2B2 B2B3 B3C3 C3D3 D3D2 D2E2 E2E3" />
    </vehicle>
    <vehicle id="car2071" type="car" depart="1242.60" departLane="best" departSpeed="max">
        <route edges="D1E1 E1E2 E2E3 E3D3 D3D4 D4E4" />
    </vehicle>
    <vehicle id="car2072" type="car" depart="1243.20" departLane="best" departSpeed="max">
        <route edges="bottom2C0 C0C1 C1C2 C2B2 B2A2 A2left2" />
    </vehicle>
    <vehicle id="car2073" type="car" depart="1243.80" departLane="best" departSpeed="max">
        <route edges="B3B4 B4C4 C4D4 D4E4 E4E3 E3right3" />
    </vehicle>
    <vehicle id="car2074" type="car" depart="1244.40" departLane="best" departSpeed="max">
        <route edges="top2C4 C4C3 C3C2 C2C1 C1B1 B1B0" />
    </vehicle>
    <vehicle id="car2075" type="car" depart="1245.00" departLane="best" departSpeed="max">
        <route edges="bottom4E0 E0E1 E1E2 E2E3 E3E4 E4right4" />
    </vehicle>
    <vehicle id="bus83" type="bus_bus" depart="1245.00" departLane="best" departSpeed="max">
        <route edges="C4D4 D4D3 D3D2 D2C2 C2B2 B2A2 A2left2" />
    </vehicle>
    <vehicle id="car2076" type="car" depart="1245.60" departLane="best" departSpeed="max">
        <route edges="B2B1 B1B0" />
    </vehicle>
    <vehicle id="car2077" type="car" depart="1246.20" departLane="best" departSpeed="max">
        <route edges="top0A4 A4B4 B4C4 C4D4 D4top3" />
    </vehicle>
    <vehicle id="car2078" type="car" depart="1246.80" departLane="best" departSpeed="max">
        <route edges="E2E3 E3E4 E4D4 D4C4 C4B4 B4top1" />
    </vehicle>
    <vehicle id="car2079" type="car" depart="1247.40" departLane="best" departSpeed="max">
        <route edges="top1B4 B4B3 B3C3 C3D3 D3E3 E3right3" />
    </vehicle>
    <vehicle id="car2080" type="car" depart="1248.00" departLane="best" departSpeed="max">
        <route edges="D0C0 C0C1 C1D1 D1E1 E1E0 E0right0" />
    </vehicle>
    <vehicle id="car2081" type="car" depart="1248.60" departLane="best" departSpeed="max">
        <route edges="B1C1 C1C2 C2C3 C3B3 B3A3 A3left3" />
    </vehicle>
    <vehicle id="car2082" type="car" depart="1249.20" departLane="best" departSpeed="max">
        <route edges="right1E1 E1D1 D1D0 D0bottom3" />
    </vehicle>
    <vehicle id="car2083" type="car" depart="1249.80" departLane="best" departSpeed="max">
        <route edges="C2D2 D2D3 D3D4 D4C4 C4B4 B4A4 A4left4" />
    </vehicle>
    <vehicle id="car2084" type="car" depart="1250.40" departLane="best" departSpeed="max">
        <route edges="left3A3 A3B3 B3C3 C3C2 C2C1 C1C0" />
    </vehicle>
    <vehicle id="car2085" type="car" depart="1251.00" departLane="best" departSpeed="max">
        <route edges="left4A4 A4B4 B4B3 B3C3" />
    </vehicle>
    <vehicle id="truck139" type="truck_truck" depart="1251.00" departLane="best" departSpeed="max">
        <route edges="right2E2 E2D2 D2C2 C2B2 B2A2 A2A3 A3A4 A4top0" />
    </vehicle>
    <vehicle id="moto139" type="moto_motorcycle" depart="1251.00" departLane="best" departSpeed="max">
        <route edges="bottom0A0 A0A1 A1A2 A2A3 A3A4 A4left4" />
    </vehicle>
    <vehicle id="car2086" type="car" depart="1251.60" departLane="best" departSpeed="max">
        <route edges="right4E4 E4D4 D4C4 C4C3 C3C2 C2B2" />
    </vehicle>
    <vehicle id="car2087" type="car" depart="1252.20" departLane="best" departSpeed="max">
        <route edges="B3A3 A3left3" />
    </vehicle>
    <vehicle id="car2088" type="car" depart="1252.80" departLane="best" departSpeed="max">
        <route edges="A2A1 A1A0 A0B0 B0C0 C0D0 D0E0 E0bottom4" />
    </vehicle>
    <vehicle id="car2089" type="car" depart="1253.40" departLane="best" departSpeed="max">
        <route edges="top4E4 E4E3 E3E2 E2E1 E1E0 E0bottom4" />
    </vehicle>
    <vehicle id="car2090" type="car" depart="1254.00" departLane="best" departSpeed="max">
        <route edges="A4A3 A3B3 B3C3 C3D3 D3E3 E3right3" />
    </vehicle>
    <vehicle id="car2091" type="car" depart="1254.60" departLane="best" departSpeed="max">
        <route edges="top4E4 E4E3 E3E2 E2right2" />
    </vehicle>
    <vehicle id="car2092" type="car" depart="1255.20" departLane="best" departSpeed="max">
        <route edges="bottom1B0 B0B1 B1B2" />
    </vehicle>
    <vehicle id="car2093" type="car" depart="1255.80" departLane="best" departSpeed="max">
        <route edges="bottom0A0 A0A1 A1A2 A2A3 A3A4 A4top0" />
    </vehicle>
    <vehicle id="car2094" type="car" depart="1256.40" departLane="best" departSpeed="max">
        <route edges="E2D2 D2C2 C2B2 B2A2 A2A1 A1A0 A0left0" />
    </vehicle>
    <vehicle id="car2095" type="car" depart="1257.00" departLane="best" departSpeed="max">
        <route edges="right0E0 E0D0 D0C0 C0B0 B0B1 B1B2 B2B3 B3B4 B4A4" />
    </vehicle>
    <vehicle id="car2096" type="car" depart="1257.60" departLane="best" departSpeed="max">
        <route edges="D2C2 C2C1 C1C0 C0D0 D0bottom3" />
    </vehicle>
    <vehicle id="car2097" type="car" depart="1258.20" departLane="best" departSpeed="max">
        <route edges="bottom2C0 C0C1 C1C2 C2D2 D2E2 E2right2" />
    </vehicle>
    <vehicle id="car2098" type="car" depart="1258.80" departLane="best" departSpeed="max">
        <route edges="right2E2 E2D2 D2D3 D3C3 C3C2" />
    </vehicle>
    <vehicle id="car2099" type="car" depart="1259.40" departLane="best" departSpeed="max">
        <route edges="bottom0A0 A0A1 A1B1 B1C1 C1D1 D1E1 E1right1" />
    </vehicle>
    <vehicle id="car2100" type="car" depart="1260.00" departLane="best" departSpeed="max">
        <route edges="A2B2 B2C2 C2D2 D2E2 E2E3 E3E4 E4top4" />
    </vehicle>
    <vehicle id="bus84" type="bus_bus" depart="1260.00" departLane="best" departSpeed="max">
        <route edges="right2E2 E2D2 D2C2 C2B2 B2B3 B3A3" />
    </vehicle>
    <vehicle id="truck140" type="truck_truck" depart="1260.00" departLane="best" departSpeed="max">
        <route edges="right4E4 E4D4 D4top3" />
    </vehicle>
    <vehicle id="moto140" type="moto_motorcycle" depart="1260.00" departLane="best" departSpeed="max">
        <route edges="E3E4 E4D4 D4C4 C4B4 B4A4 A4left4" />
    </vehicle>
    <vehicle id="car2101" type="car" depart="1260.60" departLane="best" departSpeed="max">
        <route edges="bottom2C0 C0C1 C1C2 C2C3 C3C4 C4B4 B4top1" />
    </vehicle>
    <vehicle id="car2102" type="car" depart="1261.20" departLane="best" departSpeed="max">
        <route edges="right0E0 E0D0 D0C0 C0C1 C1C2 C2C3 C3C4 C4top2" />
    </vehicle>
    <vehicle id="car2103" type="car" depart="1261.80" departLane="best" departSpeed="max">
        <route edges="A3A2 A2A1 A1A0 A0B0 B0bottom1" />
    </vehicle>
    <vehicle id="car2104" type="car" depart="1262.40" departLane="best" departSpeed="max">
        <route edges="E1E2 E2D2 D2C2 C2B2 B2B1 B1B0 B0bottom1" />
    </vehicle>
    <vehicle id="car2105" type="car" depart="1263.00" departLane="best" departSpeed="max">
        <route edges="right3E3 E3D3 D3C3 C3C2 C2C1 C1C0 C0bottom2" />
    </vehicle>
    <vehicle id="car2106" type="car" depart="1263.60" departLane="best" departSpeed="max">
        <route edges="E3E2 E2E1 E1E0 E0D0 D0bottom3" />
    </vehicle>
    <vehicle id="car2107" type="car" depart="1264.20" departLane="best" departSpeed="max">
        <route edges="A3A4 A4B4 B4C4 C4C3 C3C2" />
    </vehicle>
    <vehicle id="car2108" type="car" depart="1264.80" departLane="best" departSpeed="max">
        <route edges="B3B2 B2B1 B1C1 C1D1 D1E1 E1right1" />
    </vehicle>
    <vehicle id="car2109" type="car" depart="1265.40" departLane="best" departSpeed="max">
        <route edges="bottom0A0 A0A1 A1A2 A2A3 A3A4 A4B4 B4C4 C4D4 D4top3" />
    </vehicle>
    <vehicle id="car2110" type="car" depart="1266.00" departLane="best" departSpeed="max">
        <route edges="B2A2 A2A1 A1A0 A0B0 B0C0 C0D0 D0E0 E0right0" />
    </vehicle>
    <vehicle id="car2111" type="car" depart="1266.60" departLane="best" departSpeed="max">
        <route edges="top2C4 C4D4 D4D3" />
    </vehicle>
    <vehicle id="car2112" type="car" depart="1267.20" departLane="best" departSpeed="max">
        <route edges="B3A3 A3A4 A4B4 B4top1" />
    </vehicle>
    <vehicle id="car2113" type="car" depart="1267.80" departLane="best" departSpeed="max">
        <route edges="bottom0A0 A0A1 A1A2 A2A3 A3left3" />
    </vehicle>
    <vehicle id="car2114" type="car" depart="1268.40" departLane="best" departSpeed="max">
        <route edges="left0A0 A0B0 B0C0 C0D0 D0D1 D1D2 D2D3 D3D4 D4top3" />
    </vehicle>
    <vehicle id="car2115" type="car" depart="1269.00" departLane="best" departSpeed="max">
        <route edges="C1C2 C2D2 D2D1 D1D0 D0C0 C0bottom2" />
    </vehicle>
    <vehicle id="truck141" type="truck_truck" depart="1269.00" departLane="best" departSpeed="max">
        <route edges="top0A4 A4A3 A3A2 A2A1 A1B1 B1C1 C1D1" />
    </vehicle>
    <vehicle id="moto141" type="moto_motorcycle" depart="1269.00" departLane="best" departSpeed="max">
        <route edges="E3E4 E4D4 D4C4 C4B4 B4A4 A4A3 A3left3" />
    </vehicle>
    <vehicle id="car2116" type="car" depart="1269.60" departLane="best" departSpeed="max">
        <route edges="top1B4 B4B3 B3B2 B2B1 B1B0 B0C0 C0D0 D0E0 E0right0" />
    </vehicle>
    <vehicle id="car2117" type="car" depart="1270.20" departLane="best" departSpeed="max">
        <route edges="left4A4 A4A3 A3A2 A2B2" />
    </vehicle>
    <vehicle id="car2118" type="car" depart="1270.80" departLane="best" departSpeed="max">
        <route edges="B2A2 A2A1 A1A0 A0B0 B0C0 C0bottom2" />
    </vehicle>
    <vehicle id="car2119" type="car" depart="1271.40" departLane="best" departSpeed="max">
        <route edges="bottom2C0 C0C1 C1C2 C2C3 C3C4 C4D4 D4E4 E4right4" />
    </vehicle>
    <vehicle id="car2120" type="car" depart="1272.00" departLane="best" departSpeed="max">
        <route edges="E0E1 E1E2 E2E3 E3E4 E4D4 D4C4 C4B4 B4A4" />
    </vehicle>
    <vehicle id="car2121" type="car" depart="1272.60" departLane="best" departSpeed="max">
        <route edges="right1E1 E1E2 E2E3 E3right3" />
    </vehicle>
    <vehicle id="car2122" type="car" depart="1273.20" departLane="best" departSpeed="max">
        <route edges="bottom4E0 E0E1 E1E2 E2D2 D2D3" />
    </vehicle>
    <vehicle id="car2123" type="car" depart="1273.80" departLane="best" departSpeed="max">
        <route edges="B3C3 C3D3 D3E3 E3E2 E2right2" />
    </vehicle>
    <vehicle id="car2124" type="car" depart="1274.40" departLane="best" departSpeed="max">
        <route edges="C0C1 C1C2 C2C3 C3C4 C4D4 D4top3" />
    </vehicle>
    <vehicle id="car2125" type="car" depart="1275.00" departLane="best" departSpeed="max">
        <route edges="E3D3 D3C3 C3B3 B3B2 B2B1 B1B0 B0bottom1" />
    </vehicle>
    <vehicle id="bus85" type="bus_bus" depart="1275.00" departLane="best" departSpeed="max">
        <route edges="D4D3 D3D2 D2D1 D1D0 D0E0 E0right0" />
    </vehicle>
    <vehicle id="car2126" type="car" depart="1275.60" departLane="best" departSpeed="max">
        <route edges="right1E1 E1D1 D1C1 C1C0 C0bottom2" />
    </vehicle>
    <vehicle id="car2127" type="car" depart="1276.20" departLane="best" departSpeed="max">
        <route edges="left1A1 A1A2 A2A3" />
    </vehicle>
    <vehicle id="car2128" type="car" depart="1276.80" departLane="best" departSpeed="max">
        <route edges="left1A1 A1A2 A2A3 A3A4 A4top0" />
    </vehicle>
    <vehicle id="car2129" type="car" depart="1277.40" departLane="best" departSpeed="max">
        <route edges="bottom0A0 A0A1 A1A2 A2B2 B2C2 C2D2 D2E2 E2E1" />
    </vehicle>
    <vehicle id="car2130" type="car" depart="1278.00" departLane="best" departSpeed="max">
        <route edges="bottom3D0 D0D1 D1C1 C1B1 B1A1 A1A0 A0B0" />
    </vehicle>
    <vehicle id="truck142" type="truck_truck" depart="1278.00" departLane="best" departSpeed="max">
        <route edges="B3B2 B2C2 C2D2 D2E2 E2E3 E3right3" />
    </vehicle>
    <vehicle id="moto142" type="moto_motorcycle" depart="1278.00" departLane="best" departSpeed="max">
        <route edges="B2C2 C2D2 D2E2 E2E1 E1E0 E0right0" />
    </vehicle>
    <vehicle id="car2131" type="car" depart="1278.60" departLane="best" departSpeed="max">
        <route edges="left0A0 A0A1 A1B1 B1C1 C1C0" />
    </vehicle>
    <vehicle id="car2132" type="car" depart="1279.20" departLane="best" departSpeed="max">
        <route edges="E2E1 E1E0 E0D0 D0C0 C0B0 B0A0 A0A1 A1B1" />
    </vehicle>
    <vehicle id="car2133" type="car" depart="1279.80" departLane="best" departSpeed="max">
        <route edges="left0A0 A0A1 A1A2 A2A3 A3A4 A4top0" />
    </vehicle>
    <vehicle id="car2134" type="car" depart="1280.40" departLane="best" departSpeed="max">
        <route edges="bottom4E0 E0E1 E1right1" />
    </vehicle>
    <vehicle id="car2135" type="car" depart="1281.00" departLane="best" departSpeed="max">
        <route edges="left2A2 A2A1 A1A0 A0bottom0" />
    </vehicle>
    <vehicle id="car2136" type="car" depart="1281.60" departLane="best" departSpeed="max">
        <route edges="right4E4 E4E3 E3D3 D3C3" />
    </vehicle>
    <vehicle id="car2137" type="car" depart="1282.20" departLane="best" departSpeed="max">
        <route edges="right4E4 E4D4 D4C4 C4B4 B4B3 B3B2 B2B1 B1B0 B0bottom1" />
    </vehicle>
    <vehicle id="car2138" type="car" depart="1282.80" departLane="best" departSpeed="max">
        <route edges="top2C4 C4C3 C3C2 C2C1 C1C0 C0B0 B0A0 A0left0" />
    </vehicle>
    <vehicle id="car2139" type="car" depart="1283.40" departLane="best" departSpeed="max">
        <route edges="E3D3 D3C3 C3B3 B3A3 A3left3" />
    </vehicle>
    <vehicle id="car2140" type="car" depart="1284.00" departLane="best" departSpeed="max">
        <route edges="left3A3 A3B3 B3C3 C3D3 D3D2 D2D1 D1D0 D0bottom3" />
    </vehicle>
    <vehicle id="car2141" type="car" depart="1284.60" departLane="best" departSpeed="max">
        <route edges="left3A3 A3B3 B3C3 C3D3 D3D2 D2D1 D1D0 D0bottom3" />
    </vehicle>
    <vehicle id="car2142" type="car" depart="1285.20" departLane="best" departSpeed="max">
        <route edges="right2E2 E2D2 D2C2 C2B2 B2A2 A2A3 A3left3" />
    </vehicle>
    <vehicle id="car2143" type="car" depart="1285.80" departLane="best" departSpeed="max">
        <route edges="bottom0A0 A0A1 A1B1 B1C1 C1D1 D1D0 D0C0" />
    </vehicle>
    <vehicle id="car2144" type="car" depart="1286.40" departLane="best" departSpeed="max">
        <route edges="top2C4 C4C3 C3C2 C2C1 C1B1 B1A1 A1left1" />
    </vehicle>
    <vehicle id="car2145" type="car" depart="1287.00" departLane="best" departSpeed="max">
        <route edges="D1D0 D0C0 C0B0 B0B1 B1B2 B2B3 B3B4" />
    </vehicle>
    <vehicle id="truck143" type="truck_truck" depart="1287.00" departLane="best" departSpeed="max">
        <route edges="D1D2 D2D3 D3E3 E3right3" />
    </vehicle>
    <vehicle id="moto143" type="moto_motorcycle" depart="1287.00" departLane="best" departSpeed="max">
        <route edges="top2C4 C4C3 C3D3 D3E3 E3right3" />
    </vehicle>
    <vehicle id="car2146" type="car" depart="1287.60" departLane="best" departSpeed="max">
        <route edges="E0E1 E1D1 D1C1 C1B1 B1A1 A1A0" />
    </vehicle>
    <vehicle id="car2147" type="car" depart="1288.20" departLane="best" departSpeed="max">
        <route edges="E3E2 E2D2 D2C2 C2C3 C3C4 C4top2" />
    </vehicle>
    <vehicle id="car2148" type="car" depart="1288.80" departLane="best" departSpeed="max">
        <route edges="D1C1 C1B1 B1A1 A1A2 A2left2" />
    </vehicle>
    <vehicle id="car2149" type="car" depart="1289.40" departLane="best" departSpeed="max">
        <route edges="left4A4 A4A3 A3A2 A2A1 A1A0 A0B0 B0B1" />
    </vehicle>
    <vehicle id="car2150" type="car" depart="1290.00" departLane="best" departSpeed="max">
        <route edges="bottom2C0 C0C1 C1C2 C2C3 C3C4" />
    </vehicle>
    <vehicle id="bus86" type="bus_bus" depart="1290.00" departLane="best" departSpeed="max">
        <route edges="left4A4 A4B4 B4C4 C4C3 C3C2 C2C1 C1C0 C0bottom2" />
    </vehicle>
    <vehicle id="car2151" type="car" depart="1290.60" departLane="best" departSpeed="max">
        <route edges="left4A4 A4B4 B4C4 C4D4 D4D3 D3D2 D2D1 D1D0 D0bottom3" />
    </vehicle>
    <vehicle id="car2152" type="car" depart="1291.20" departLane="best" departSpeed="max">
        <route edges="B1C1 C1D1 D1D2 D2D3 D3D4 D4top3" />
    </vehicle>
    <vehicle id="car2153" type="car" depart="1291.80" departLane="best" departSpeed="max">
        <route edges="left1A1 A1B1 B1C1 C1D1 D1E1 E1E2 E2E3 E3E4 E4top4" />
    </vehicle>
    <vehicle id="car2154" type="car" depart="1292.40" departLane="best" departSpeed="max">
        <route edges="bottom1B0 B0B1 B1B2 B2B3 B3C3 C3D3 D3E3" />
    </vehicle>
    <vehicle id="car2155" type="car" depart="1293.00" departLane="best" departSpeed="max">
        <route edges="top2C4 C4D4 D4E4 E4top4" />
    </vehicle>
    <vehicle id="car2156" type="car" depart="1293.60" departLane="best" departSpeed="max">
        <route edges="D2C2 C2C3 C3C4" />
    </vehicle>
    <vehicle id="car2157" type="car" depart="1294.20" departLane="best" departSpeed="max">
        <route edges="top4E4 E4E3 E3D3 D3C3 C3B3 B3B2 B2C2" />
    </vehicle>
    <vehicle id="car2158" type="car" depart="1294.80" departLane="best" departSpeed="max">
        <route edges="B2C2 C2C3 C3C4 C4top2" />
    </vehicle>
    <vehicle id="car2159" type="car" depart="1295.40" departLane="best" departSpeed="max">
        <route edges="bottom1B0 B0B1 B1B2 B2B3 B3A3 A3left3" />
    </vehicle>
    <vehicle id="car2160" type="car" depart="1296.00" departLane="best" departSpeed="max">
        <route edges="left0A0 A0B0 B0C0 C0D0 D0D1 D1D2 D2D3 D3D4 D4top3" />
    </vehicle>
    <vehicle id="truck144" type="truck_truck" depart="1296.00" departLane="best" departSpeed="max">
        <route edges="bottom3D0 D0D1 D1D2 D2D3 D3D4 D4C4 C4B4 B4top1" />
    </vehicle>
    <vehicle id="moto144" type="moto_motorcycle" depart="1296.00" departLane="best" departSpeed="max">
        <route edges="right4E4 E4D4 D4C4 C4C3 C3C2 C2C1" />
    </vehicle>
    <vehicle id="car2161" type="car" depart="1296.60" departLane="best" departSpeed="max">
        <route edges="top4E4 E4E3 E3E2 E2E1 E1E0 E0D0 D0C0 C0B0 B0A0 A0A1" />
    </vehicle>
    <vehicle id="car2162" type="car" depart="1297.20" departLane="best" departSpeed="max">
        <route edges="A1B1 B1C1 C1C2 C2D2 D2D1 D1C1" />
    </vehicle>
    <vehicle id="car2163" type="car" depart="1297.80" departLane="best" departSpeed="max">
        <route edges="B2B1 B1C1 C1D1 D1E1 E1E2 E2D2" />
    </vehicle>
    <vehicle id="car2164" type="car" depart="1298.40" departLane="best" departSpeed="max">
        <route edges="right2E2 E2E3 E3E4 E4top4" />
    </vehicle>
    <vehicle id="car2165" type="car" depart="1299.00" departLane="best" departSpeed="max">
        <route edges="E2E3 E3D3 D3C3 C3B3 B3B2 B2A2" />
    </vehicle>
    <vehicle id="car2166" type="car" depart="1299.60" departLane="best" departSpeed="max">
        <route edges="bottom4E0 E0D0 D0D1 D1D2" />
    </vehicle>
    <vehicle id="car2167" type="car" depart="1300.20" departLane="best" departSpeed="max">
        <route edges="A1A0 A0B0 B0B1 B1B2 B2B3 B3B4 B4A4 A4A3" />
    </vehicle>
    <vehicle id="car2168" type="car" depart="1300.80" departLane="best" departSpeed="max">
        <route edges="D0D1 D1E1 E1E0 E0right0" />
    </vehicle>
    <vehicle id="car2169" type="car" depart="1301.40" departLane="best" departSpeed="max">
        <route edges="D2D3 D3C3 C3B3 B3A3 A3A2 A2A1 A1A0 A0B0" />
    </vehicle>
    <vehicle id="car2170" type="car" depart="1302.00" departLane="best" departSpeed="max">
        <route edges="left3A3 A3B3 B3B2 B2B1" />
    </vehicle>
    <vehicle id="car2171" type="car" depart="1302.60" departLane="best" departSpeed="max">
        <route edges="right0E0 E0D0 D0bottom3" />
    </vehicle>
    <vehicle id="car2172" type="car" depart="1303.20" departLane="best" departSpeed="max">
        <route edges="D2E2 E2E1 E1D1 D1C1 C1B1 B1B2 B2A2" />
    </vehicle>
    <vehicle id="car2173" type="car" depart="1303.80" departLane="best" departSpeed="max">
        <route edges="left3A3 A3B3 B3C3 C3D3 D3E3 E3right3" />
    </vehicle>
    <vehicle id="car2174" type="car" depart="1304.40" departLane="best" departSpeed="max">
        <route edges="right2E2 E2D2 D2C2" />
    </vehicle>
    <vehicle id="car2175" type="car" depart="1305.00" departLane="best" departSpeed="max">
        <route edges="bottom1B0 B0C0 C0D0 D0D1 D1C1" />
    </vehicle>
    <vehicle id="bus87" type="bus_bus" depart="1305.00" departLane="best" departSpeed="max">
        <route edges="D1E1 E1E0 E0right0" />
    </vehicle>
    <vehicle id="truck145" type="truck_truck" depart="1305.00" departLane="best" departSpeed="max">
        <route edges="bottom2C0 C0C1 C1C2 C2B2 B2B3 B3C3" />
    </vehicle>
    <vehicle id="moto145" type="moto_motorcycle" depart="1305.00" departLane="best" departSpeed="max">
        <route edges="bottom2C0 C0B0 B0A0 A0bottom0" />
    </vehicle>
    <vehicle id="car2176" type="car" depart="1305.60" departLane="best" departSpeed="max">
        <route edges="D3C3 C3C2 C2C1 C1C0 C0D0 D0E0 E0right0" />
    </vehicle>
    <vehicle id="car2177" type="car" depart="1306.20" departLane="best" departSpeed="max">
        <route edges="right4E4 E4D4 D4C4 C4B4 B4B3 B3B2 B2B1 B1B0 B0bottom1" />
    </vehicle>
    <vehicle id="car2178" type="car" depart="1306.80" departLane="best" departSpeed="max">
        <route edges="right0E0 E0D0 D0C0 C0B0 B0B1 B1A1" />
    </vehicle>
    <vehicle id="car2179" type="car" depart="1307.40" departLane="best" departSpeed="max">
        <route edges="bottom3D0 D0D1 D1D2 D2D3 D3C3 C3B3 B3A3 A3A4 A4B4" />
    </vehicle>
    <vehicle id="car2180" type="car" depart="1308.00" departLane="best" departSpeed="max">
        <route edges="left3A3 A3B3 B3C3 C3D3 D3E3 E3E2 E2E1 E1E0 E0right0" />
    </vehicle>
    <vehicle id="car2181" type="car" depart="1308.60" departLane="best" departSpeed="max">
        <route edges="top0A4 A4A3 A3A2 A2B2 B2C2" />
    </vehicle>
    <vehicle id="car2182" type="car" depart="1309.20" departLane="best" departSpeed="max">
        <route edges="top3D4 D4D3 D3D2 D2D1 D1C1 C1B1 B1B0 B0C0" />
    </vehicle>
    <vehicle id="car2183" type="car" depart="1309.80" departLane="best" departSpeed="max">
        <route edges="A2A1 A1B1 B1C1 C1D1 D1E1 E1E2 E2E3 E3E4 E4top4" />
    </vehicle>
    <vehicle id="car2184" type="car" depart="1310.40" departLane="best" departSpeed="max">
        <route edges="left1A1 A1B1 B1C1 C1D1 D1E1 E1right1" />
    </vehicle>
    <vehicle id="car2185" type="car" depart="1311.00" departLane="best" departSpeed="max">
        <route edges="bottom4E0 E0E1 E1E2 E2E3 E3D3 D3C3 C3B3 B3B4 B4C4" />
    </vehicle>
    <vehicle id="car2186" type="car" depart="1311.60" departLane="best" departSpeed="max">
        <route edges="left0A0 A0B0 B0C0 C0D0 D0E0 E0E1 E1E2 E2right2" />
    </vehicle>
    <vehicle id="car2187" type="car" depart="1312.20" departLane="best" departSpeed="max">
        <route edges="right1E1 E1D1 D1D2 D2D3 D3D4 D4E4" />
    </vehicle>
    <vehicle id="car2188" type="car" depart="1312.80" departLane="best" departSpeed="max">
        <route edges="D2C2 C2B2 B2A2 A2A1 A1A0 A0bottom0" />
    </vehicle>
    <vehicle id="car2189" type="car" depart="1313.40" departLane="best" departSpeed="max">
        <route edges="E2E3 E3D3 D3C3 C3C2 C2C1" />
    </vehicle>
    <vehicle id="car2190" type="car" depart="1314.00" departLane="best" departSpeed="max">
        <route edges="C3B3 B3B2 B2B1 B1B0 B0C0 C0bottom2" />
    </vehicle>
    <vehicle id="truck146" type="truck_truck" depart="1314.00" departLane="best" departSpeed="max">
        <route edges="B0B1 B1A1 A1A0 A0left0" />
    </vehicle>
    <vehicle id="moto146" type="moto_motorcycle" depart="1314.00" departLane="best" departSpeed="max">
        <route edges="left3A3 A3B3 B3B2 B2C2 C2C3" />
    </vehicle>
    <vehicle id="car2191" type="car" depart="1314.60" departLane="best" departSpeed="max">
        <route edges="top3D4 D4C4 C4B4 B4A4 A4left4" />
    </vehicle>
    <vehicle id="car2192" type="car" depart="1315.20" departLane="best" departSpeed="max">
        <route edges="D1D2 D2C2 C2B2 B2A2 A2A1" />
    </vehicle>
    <vehicle id="car2193" type="car" depart="1315.80" departLane="best" departSpeed="max">
        <route edges="right2E2 E2E1 E1E0 E0right0" />
    </vehicle>
    <vehicle id="car2194" type="car" depart="1316.40" departLane="best" departSpeed="max">
        <route edges="top1B4 B4B3 B3B2 B2B1 B1B0 B0C0 C0bottom2" />
    </vehicle>
    <vehicle id="car2195" type="car" depart="1317.00" departLane="best" departSpeed="max">
        <route edges="A1B1 B1C1 C1C2" />
    </vehicle>
    <vehicle id="car2196" type="car" depart="1317.60" departLane="best" departSpeed="max">
        <route edges="bottom2C0 C0C1 C1C2 C2C3 C3B3 B3A3 A3left3" />
    </vehicle>
    <vehicle id="car2197" type="car" depart="1318.20" departLane="best" departSpeed="max">
        <route edges="bottom2C0 C0D0 D0E0 E0right0" />
    </vehicle>
    <vehicle id="car2198" type="car" depart="1318.80" departLane="best" departSpeed="max">
        <route edges="B3B2 B2C2 C2D2 D2E2 E2right2" />
    </vehicle>
    <vehicle id="car2199" type="car" depart="1319.40" departLane="best" departSpeed="max">
        <route edges="right3E3 E3E4 E4D4" />
    </vehicle>
    <vehicle id="car2200" type="car" depart="1320.00" departLane="best" departSpeed="max">
        <route edges="right0E0 E0D0 D0C0 C0bottom2" />
    </vehicle>
    <vehicle id="bus88" type="bus_bus" depart="1320.00" departLane="best" departSpeed="max">
        <route edges="C3B3 B3B2 B2B1 B1B0 B0C0 C0bottom2" />
    </vehicle>
    <vehicle id="car2201" type="car" depart="1320.60" departLane="best" departSpeed="max">
        <route edges="left4A4 A4B4 B4B3 B3C3 C3C4" />
    </vehicle>
    <vehicle id="car2202" type="car" depart="1321.20" departLane="best" departSpeed="max">
        <route edges="A0A1 A1A2 A2A3 A3B3 B3C3 C3D3 D3E3 E3right3" />
    </vehicle>
    <vehicle id="car2203" type="car" depart="1321.80" departLane="best" departSpeed="max">
        <route edges="left3A3 A3B3 B3C3 C3D3 D3D2 D2D1 D1D0 D0E0" />
    </vehicle>
    <vehicle id="car2204" type="car" depart="1322.40" departLane="best" departSpeed="max">
        <route edges="A3A2 A2B2 B2B3 B3C3 C3C2" />
    </vehicle>
    <vehicle id="car2205" type="car" depart="1323.00" departLane="best" departSpeed="max">
        <route edges="bottom4E0 E0E1 E1D1 D1C1 C1B1 B1A1" />
    </vehicle>
    <vehicle id="truck147" type="truck_truck" depart="1323.00" departLane="best" departSpeed="max">
        <route edges="B0C0 C0D0 D0E0 E0E1 E1E2 E2E3 E3E4" />
    </vehicle>
    <vehicle id="moto147" type="moto_motorcycle" depart="1323.00" departLane="best" departSpeed="max">
        <route edges="D3D2 D2E2 E2E1" />
    </vehicle>
    <vehicle id="car2206" type="car" depart="1323.60" departLane="best" departSpeed="max">
        <route edges="top1B4 B4B3 B3B2 B2B1 B1B0" />
    </vehicle>
    <vehicle id="car2207" type="car" depart="1324.20" departLane="best" departSpeed="max">
        <route edges="D2D1 D1D0 D0C0 C0bottom2" />
    </vehicle>
    <vehicle id="car2208" type="car" depart="1324.80" departLane="best" departSpeed="max">
        <route edges="B2B1 B1A1 A1A2 A2left2" />
    </vehicle>
    <vehicle id="car2209" type="car" depart="1325.40" departLane="best" departSpeed="max">
        <route edges="D0C0 C0B0 B0A0 A0bottom0" />
    </vehicle>
    <vehicle id="car2210" type="car" depart="1326.00" departLane="best" departSpeed="max">
        <route edges="left1A1 A1B1 B1C1 C1C2 C2C3 C3B3" />
    </vehicle>
    <vehicle id="car2211" type="car" depart="1326.60" departLane="best" departSpeed="max">
        <route edges="D2D1 D1C1 C1B1 B1A1 A1A2 A2left2" />
    </vehicle>
    <vehicle id="car2212" type="car" depart="1327.20" departLane="best" departSpeed="max">
        <route edges="left4A4 A4B4 B4B3 B3B2 B2B1 B1B0 B0C0" />
    </vehicle>
    <vehicle id="car2213" type="car" depart="1327.80" departLane="best" departSpeed="max">
        <route edges="C3C4 C4B4 B4A4 A4A3 A3A2 A2A1 A1A0" />
    </vehicle>
    <vehicle id="car2214" type="car" depart="1328.40" departLane="best" departSpeed="max">
        <route edges="E4E3 E3E2 E2D2 D2C2 C2B2 B2A2 A2left2" />
    </vehicle>
    <vehicle id="car2215" type="car" depart="1329.00" departLane="best" departSpeed="max">
        <route edges="bottom0A0 A0A1 A1A2 A2A3 A3B3 B3C3 C3D3 D3D2" />
    </vehicle>
    <vehicle id="car2216" type="car" depart="1329.60" departLane="best" departSpeed="max">
        <route edges="B1C1 C1C0 C0B0 B0A0 A0left0" />
    </vehicle>
    <vehicle id="car2217" type="car" depart="1330.20" departLane="best" departSpeed="max">
        <route edges="E3E2 E2D2 D2C2 C2B2 B2A2 A2A3 A3left3" />
    </vehicle>
    <vehicle id="car2218" type="car" depart="1330.80" departLane="best" departSpeed="max">
        <route edges="left0A0 A0B0 B0C0 C0D0 D0E0" />
    </vehicle>
    <vehicle id="car2219" type="car" depart="1331.40" departLane="best" departSpeed="max">
        <route edges="right4E4 E4D4 D4D3" />
    </vehicle>
    <vehicle id="car2220" type="car" depart="1332.00" departLane="best" departSpeed="max">
        <route edges="right3E3 E3D3 D3D4 D4top3" />
    </vehicle>
    <vehicle id="truck148" type="truck_truck" depart="1332.00" departLane="best" departSpeed="max">
        <route edges="D3D4 D4C4 C4B4 B4A4 A4A3 A3A2 A2A1 A1A0 A0bottom0" />
    </vehicle>
    <vehicle id="moto148" type="moto_motorcycle" depart="1332.00" departLane="best" departSpeed="max">
        <route edges="right1E1 E1E2 E2E3 E3right3" />
    </vehicle>
    <vehicle id="car2221" type="car" depart="1332.60" departLane="best" departSpeed="max">
        <route edges="left3A3 A3B3 B3C3 C3C4 C4B4" />
    </vehicle>
    <vehicle id="car2222" type="car" depart="1333.20" departLane="best" departSpeed="max">
        <route edges="top4E4 E4E3 E3E2 E2E1 E1E0 E0bottom4" />
    </vehicle>
    <vehicle id="car2223" type="car" depart="1333.80" departLane="best" departSpeed="max">
        <route edges="bottom0A0 A0A1 A1A2 A2left2" />
    </vehicle>
    <vehicle id="car2224" type="car" depart="1334.40" departLane="best" departSpeed="max">
        <route edges="bottom0A0 A0B0 B0C0 C0bottom2" />
    </vehicle>
    <vehicle id="car2225" type="car" depart="1335.00" departLane="best" departSpeed="max">
        <route edges="left3A3 A3B3 B3C3 C3D3 D3D4 D4top3" />
    </vehicle>
    <vehicle id="bus89" type="bus_bus" depart="1335.00" departLane="best" departSpeed="max">
        <route edges="E0D0 D0D1 D1D2 D2D3 D3D4 D4E4 E4top4" />
    </vehicle>
    <vehicle id="car2226" type="car" depart="1335.60" departLane="best" departSpeed="max">
        <route edges="bottom0A0 A0A1 A1A2 A2A3 A3A4 A4left4" />
    </vehicle>
    <vehicle id="car2227" type="car" depart="1336.20" departLane="best" departSpeed="max">
        <route edges="C2C3 C3D3 D3D2 D2E2 E2E3" />
    </vehicle>
    <vehicle id="car2228" type="car" depart="1336.80" departLane="best" departSpeed="max">
        <route edges="left1A1 A1B1 B1C1 C1D1 D1E1 E1E2 E2E3 E3right3" />
    </vehicle>
    <vehicle id="car2229" type="car" depart="1337.40" departLane="best" departSpeed="max">
        <route edges="E1E0 E0D0 D0C0 C0C1 C1C2 C2C3 C3C4 C4D4 D4D3" />
    </vehicle>
    <vehicle id="car2230" type="car" depart="1338.00" departLane="best" departSpeed="max">
        <route edges="left2A2 A2B2 B2C2 C2D2 D2E2 E2E1 E1E0 E0right0" />
    </vehicle>
    <vehicle id="car2231" type="car" depart="1338.60" departLane="best" departSpeed="max">
        <route edges="top0A4 A4A3 A3A2 A2A1 A1A0 A0B0 B0C0 C0bottom2" />
    </vehicle>
    <vehicle id="car2232" type="car" depart="1339.20" departLane="best" departSpeed="max">
        <route edges="A2A1 A1B1 B1C1 C1C0" />
    </vehicle>
    <vehicle id="car2233" type="car" depart="1339.80" departLane="best" departSpeed="max">
        <route edges="D3E3 E3E2 E2E1 E1E0 E0D0 D0C0 C0bottom2" />
    </vehicle>
    <vehicle id="car2234" type="car" depart="1340.40" departLane="best" departSpeed="max">
        <route edges="B4C4 C4D4 D4E4 E4E3 E3E2 E2E1 E1E0 E0bottom4" />
    </vehicle>
    <vehicle id="car2235" type="car" depart="1341.00" departLane="best" departSpeed="max">
        <route edges="left0A0 A0A1 A1A2 A2B2" />
    </vehicle>
    <vehicle id="truck149" type="truck_truck" depart="1341.00" departLane="best" departSpeed="max">
        <route edges="left1A1 A1B1 B1C1 C1D1 D1E1 E1E2 E2E3 E3right3" />
    </vehicle>
    <vehicle id="moto149" type="moto_motorcycle" depart="1341.00" departLane="best" departSpeed="max">
        <route edges="bottom1B0 B0B1 B1B2 B2B3 B3B4 B4C4 C4D4 D4top3" />
    </vehicle>
    <vehicle id="car2236" type="car" depart="1341.60" departLane="best" departSpeed="max">
        <route edges="B1B2 B2C2 C2D2 D2E2 E2E1 E1right1" />
    </vehicle>
    <vehicle id="car2237" type="car" depart="1342.20" departLane="best" departSpeed="max">
        <route edges="right2E2 E2D2 D2C2 C2C1 C1B1 B1B2" />
    </vehicle>
    <vehicle id="car2238" type="car" depart="1342.80" departLane="best" departSpeed="max">
        <route edges="left2A2 A2B2 B2C2 C2D2 D2E2 E2E1 E1E0 E0right0" />
    </vehicle>
    <vehicle id="car2239" type="car" depart="1343.40" departLane="best" departSpeed="max">
        <route edges="bottom3D0 D0D1 D1D2 D2D3 D3D4 D4C4 C4B4 B4top1" />
    </vehicle>
    <vehicle id="car2240" type="car" depart="1344.00" departLane="best" departSpeed="max">
        <route edges="E2E3 E3D3 D3D2 D2D1 D1D0 D0bottom3" />
    </vehicle>
    <vehicle id="car2241" type="car" depart="1344.60" departLane="best" departSpeed="max">
        <route edges="bottom3D0 D0D1 D1D2 D2D3 D3D4 D4E4 E4top4" />
    </vehicle>
    <vehicle id="car2242" type="car" depart="1345.20" departLane="best" departSpeed="max">
        <route edges="E1D1 D1C1 C1C2 C2B2 B2B1" />
    </vehicle>
    <vehicle id="car2243" type="car" depart="1345.80" departLane="best" departSpeed="max">
        <route edges="right3E3 E3D3 D3D2 D2D1 D1D0 D0E0" />
    </vehicle>
    <vehicle id="car2244" type="car" depart="1346.40" departLane="best" departSpeed="max">
        <route edges="right2E2 E2D2 D2C2 C2C1 C1C0 C0D0" />
    </vehicle>
    <vehicle id="car2245" type="car" depart="1347.00" departLane="best" departSpeed="max">
        <route edges="right2E2 E2D2 D2C2 C2C3 C3C4 C4D4" />
    </vehicle>
    <vehicle id="car2246" type="car" depart="1347.60" departLane="best" departSpeed="max">
        <route edges="C3B3 B3B2 B2C2 C2D2 D2E2" />
    </vehicle>
    <vehicle id="car2247" type="car" depart="1348.20" departLane="best" departSpeed="max">
        <route edges="B0B1 B1B2 B2B3 B3C3 C3D3 D3E3 E3right3" />
    </vehicle>
    <vehicle id="car2248" type="car" depart="1348.80" departLane="best" departSpeed="max">
        <route edges="bottom4E0 E0D0 D0C0 C0C1 C1D1" />
    </vehicle>
    <vehicle id="car2249" type="car" depart="1349.40" departLane="best" departSpeed="max">
        <route edges="left0A0 A0B0 B0C0 C0bottom2" />
    </vehicle>
    <vehicle id="car2250" type="car" depart="1350.00" departLane="best" departSpeed="max">
        <route edges="bottom3D0 D0D1 D1E1 E1right1" />
    </vehicle>
    <vehicle id="bus90" type="bus_bus" depart="1350.00" departLane="best" departSpeed="max">
        <route edges="C3C2 C2C1 C1C0 C0D0 D0E0" />
    </vehicle>
    <vehicle id="truck150" type="truck_truck" depart="1350.00" departLane="best" departSpeed="max">
        <route edges="D3E3 E3E4 E4right4" />
    </vehicle>
    <vehicle id="moto150" type="moto_motorcycle" depart="1350.00" departLane="best" departSpeed="max">
        <route edges="bottom4E0 E0E1 E1E2 E2E3 E3E4 E4D4 D4C4 C4B4 B4A4 A4left4" />
    </vehicle>
    <vehicle id="car2251" type="car" depart="1350.60" departLane="best" departSpeed="max">
        <route edges="C0B0 B0B1 B1B2 B2B3 B3B4 B4C4 C4D4 D4E4 E4right4" />
    </vehicle>
    <vehicle id="car2252" type="car" depart="1351.20" departLane="best" departSpeed="max">
        <route edges="A4B4 B4B3 B3B2 B2B1 B1A1 A1left1" />
    </vehicle>
    <vehicle id="car2253" type="car" depart="1351.80" departLane="best" departSpeed="max">
        <route edges="right3E3 E3E2 E2E1 E1E0 E0bottom4" />
    </vehicle>
    <vehicle id="car2254" type="car" depart="1352.40" departLane="best" departSpeed="max">
        <route edges="E0E1 E1E2 E2D2 D2C2 C2B2" />
    </vehicle>
    <vehicle id="car2255" type="car" depart="1353.00" departLane="best" departSpeed="max">
        <route edges="top1B4 B4B3 B3B2 B2B1 B1C1 C1D1 D1D2" />
    </vehicle>
    <vehicle id="car2256" type="car" depart="1353.60" departLane="best" departSpeed="max">
        <route edges="A0A1 A1A2 A2left2" />
    </vehicle>
    <vehicle id="car2257" type="car" depart="1354.20" departLane="best" departSpeed="max">
        <route edges="B3B4 B4C4 C4C3 C3D3" />
    </vehicle>
    <vehicle id="car2258" type="car" depart="1354.80" departLane="best" departSpeed="max">
        <route edges="E1E0 E0D0 D0C0" />
    </vehicle>
    <vehicle id="car2259" type="car" depart="1355.40" departLane="best" departSpeed="max">
        <route edges="C1C0 C0D0 D0D1 D1D2 D2D3 D3D4" />
    </vehicle>
    <vehicle id="car2260" type="car" depart="1356.00" departLane="best" departSpeed="max">
        <route edges="D2C2 C2C3 C3C4 C4top2" />
    </vehicle>
    <vehicle id="car2261" type="car" depart="1356.60" departLane="best" departSpeed="max">
        <route edges="top1B4 B4B3 B3B2 B2B1 B1B0 B0bottom1" />
    </vehicle>
    <vehicle id="car2262" type="car" depart="1357.20" departLane="best" departSpeed="max">
        <route edges="top2C4 C4C3 C3C2 C2C1 C1C0 C0D0" />
    </vehicle>
    <vehicle id="car2263" type="car" depart="1357.80" departLane="best" departSpeed="max">
        <route edges="top4E4 E4E3 E3E2 E2D2 D2C2 C2B2 B2B1" />
    </vehicle>
    <vehicle id="car2264" type="car" depart="1358.40" departLane="best" departSpeed="max">
        <route edges="top4E4 E4D4 D4C4 C4B4 B4top1" />
    </vehicle>
    <vehicle id="car2265" type="car" depart="1359.00" departLane="best" departSpeed="max">
        <route edges="B2B3 B3C3 C3C2 C2C1 C1C0 C0B0 B0bottom1" />
    </vehicle>
    <vehicle id="truck151" type="truck_truck" depart="1359.00" departLane="best" departSpeed="max">
        <route edges="bottom1B0 B0B1 B1C1 C1D1 D1D2 D2C2" />
    </vehicle>
    <vehicle id="moto151" type="moto_motorcycle" depart="1359.00" departLane="best" departSpeed="max">
        <route edges="top0A4 A4B4 B4C4 C4C3" />
    </vehicle>
    <vehicle id="car2266" type="car" depart="1359.60" departLane="best" departSpeed="max">
        <route edges="A3A4 A4B4 B4C4 C4D4 D4E4" />
    </vehicle>
    <vehicle id="car2267" type="car" depart="1360.20" departLane="best" departSpeed="max">
        <route edges="right3E3 E3D3 D3C3 C3B3 B3A3" />
    </vehicle>
    <vehicle id="car2268" type="car" depart="1360.80" departLane="best" departSpeed="max">
        <route edges="top0A4 A4A3 A3A2 A2B2 B2C2 C2D2 D2E2 E2right2" />
    </vehicle>
    <vehicle id="car2269" type="car" depart="1361.40" departLane="best" departSpeed="max">
        <route edges="C3B3 B3B4 B4C4 C4D4 D4E4" />
    </vehicle>
    <vehicle id="car2270" type="car" depart="1362.00" departLane="best" departSpeed="max">
        <route edges="E1E0 E0D0 D0C0 C0C1 C1B1 B1B0" />
    </vehicle>
    <vehicle id="car2271" type="car" depart="1362.60" departLane="best" departSpeed="max">
        <route edges="E0E1 E1E2 E2E3 E3E4 E4D4 D4C4 C4B4 B4A4" />
    </vehicle>
    <vehicle id="car2272" type="car" depart="1363.20" departLane="best" departSpeed="max">
        <route edges="bottom3D0 D0D1 D1D2 D2E2" />
    </vehicle>
    <vehicle id="car2273" type="car" depart="1363.80" departLane="best" departSpeed="max">
        <route edges="bottom1B0 B0B1 B1B2 B2B3 B3A3 A3left3" />
    </vehicle>
    <vehicle id="car2274" type="car" depart="1364.40" departLane="best" departSpeed="max">
        <route edges="E1D1 D1D2 D2D3 D3E3 E3right3" />
    </vehicle>
    <vehicle id="car2275" type="car" depart="1365.00" departLane="best" departSpeed="max">
        <route edges="right4E4 E4D4 D4C4 C4B4 B4A4 A4A3 A3A2 A2left2" />
    </vehicle>
    <vehicle id="bus91" type="bus_bus" depart="1365.00" departLane="best" departSpeed="max">
        <route edges="bottom2C0 C0B0 B0A0 A0left0" />
    </vehicle>
    <vehicle id="car2276" type="car" depart="1365.60" departLane="best" departSpeed="max">
        <route edges="top4E4 E4E3 E3D3 D3C3" />
    </vehicle>
    <vehicle id="car2277" type="car" depart="1366.20" departLane="best" departSpeed="max">
        <route edges="B3A3 A3A2 A2A1 A1A0" />
    </vehicle>
    <vehicle id="car2278" type="car" depart="1366.80" departLane="best" departSpeed="max">
        <route edges="A1A0 A0B0 B0C0 C0D0 D0D1 D1D2 D2D3 D3D4 D4top3" />
    </vehicle>
    <vehicle id="car2279" type="car" depart="1367.40" departLane="best" departSpeed="max">
        <route edges="bottom1B0 B0C0 C0D0" />
    </vehicle>
    <vehicle id="car2280" type="car" depart="1368.00" departLane="best" departSpeed="max">
        <route edges="top4E4 E4E3 E3E2 E2E1 E1D1 D1C1 C1B1 B1A1 A1left1" />
    </vehicle>
    <vehicle id="truck152" type="truck_truck" depart="1368.00" departLane="best" departSpeed="max">
        <route edges="E3D3 D3D2 D2D1 D1D0 D0E0 E0right0" />
    </vehicle>
    <vehicle id="moto152" type="moto_motorcycle" depart="1368.00" departLane="best" departSpeed="max">
        <route edges="right4E4 E4D4 D4C4 C4B4 B4A4 A4A3 A3A2" />
    </vehicle>
    <vehicle id="car2281" type="car" depart="1368.60" departLane="best" departSpeed="max">
        <route edges="left2A2 A2B2 B2B3 B3B4 B4top1" />
    </vehicle>
    <vehicle id="car2282" type="car" depart="1369.20" departLane="best" departSpeed="max">
        <route edges="bottom0A0 A0B0 B0C0 C0D0 D0E0 E0right0" />
    </vehicle>
    <vehicle id="car2283" type="car" depart="1369.80" departLane="best" departSpeed="max">
        <route edges="left0A0 A0A1 A1B1 B1C1 C1C0 C0B0" />
    </vehicle>
    <vehicle id="car2284" type="car" depart="1370.40" departLane="best" departSpeed="max">
        <route edges="C0C1 C1C2 C2D2" />
    </vehicle>
    <vehicle id="car2285" type="car" depart="1371.00" departLane="best" departSpeed="max">
        <route edges="D3E3 E3E2 E2D2 D2C2 C2B2 B2A2 A2A3 A3left3" />
    </vehicle>
    <vehicle id="car2286" type="car" depart="1371.60" departLane="best" departSpeed="max">
        <route edges="left0A0 A0B0 B0C0 C0C1 C1D1 D1D0 D0C0" />
    </vehicle>
    <vehicle id="car2287" type="car" depart="1372.20" departLane="best" departSpeed="max">
        <route edges="right4E4 E4D4 D4C4 C4B4 B4A4 A4left4" />
    </vehicle>
    <vehicle id="car2288" type="car" depart="1372.80" departLane="best" departSpeed="max">
        <route edges="bottom2C0 C0C1 C1C2 C2C3 C3C4 C4B4 B4top1" />
    </vehicle>
    <vehicle id="car2289" type="car" depart="1373.40" departLane="best" departSpeed="max">
        <route edges="bottom3D0 D0D1 D1D2 D2D3 D3C3 C3B3 B3B4" />
    </vehicle>
    <vehicle id="car2290" type="car" depart="1374.00" departLane="best" departSpeed="max">
        <route edges="top4E4 E4D4 D4C4 C4top2" />
    </vehicle>
    <vehicle id="car2291" type="car" depart="1374.60" departLane="best" departSpeed="max">
        <route edges="left4A4 A4A3 A3A2 A2A1" />
    </vehicle>
    <vehicle id="car2292" type="car" depart="1375.20" departLane="best" departSpeed="max">
        <route edges="bottom1B0 B0B1 B1B2 B2B3 B3C3 C3D3 D3D4 D4C4" />
    </vehicle>
    <vehicle id="car2293" type="car" depart="1375.80" departLane="best" departSpeed="max">
        <route edges="B3B2 B2C2 C2D2 D2D3 D3D4 D4top3" />
    </vehicle>
    <vehicle id="car2294" type="car" depart="1376.40" departLane="best" departSpeed="max">
        <route edges="right2E2 E2D2 D2C2 C2C1 C1C0 C0bottom2" />
    </vehicle>
    <vehicle id="car2295" type="car" depart="1377.00" departLane="best" departSpeed="max">
        <route edges="B0B1 B1B2 B2C2 C2D2 D2E2 E2E3 E3D3" />
    </vehicle>
    <vehicle id="truck153" type="truck_truck" depart="1377.00" departLane="best" departSpeed="max">
        <route edges="bottom3D0 D0C0 C0B0 B0A0 A0A1" />
    </vehicle>
    <vehicle id="moto153" type="moto_motorcycle" depart="1377.00" departLane="best" departSpeed="max">
        <route edges="B4B3 B3B2 B2B1 B1C1 C1D1 D1D2" />
    </vehicle>
    <vehicle id="car2296" type="car" depart="1377.60" departLane="best" departSpeed="max">
        <route edges="right0E0 E0E1 E1E2 E2E3 E3E4 E4right4" />
    </vehicle>
    <vehicle id="car2297" type="car" depart="1378.20" departLane="best" departSpeed="max">
        <route edges="B0B1 B1C1 C1D1 D1D2" />
    </vehicle>
    <vehicle id="car2298" type="car" depart="1378.80" departLane="best" departSpeed="max">
        <route edges="right2E2 E2D2 D2C2 C2B2 B2B1 B1A1" />
    </vehicle>
    <vehicle id="car2299" type="car" depart="1379.40" departLane="best" departSpeed="max">
        <route edges="A3A4 A4B4 B4B3 B3B2 B2B1" />
    </vehicle>
    <vehicle id="car2300" type="car" depart="1380.00" departLane="best" departSpeed="max">
        <route edges="right2E2 E2D2 D2C2 C2C1 C1B1" />
    </vehicle>
    <vehicle id="bus92" type="bus_bus" depart="1380.00" departLane="best" departSpeed="max">
        <route edges="C0C1 C1C2 C2D2 D2E2 E2right2" />
    </vehicle>
    <vehicle id="car2301" type="car" depart="1380.60" departLane="best" departSpeed="max">
        <route edges="bottom2C0 C0C1 C1B1" />
    </vehicle>
    <vehicle id="car2302" type="car" depart="1381.20" departLane="best" departSpeed="max">
        <route edges="right0E0 E0D0 D0C0 C0B0 B0B1 B1B2 B2B3 B3B4 B4top1" />
    </vehicle>
    <vehicle id="car2303" type="car" depart="1381.80" departLane="best" departSpeed="max">
        <route edges="top3D4 D4D3 D3D2 D2D1 D1D0 D0E0 E0right0" />
    </vehicle>
    <vehicle id="car2304" type="car" depart="1382.40" departLane="best" departSpeed="max">
        <route edges="D1C1 C1B1 B1A1 A1A0 A0bottom0" />
    </vehicle>
    <vehicle id="car2305" type="car" depart="1383.00" departLane="best" departSpeed="max">
        <route edges="top2C4 C4C3 C3C2 C2C1 C1C0 C0D0 D0E0 E0bottom4" />
    </vehicle>
    <vehicle id="car2306" type="car" depart="1383.60" departLane="best" departSpeed="max">
        <route edges="right0E0 E0D0 D0C0 C0C1 C1C2 C2C3 C3C4 C4top2" />
    </vehicle>
    <vehicle id="car2307" type="car" depart="1384.20" departLane="best" departSpeed="max">
        <route edges="A4A3 A3A2 A2A1 A1B1 B1C1 C1C0" />
    </vehicle>
    <vehicle id="car2308" type="car" depart="1384.80" departLane="best" departSpeed="max">
        <route edges="B4C4 C4C3 C3C2 C2C1 C1C0 C0B0 B0A0 A0left0" />
    </vehicle>
    <vehicle id="car2309" type="car" depart="1385.40" departLane="best" departSpeed="max">
        <route edges="top4E4 E4E3 E3E2 E2E1 E1E0" />
    </vehicle>
    <vehicle id="car2310" type="car" depart="1386.00" departLane="best" departSpeed="max">
        <route edges="left1A1 A1B1 B1B0 B0bottom1" />
    </vehicle>
    <vehicle id="truck154" type="truck_truck" depart="1386.00" departLane="best" departSpeed="max">
        <route edges="C4B4 B4A4 A4A3 A3left3" />
    </vehicle>
    <vehicle id="moto154" type="moto_motorcycle" depart="1386.00" departLane="best" departSpeed="max">
        <route edges="B3A3 A3A2 A2A1 A1A0 A0B0 B0C0 C0D0 D0E0 E0bottom4" />
    </vehicle>
    <vehicle id="car2311" type="car" depart="1386.60" departLane="best" departSpeed="max">
        <route edges="B0B1 B1B2 B2C2 C2D2" />
    </vehicle>
    <vehicle id="car2312" type="car" depart="1387.20" departLane="best" departSpeed="max">
        <route edges="right4E4 E4D4 D4C4 C4B4 B4B3 B3B2 B2B1 B1B0 B0C0" />
    </vehicle>
    <vehicle id="car2313" type="car" depart="1387.80" departLane="best" departSpeed="max">
        <route edges="B2C2 C2C1 C1B1 B1B0 B0C0" />
    </vehicle>
    <vehicle id="car2314" type="car" depart="1388.40" departLane="best" departSpeed="max">
        <route edges="right4E4 E4D4 D4C4 C4B4 B4A4 A4A3 A3A2 A2A1 A1A0 A0bottom0" />
    </vehicle>
    <vehicle id="car2315" type="car" depart="1389.00" departLane="best" departSpeed="max">
        <route edges="B2A2 A2A3 A3left3" />
    </vehicle>
    <vehicle id="car2316" type="car" depart="1389.60" departLane="best" departSpeed="max">
        <route edges="left0A0 A0A1 A1A2 A2left2" />
    </vehicle>
    <vehicle id="car2317" type="car" depart="1390.20" departLane="best" departSpeed="max">
        <route edges="bottom0A0 A0A1 A1B1 B1C1 C1D1 D1E1 E1E0" />
    </vehicle>
    <vehicle id="car2318" type="car" depart="1390.80" departLane="best" departSpeed="max">
        <route edges="C4C3 C3D3 D3D4 D4E4" />
    </vehicle>
    <vehicle id="car2319" type="car" depart="1391.40" departLane="best" departSpeed="max">
        <route edges="bottom1B0 B0C0 C0D0 D0E0 E0right0" />
    </vehicle>
    <vehicle id="car2320" type="car" depart="1392.00" departLane="best" departSpeed="max">
        <route edges="top0A4 A4A3 A3A2 A2B2 B2B1" />
    </vehicle>
    <vehicle id="car2321" type="car" depart="1392.60" departLane="best" departSpeed="max">
        <route edges="B0C0 C0C1 C1C2 C2B2 B2A2 A2left2" />
    </vehicle>
    <vehicle id="car2322" type="car" depart="1393.20" departLane="best" departSpeed="max">
        <route edges="top2C4 C4C3 C3C2 C2B2 B2A2 A2left2" />
    </vehicle>
    <vehicle id="car2323" type="car" depart="1393.80" departLane="best" departSpeed="max">
        <route edges="bottom1B0 B0B1 B1B2 B2B3 B3B4 B4C4 C4D4 D4E4 E4top4" />
    </vehicle>
    <vehicle id="car2324" type="car" depart="1394.40" departLane="best" departSpeed="max">
        <route edges="right1E1 E1D1 D1C1 C1B1 B1A1 A1A2 A2A3 A3A4 A4left4" />
    </vehicle>
    <vehicle id="car2325" type="car" depart="1395.00" departLane="best" departSpeed="max">
        <route edges="E4E3 E3E2 E2E1 E1D1 D1D2" />
    </vehicle>
    <vehicle id="bus93" type="bus_bus" depart="1395.00" departLane="best" departSpeed="max">
        <route edges="right2E2 E2D2 D2C2 C2B2 B2A2 A2A3 A3A4 A4left4" />
    </vehicle>
    <vehicle id="truck155" type="truck_truck" depart="1395.00" departLane="best" departSpeed="max">
        <route edges="left2A2 A2B2 B2C2 C2C1 C1C0 C0bottom2" />
    </vehicle>
    <vehicle id="moto155" type="moto_motorcycle" depart="1395.00" departLane="best" departSpeed="max">
        <route edges="left0A0 A0A1 A1B1 B1C1 C1C0" />
    </vehicle>
    <vehicle id="car2326" type="car" depart="1395.60" departLane="best" departSpeed="max">
        <route edges="D3D4 D4E4 E4E3 E3E2 E2D2 D2D1 D1E1" />
    </vehicle>
    <vehicle id="car2327" type="car" depart="1396.20" departLane="best" departSpeed="max">
        <route edges="right1E1 E1D1 D1C1 C1B1 B1B2 B2A2 A2A1" />
    </vehicle>
    <vehicle id="car2328" type="car" depart="1396.80" departLane="best" departSpeed="max">
        <route edges="D1D2 D2E2 E2E1 E1E0 E0bottom4" />
    </vehicle>
    <vehicle id="car2329" type="car" depart="1397.40" departLane="best" departSpeed="max">
        <route edges="right1E1 E1D1 D1C1 C1C2 C2C3 C3D3" />
    </vehicle>
    <vehicle id="car2330" type="car" depart="1398.00" departLane="best" departSpeed="max">
        <route edges="E0E1 E1E2 E2E3 E3E4 E4D4 D4top3" />
    </vehicle>
    <vehicle id="car2331" type="car" depart="1398.60" departLane="best" departSpeed="max">
        <route edges="bottom1B0 B0B1 B1B2 B2A2 A2left2" />
    </vehicle>
    <vehicle id="car2332" type="car" depart="1399.20" departLane="best" departSpeed="max">
        <route edges="top0A4 A4A3 A3A2 A2A1 A1A0 A0bottom0" />
    </vehicle>
    <vehicle id="car2333" type="car" depart="1399.80" departLane="best" departSpeed="max">
        <route edges="top2C4 C4C3 C3C2 C2C1 C1C0 C0bottom2" />
    </vehicle>
    <vehicle id="car2334" type="car" depart="1400.40" departLane="best" departSpeed="max">
        <route edges="left3A3 A3B3 B3C3 C3D3 D3E3 E3E4 E4right4" />
    </vehicle>
    <vehicle id="car2335" type="car" depart="1401.00" departLane="best" departSpeed="max">
        <route edges="left3A3 A3A2 A2A1 A1A0 A0left0" />
    </vehicle>
    <vehicle id="car2336" type="car" depart="1401.60" departLane="best" departSpeed="max">
        <route edges="top2C4 C4C3 C3C2 C2C1 C1D1 D1D2" />
    </vehicle>
    <vehicle id="car2337" type="car" depart="1402.20" departLane="best" departSpeed="max">
        <route edges="top3D4 D4D3 D3D2 D2D1 D1D0 D0C0 C0C1" />
    </vehicle>
    <vehicle id="car2338" type="car" depart="1402.80" departLane="best" departSpeed="max">
        <route edges="top2C4 C4C3 C3C2 C2D2 D2E2 E2E3" />
    </vehicle>
    <vehicle id="car2339" type="car" depart="1403.40" departLane="best" departSpeed="max">
        <route edges="D3C3 C3B3 B3B2 B2B1 B1B0 B0A0" />
    </vehicle>
    <vehicle id="car2340" type="car" depart="1404.00" departLane="best" departSpeed="max">
        <route edges="B1B0 B0C0 C0C1 C1C2 C2D2 D2D1" />
    </vehicle>
    <vehicle id="truck156" type="truck_truck" depart="1404.00" departLane="best" departSpeed="max">
        <route edges="D1E1 E1E0 E0D0 D0C0 C0B0 B0A0 A0bottom0" />
    </vehicle>
    <vehicle id="moto156" type="moto_motorcycle" depart="1404.00" departLane="best" departSpeed="max">
        <route edges="bottom0A0 A0A1 A1A2 A2A3 A3A4 A4B4 B4C4 C4D4 D4E4 E4top4" />
    </vehicle>
    <vehicle id="car2341" type="car" depart="1404.60" departLane="best" departSpeed="max">
        <route edges="right0E0 E0D0" />
    </vehicle>
    <vehicle id="car2342" type="car" depart="1405.20" departLane="best" departSpeed="max">
        <route edges="left0A0 A0A1 A1A2 A2A3 A3left3" />
    </vehicle>
    <vehicle id="car2343" type="car" depart="1405.80" departLane="best" departSpeed="max">
        <route edges="C0C1 C1C2 C2C3 C3C4 C4D4" />
    </vehicle>
    <vehicle id="car2344" type="car" depart="1406.40" departLane="best" departSpeed="max">
        <route edges="left3A3 A3B3 B3C3 C3D3 D3E3 E3E2 E2E1 E1right1" />
    </vehicle>
    <vehicle id="car2345" type="car" depart="1407.00" departLane="best" departSpeed="max">
        <route edges="B1B2 B2C2 C2C1 C1C0 C0bottom2" />
    </vehicle>
    <vehicle id="car2346" type="car" depart="1407.60" departLane="best" departSpeed="max">
        <route edges="C2C1 C1B1 B1B0 B0C0" />
    </vehicle>
    <vehicle id="car2347" type="car" depart="1408.20" departLane="best" departSpeed="max">
        <route edges="C1B1 B1A1 A1A0 A0bottom0" />
    </vehicle>
    <vehicle id="car2348" type="car" depart="1408.80" departLane="best" departSpeed="max">
        <route edges="B1A1 A1A2 A2A3 A3B3 B3C3 C3D3 D3E3 E3E4 E4D4" />
    </vehicle>
    <vehicle id="car2349" type="car" depart="1409.40" departLane="best" departSpeed="max">
        <route edges="left2A2 A2B2 B2C2 C2D2 D2E2 E2E1 E1right1" />
    </vehicle>
    <vehicle id="car2350" type="car" depart="1410.00" departLane="best" departSpeed="max">
        <route edges="top3D4 D4D3 D3D2 D2E2 E2E1 E1D1 D1D2" />
    </vehicle>
    <vehicle id="bus94" type="bus_bus" depart="1410.00" departLane="best" departSpeed="max">
        <route edges="C0C1 C1C2 C2C3 C3D3 D3E3 E3E4 E4D4" />
    </vehicle>
    <vehicle id="car2351" type="car" depart="1410.60" departLane="best" departSpeed="max">
        <route edges="right4E4 E4D4 D4C4 C4B4 B4A4 A4A3 A3A2 A2left2" />
    </vehicle>
    <vehicle id="car2352" type="car" depart="1411.20" departLane="best" departSpeed="max">
        <route edges="left2A2 A2B2 B2C2 C2D2 D2D3 D3E3 E3E2" />
    </vehicle>
    <vehicle id="car2353" type="car" depart="1411.80" departLane="best" departSpeed="max">
        <route edges="bottom4E0 E0E1 E1E2 E2E3 E3E4 E4right4" />
    </vehicle>
    <vehicle id="car2354" type="car" depart="1412.40" departLane="best" departSpeed="max">
        <route edges="top1B4 B4C4 C4D4 D4D3" />
    </vehicle>
    <vehicle id="car2355" type="car" depart="1413.00" departLane="best" departSpeed="max">
        <route edges="C3D3 D3D2 D2D1 D1C1 C1B1" />
    </vehicle>
    <vehicle id="truck157" type="truck_truck" depart="1413.00" departLane="best" departSpeed="max">
        <route edges="E3E2 E2E1 E1E0 E0D0 D0C0 C0C1" />
    </vehicle>
    <vehicle id="moto157" type="moto_motorcycle" depart="1413.00" departLane="best" departSpeed="max">
        <route edges="D1D2 D2D3 D3D4 D4C4 C4top2" />
    </vehicle>
    <vehicle id="car2356" type="car" depart="1413.60" departLane="best" departSpeed="max">
        <route edges="top2C4 C4C3 C3C2 C2C1 C1D1 D1D2" />
    </vehicle>
    <vehicle id="car2357" type="car" depart="1414.20" departLane="best" departSpeed="max">
        <route edges="top2C4 C4C3 C3C2 C2C1 C1C0 C0B0 B0B1" />
    </vehicle>
    <vehicle id="car2358" type="car" depart="1414.80" departLane="best" departSpeed="max">
        <route edges="right1E1 E1D1 D1C1 C1B1 B1B2" />
    </vehicle>
    <vehicle id="car2359" type="car" depart="1415.40" departLane="best" departSpeed="max">
        <route edges="B4B3 B3B2 B2B1 B1A1 A1A2" />
    </vehicle>
    <vehicle id="car2360" type="car" depart="1416.00" departLane="best" departSpeed="max">
        <route edges="right1E1 E1D1 D1C1 C1B1 B1B2 B2B3 B3B4 B4A4" />
    </vehicle>
    <vehicle id="car2361" type="car" depart="1416.60" departLane="best" departSpeed="max">
        <route edges="D2E2 E2E1 E1E0 E0D0 D0C0 C0B0 B0A0 A0left0" />
    </vehicle>
    <vehicle id="car2362" type="car" depart="1417.20" departLane="best" departSpeed="max">
        <route edges="top3D4 D4C4 C4B4 B4A4 A4top0" />
    </vehicle>
    <vehicle id="car2363" type="car" depart="1417.80" departLane="best" departSpeed="max">
        <route edges="E4E3 E3E2 E2D2 D2C2 C2B2" />
    </vehicle>
    <vehicle id="car2364" type="car" depart="1418.40" departLane="best" departSpeed="max">
        <route edges="top2C4 C4C3 C3C2 C2C1 C1C0 C0D0 D0bottom3" />
    </vehicle>
    <vehicle id="car2365" type="car" depart="1419.00" departLane="best" departSpeed="max">
        <route edges="C0C1 C1C2 C2B2" />
    </vehicle>
    <vehicle id="car2366" type="car" depart="1419.60" departLane="best" departSpeed="max">
        <route edges="B3B2 B2B1 B1B0 B0C0 C0D0 D0E0 E0bottom4" />
    </vehicle>
    <vehicle id="car2367" type="car" depart="1420.20" departLane="best" departSpeed="max">
        <route edges="C2C1 C1D1 D1E1" />
    </vehicle>
    <vehicle id="car2368" type="car" depart="1420.80" departLane="best" departSpeed="max">
        <route edges="top1B4 B4C4 C4D4 D4top3" />
    </vehicle>
    <vehicle id="car2369" type="car" depart="1421.40" departLane="best" departSpeed="max">
        <route edges="bottom4E0 E0E1 E1E2 E2E3 E3E4 E4D4 D4C4 C4B4 B4A4 A4top0" />
    </vehicle>
    <vehicle id="car2370" type="car" depart="1422.00" departLane="best" departSpeed="max">
        <route edges="bottom0A0 A0A1 A1A2 A2A3 A3B3 B3C3 C3D3 D3E3 E3E2" />
    </vehicle>
    <vehicle id="truck158" type="truck_truck" depart="1422.00" departLane="best" departSpeed="max">
        <route edges="E2E1 E1E0 E0bottom4" />
    </vehicle>
    <vehicle id="moto158" type="moto_motorcycle" depart="1422.00" departLane="best" departSpeed="max">
        <route edges="E0E1 E1D1 D1C1 C1B1 B1B0 B0A0 A0A1" />
    </vehicle>
    <vehicle id="car2371" type="car" depart="1422.60" departLane="best" departSpeed="max">
        <route edges="B3B4 B4C4 C4D4 D4D3 D3D2 D2D1 D1E1" />
    </vehicle>
    <vehicle id="car2372" type="car" depart="1423.20" departLane="best" departSpeed="max">
        <route edges="top2C4 C4C3 C3C2 C2D2 D2E2" />
    </vehicle>
    <vehicle id="car2373" type="car" depart="1423.80" departLane="best" departSpeed="max">
        <route edges="C4C3 C3D3 D3D4 D4E4" />
    </vehicle>
    <vehicle id="car2374" type="car" depart="1424.40" departLane="best" departSpeed="max">
        <route edges="bottom2C0 C0C1 C1C2 C2C3 C3C4 C4D4 D4E4 E4E3" />
    </vehicle>
    <vehicle id="car2375" type="car" depart="1425.00" departLane="best" departSpeed="max">
        <route edges="bottom1B0 B0C0 C0D0" />
    </vehicle>
    <vehicle id="bus95" type="bus_bus" depart="1425.00" departLane="best" departSpeed="max">
        <route edges="left0A0 A0B0 B0C0 C0D0 D0D1 D1D2 D2D3 D3D4 D4top3" />
    </vehicle>
    <vehicle id="car2376" type="car" depart="1425.60" departLane="best" departSpeed="max">
        <route edges="right4E4 E4E3 E3E2 E2E1 E1E0 E0right0" />
    </vehicle>
    <vehicle id="car2377" type="car" depart="1426.20" departLane="best" departSpeed="max">
        <route edges="right2E2 E2D2 D2D3 D3D4 D4C4 C4C3" />
    </vehicle>
    <vehicle id="car2378" type="car" depart="1426.80" departLane="best" departSpeed="max">
        <route edges="A0A1 A1A2 A2A3 A3A4 A4B4 B4C4 C4D4 D4E4 E4right4" />
    </vehicle>
    <vehicle id="car2379" type="car" depart="1427.40" departLane="best" departSpeed="max">
        <route edges="right3E3 E3E2 E2E1 E1D1 D1C1 C1C2" />
    </vehicle>
    <vehicle id="car2380" type="car" depart="1428.00" departLane="best" departSpeed="max">
        <route edges="bottom4E0 E0E1 E1E2 E2E3 E3E4 E4D4" />
    </vehicle>
    <vehicle id="car2381" type="car" depart="1428.60" departLane="best" departSpeed="max">
        <route edges="E2D2 D2D1 D1D0" />
    </vehicle>
    <vehicle id="car2382" type="car" depart="1429.20" departLane="best" departSpeed="max">
        <route edges="top3D4 D4D3 D3D2 D2D1 D1C1 C1B1 B1A1 A1left1" />
    </vehicle>
    <vehicle id="car2383" type="car" depart="1429.80" departLane="best" departSpeed="max">
        <route edges="bottom3D0 D0D1 D1D2 D2D3 D3D4 D4E4 E4right4" />
    </vehicle>
    <vehicle id="car2384" type="car" depart="1430.40" departLane="best" departSpeed="max">
        <route edges="right1E1 E1D1 D1D2 D2C2" />
    </vehicle>
    <vehicle id="car2385" type="car" depart="1431.00" departLane="best" departSpeed="max">
        <route edges="C0B0 B0A0 A0left0" />
    </vehicle>
    <vehicle id="truck159" type="truck_truck" depart="1431.00" departLane="best" departSpeed="max">
        <route edges="B2A2 A2A1 A1B1 B1C1 C1D1 D1D2" />
    </vehicle>
    <vehicle id="moto159" type="moto_motorcycle" depart="1431.00" departLane="best" departSpeed="max">
        <route edges="E4E3 E3D3 D3D4 D4C4 C4C3" />
    </vehicle>
    <vehicle id="car2386" type="car" depart="1431.60" departLane="best" departSpeed="max">
        <route edges="E1D1 D1C1 C1B1 B1A1 A1A2 A2A3 A3left3" />
    </vehicle>
    <vehicle id="car2387" type="car" depart="1432.20" departLane="best" departSpeed="max">
        <route edges="left4A4 A4B4 B4C4 C4D4 D4E4 E4E3 E3E2" />
    </vehicle>
    <vehicle id="car2388" type="car" depart="1432.80" departLane="best" departSpeed="max">
        <route edges="left1A1 A1B1 B1B2 B2B3 B3A3" />
    </vehicle>
    <vehicle id="car2389" type="car" depart="1433.40" departLane="best" departSpeed="max">
        <route edges="B0C0 C0C1 C1D1 D1D0" />
    </vehicle>
    <vehicle id="car2390" type="car" depart="1434.00" departLane="best" departSpeed="max">
        <route edges="right0E0 E0D0 D0C0 C0B0 B0A0 A0A1 A1A2 A2left2" />
    </vehicle>
    <vehicle id="car2391" type="car" depart="1434.60" departLane="best" departSpeed="max">
        <route edges="C1B1 B1B2 B2B3 B3B4 B4C4 C4D4 D4top3" />
    </vehicle>
    <vehicle id="car2392" type="car" depart="1435.20" departLane="best" departSpeed="max">
        <route edges="left0A0 A0B0 B0C0 C0C1 C1C2 C2B2" />
    </vehicle>
    <vehicle id="car2393" type="car" depart="1435.80" departLane="best" departSpeed="max">
        <route edges="A4A3 A3B3 B3B4 B4C4 C4C3" />
    </vehicle>
    <vehicle id="car2394" type="car" depart="1436.40" departLane="best" departSpeed="max">
        <route edges="D1E1 E1E2 E2E3 E3E4 E4D4 D4C4 C4B4" />
    </vehicle>
    <vehicle id="car2395" type="car" depart="1437.00" departLane="best" departSpeed="max">
        <route edges="right4E4 E4D4 D4C4 C4C3 C3C2 C2C1 C1C0 C0bottom2" />
    </vehicle>
    <vehicle id="car2396" type="car" depart="1437.60" departLane="best" departSpeed="max">
        <route edges="top4E4 E4E3 E3E2 E2E1 E1E0 E0D0 D0C0 C0B0 B0A0 A0bottom0" />
    </vehicle>
    <vehicle id="car2397" type="car" depart="1438.20" departLane="best" departSpeed="max">
        <route edges="A3B3 B3C3 C3D3 D3E3 E3E2 E2E1 E1E0 E0right0" />
    </vehicle>
    <vehicle id="car2398" type="car" depart="1438.80" departLane="best" departSpeed="max">
        <route edges="right3E3 E3D3 D3C3" />
    </vehicle>
    <vehicle id="car2399" type="car" depart="1439.40" departLane="best" departSpeed="max">
        <route edges="bottom0A0 A0A1 A1A2 A2A3 A3B3 B3C3 C3D3 D3D4" />
    </vehicle>
    <vehicle id="car2400" type="car" depart="1440.00" departLane="best" departSpeed="max">
        <route edges="top0A4 A4A3 A3A2 A2left2" />
    </vehicle>
    <vehicle id="bus96" type="bus_bus" depart="1440.00" departLane="best" departSpeed="max">
        <route edges="bottom1B0 B0B1 B1B2 B2B3 B3C3 C3D3 D3E3 E3right3" />
    </vehicle>
    <vehicle id="truck160" type="truck_truck" depart="1440.00" departLane="best" departSpeed="max">
        <route edges="left4A4 A4A3 A3B3 B3B4" />
    </vehicle>
    <vehicle id="moto160" type="moto_motorcycle" depart="1440.00" departLane="best" departSpeed="max">
        <route edges="right0E0 E0D0 D0D1 D1D2" />
    </vehicle>
    <vehicle id="car2401" type="car" depart="1440.60" departLane="best" departSpeed="max">
        <route edges="bottom4E0 E0E1 E1E2 E2E3 E3right3" />
    </vehicle>
    <vehicle id="car2402" type="car" depart="1441.20" departLane="best" departSpeed="max">
        <route edges="left2A2 A2B2 B2C2 C2C1 C1B1" />
    </vehicle>
    <vehicle id="car2403" type="car" depart="1441.80" departLane="best" departSpeed="max">
        <route edges="top2C4 C4C3 C3C2 C2C1 C1C0 C0B0 B0A0 A0left0" />
    </vehicle>
    <vehicle id="car2404" type="car" depart="1442.40" departLane="best" departSpeed="max">
        <route edges="left4A4 A4A3 A3A2 A2left2" />
    </vehicle>
    <vehicle id="car2405" type="car" depart="1443.00" departLane="best" departSpeed="max">
        <route edges="C0B0 B0A0 A0left0" />
    </vehicle>
    <vehicle id="car2406" type="car" depart="1443.60" departLane="best" departSpeed="max">
        <route edges="D1E1 E1E0 E0right0" />
    </vehicle>
    <vehicle id="car2407" type="car" depart="1444.20" departLane="best" departSpeed="max">
        <route edges="bottom0A0 A0A1 A1A2 A2A3 A3B3" />
    </vehicle>
    <vehicle id="car2408" type="car" depart="1444.80" departLane="best" departSpeed="max">
        <route edges="left0A0 A0B0 B0C0 C0D0 D0E0 E0E1 E1right1" />
    </vehicle>
    <vehicle id="car2409" type="car" depart="1445.40" departLane="best" departSpeed="max">
        <route edges="right2E2 E2D2 D2C2 C2B2 B2A2 A2A3 A3A4 A4left4" />
    </vehicle>
    <vehicle id="car2410" type="car" depart="1446.00" departLane="best" departSpeed="max">
        <route edges="right2E2 E2D2 D2C2 C2C1 C1C0 C0B0" />
    </vehicle>
    <vehicle id="car2411" type="car" depart="1446.60" departLane="best" departSpeed="max">
        <route edges="right3E3 E3E4 E4top4" />
    </vehicle>
    <vehicle id="car2412" type="car" depart="1447.20" departLane="best" departSpeed="max">
        <route edges="left3A3 A3A2 A2A1 A1B1 B1B2" />
    </vehicle>
    <vehicle id="car2413" type="car" depart="1447.80" departLane="best" departSpeed="max">
        <route edges="top4E4 E4D4 D4C4 C4top2" />
    </vehicle>
    <vehicle id="car2414" type="car" depart="1448.40" departLane="best" departSpeed="max">
        <route edges="B3A3 A3A2 A2A1 A1B1 B1C1 C1D1 D1E1 E1right1" />
    </vehicle>
    <vehicle id="car2415" type="car" depart="1449.00" departLane="best" departSpeed="max">
        <route edges="right2E2 E2E1 E1E0 E0bottom4" />
    </vehicle>
    <vehicle id="truck161" type="truck_truck" depart="1449.00" departLane="best" departSpeed="max">
        <route edges="right3E3 E3D3 D3C3 C3B3 B3A3 A3A2 A2A1 A1A0 A0bottom0" />
    </vehicle>
    <vehicle id="moto161" type="moto_motorcycle" depart="1449.00" departLane="best" departSpeed="max">
        <route edges="left1A1 A1B1 B1C1 C1D1 D1E1 E1right1" />
    </vehicle>
    <vehicle id="car2416" type="car" depart="1449.60" departLane="best" departSpeed="max">
        <route edges="left0A0 A0B0 B0B1 B1B2 B2A2" />
    </vehicle>
    <vehicle id="car2417" type="car" depart="1450.20" departLane="best" departSpeed="max">
        <route edges="B2B1 B1A1 A1A2 A2left2" />
    </vehicle>
    <vehicle id="car2418" type="car" depart="1450.80" departLane="best" departSpeed="max">
        <route edges="top2C4 C4C3 C3C2 C2C1 C1C0 C0B0 B0A0 A0left0" />
    </vehicle>
    <vehicle id="car2419" type="car" depart="1451.40" departLane="best" departSpeed="max">
        <route edges="B1B0 B0C0 C0D0 D0E0 E0E1 E1E2 E2D2" />
    </vehicle>
    <vehicle id="car2420" type="car" depart="1452.00" departLane="best" departSpeed="max">
        <route edges="left1A1 A1B1 B1C1 C1D1 D1E1 E1E0 E0right0" />
    </vehicle>
    <vehicle id="car2421" type="car" depart="1452.60" departLane="best" departSpeed="max">
        <route edges="A1A0 A0B0 B0C0 C0C1 C1D1" />
    </vehicle>
    <vehicle id="car2422" type="car" depart="1453.20" departLane="best" departSpeed="max">
        <route edges="A0B0 B0B1 B1B2 B2B3 B3A3 A3left3" />
    </vehicle>
    <vehicle id="car2423" type="car" depart="1453.80" departLane="best" departSpeed="max">
        <route edges="B1A1 A1A2 A2B2 B2C2 C2D2 D2D1" />
    </vehicle>
    <vehicle id="car2424" type="car" depart="1454.40" departLane="best" departSpeed="max">
        <route edges="right3E3 E3E2 E2E1 E1E0 E0right0" />
    </vehicle>
    <vehicle id="car2425" type="car" depart="1455.00" departLane="best" departSpeed="max">
        <route edges="left3A3 A3A4 A4B4" />
    </vehicle>
    <vehicle id="bus97" type="bus_bus" depart="1455.00" departLane="best" departSpeed="max">
        <route edges="C0D0 D0D1 D1D2 D2D3 D3D4 D4C4 C4B4 B4A4 A4top0" />
    </vehicle>
    <vehicle id="car2426" type="car" depart="1455.60" departLane="best" departSpeed="max">
        <route edges="left2A2 A2B2 B2C2 C2C3 C3C4" />
    </vehicle>
    <vehicle id="car2427" type="car" depart="1456.20" departLane="best" departSpeed="max">
        <route edges="E2E3 E3E4 E4D4" />
    </vehicle>
    <vehicle id="car2428" type="car" depart="1456.80" departLane="best" departSpeed="max">
        <route edges="top3D4 D4D3 D3D2 D2D1 D1C1" />
    </vehicle>
    <vehicle id="car2429" type="car" depart="1457.40" departLane="best" departSpeed="max">
        <route edges="right2E2 E2D2 D2C2 C2B2 B2B3" />
    </vehicle>
    <vehicle id="car2430" type="car" depart="1458.00" departLane="best" departSpeed="max">
        <route edges="A0A1 A1A2 A2A3 A3A4 A4left4" />
    </vehicle>
    <vehicle id="truck162" type="truck_truck" depart="1458.00" departLane="best" departSpeed="max">
        <route edges="D1C1 C1B1 B1B2 B2B3 B3B4 B4C4" />
    </vehicle>
    <vehicle id="moto162" type="moto_motorcycle" depart="1458.00" departLane="best" departSpeed="max">
        <route edges="top0A4 A4A3 A3A2 A2B2 B2C2 C2D2 D2E2 E2E1 E1D1" />
    </vehicle>
    <vehicle id="car2431" type="car" depart="1458.60" departLane="best" departSpeed="max">
        <route edges="B2B1 B1C1 C1C2 C2C3 C3D3" />
    </vehicle>
    <vehicle id="car2432" type="car" depart="1459.20" departLane="best" departSpeed="max">
        <route edges="right1E1 E1D1 D1D2 D2D3 D3D4 D4C4 C4C3" />
    </vehicle>
    <vehicle id="car2433" type="car" depart="1459.80" departLane="best" departSpeed="max">
        <route edges="C2C1 C1C0 C0D0 D0E0 E0bottom4" />
    </vehicle>
    <vehicle id="car2434" type="car" depart="1460.40" departLane="best" departSpeed="max">
        <route edges="left2A2 A2A1 A1A0 A0B0 B0B1" />
    </vehicle>
    <vehicle id="car2435" type="car" depart="1461.00" departLane="best" departSpeed="max">
        <route edges="C1B1 B1B0 B0C0 C0D0 D0E0 E0right0" />
    </vehicle>
    <vehicle id="car2436" type="car" depart="1461.60" departLane="best" departSpeed="max">
        <route edges="left3A3 A3B3 B3C3 C3D3 D3E3 E3E4 E4right4" />
    </vehicle>
    <vehicle id="car2437" type="car" depart="1462.20" departLane="best" departSpeed="max">
        <route edges="bottom1B0 B0B1 B1B2 B2B3 B3A3 A3left3" />
    </vehicle>
    <vehicle id="car2438" type="car" depart="1462.80" departLane="best" departSpeed="max">
        <route edges="left3A3 A3A2 A2A1 A1A0 A0left0" />
    </vehicle>
    <vehicle id="car2439" type="car" depart="1463.40" departLane="best" departSpeed="max">
        <route edges="left2A2 A2B2 B2B1 B1B0 B0bottom1" />
    </vehicle>
    <vehicle id="car2440" type="car" depart="1464.00" departLane="best" departSpeed="max">
        <route edges="E4D4 D4C4 C4B4 B4B3 B3B2 B2A2" />
    </vehicle>
    <vehicle id="car2441" type="car" depart="1464.60" departLane="best" departSpeed="max">
        <route edges="right2E2 E2E1 E1E0 E0bottom4" />
    </vehicle>
    <vehicle id="car2442" type="car" depart="1465.20" departLane="best" departSpeed="max">
        <route edges="A2B2 B2C2 C2D2 D2D1 D1D0 D0E0 E0E1" />
    </vehicle>
    <vehicle id="car2443" type="car" depart="1465.80" departLane="best" departSpeed="max">
        <route edges="top2C4 C4C3 C3B3 B3A3 A3left3" />
    </vehicle>
    <vehicle id="car2444" type="car" depart="1466.40" departLane="best" departSpeed="max">
        <route edges="right2E2 E2D2 D2C2 C2C1 C1D1" />
    </vehicle>
    <vehicle id="car2445" type="car" depart="1467.00" departLane="best" departSpeed="max">
        <route edges="B2A2 A2A3 A3B3 B3C3 C3D3 D3E3 E3E2" />
    </vehicle>
    <vehicle id="truck163" type="truck_truck" depart="1467.00" departLane="best" departSpeed="max">
        <route edges="bottom4E0 E0E1 E1E2 E2E3 E3E4 E4D4 D4C4 C4B4 B4A4 A4left4" />
    </vehicle>
    <vehicle id="moto163" type="moto_motorcycle" depart="1467.00" departLane="best" departSpeed="max">
        <route edges="left2A2 A2B2 B2B3 B3B4 B4top1" />
    </vehicle>
    <vehicle id="car2446" type="car" depart="1467.60" departLane="best" departSpeed="max">
        <route edges="left4A4 A4B4 B4C4 C4D4 D4D3 D3D2 D2D1 D1D0 D0E0" />
    </vehicle>
    <vehicle id="car2447" type="car" depart="1468.20" departLane="best" departSpeed="max">
        <route edges="D2D3 D3C3 C3B3 B3A3 A3left3" />
    </vehicle>
    <vehicle id="car2448" type="car" depart="1468.80" departLane="best" departSpeed="max">
        <route edges="left3A3 A3A2 A2A1 A1B1 B1B2" />
    </vehicle>
    <vehicle id="car2449" type="car" depart="1469.40" departLane="best" departSpeed="max">
        <route edges="right2E2 E2D2 D2C2 C2C1 C1B1 B1B2" />
    </vehicle>
    <vehicle id="car2450" type="car" depart="1470.00" departLane="best" departSpeed="max">
        <route edges="B1B0 B0C0 C0D0 D0D1 D1E1 E1E0 E0D0" />
    </vehicle>
    <vehicle id="bus98" type="bus_bus" depart="1470.00" departLane="best" departSpeed="max">
        <route edges="top0A4 A4A3 A3A2 A2A1 A1B1 B1C1 C1D1 D1E1 E1right1" />
    </vehicle>
    <vehicle id="car2451" type="car" depart="1470.60" departLane="best" departSpeed="max">
        <route edges="top0A4 A4A3 A3B3 B3C3" />
    </vehicle>
    <vehicle id="car2452" type="car" depart="1471.20" departLane="best" departSpeed="max">
        <route edges="bottom1B0 B0B1 B1B2 B2C2 C2D2 D2E2 E2E3 E3D3" />
    </vehicle>
    <vehicle id="car2453" type="car" depart="1471.80" departLane="best" departSpeed="max">
        <route edges="B3B4 B4C4 C4D4 D4E4 E4E3 E3right3" />
    </vehicle>
    <vehicle id="car2454" type="car" depart="1472.40" departLane="best" departSpeed="max">
        <route edges="bottom0A0 A0A1 A1A2 A2A3 A3A4 A4B4 B4B3" />
    </vehicle>
    <vehicle id="car2455" type="car" depart="1473.00" departLane="best" departSpeed="max">
        <route edges="B3A3 A3A4 A4B4 B4C4 C4D4 D4top3" />
    </vehicle>
    <vehicle id="car2456" type="car" depart="1473.60" departLane="best" departSpeed="max">
        <route edges="left1A1 A1B1 B1C1 C1D1 D1E1 E1E2 E2E3 E3E4 E4top4" />
    </vehicle>
    <vehicle id="car2457" type="car" depart="1474.20" departLane="best" departSpeed="max">
        <route edges="left3A3 A3A2 A2A1 A1A0 A0left0" />
    </vehicle>
    <vehicle id="car2458" type="car" depart="1474.80" departLane="best" departSpeed="max">
        <route edges="B3A3 A3A2 A2B2 B2C2 C2D2 D2E2 E2E1" />
    </vehicle>
    <vehicle id="car2459" type="car" depart="1475.40" departLane="best" departSpeed="max">
        <route edges="bottom0A0 A0A1 A1A2 A2A3 A3B3" />
    </vehicle>
    <vehicle id="car2460" type="car" depart="1476.00" departLane="best" departSpeed="max">
        <route edges="D3D2 D2E2 E2right2" />
    </vehicle>
    <vehicle id="truck164" type="truck_truck" depart="1476.00" departLane="best" departSpeed="max">
        <route edges="right4E4 E4D4 D4C4 C4B4 B4B3 B3B2 B2B1 B1B0 B0bottom1" />
    </vehicle>
    <vehicle id="moto164" type="moto_motorcycle" depart="1476.00" departLane="best" departSpeed="max">
        <route edges="top2C4 C4C3 C3C2 C2C1 C1C0 C0D0 D0E0 E0E1" />
    </vehicle>
    <vehicle id="car2461" type="car" depart="1476.60" departLane="best" departSpeed="max">
        <route edges="left0A0 A0B0 B0C0 C0D0 D0E0 E0right0" />
    </vehicle>
    <vehicle id="car2462" type="car" depart="1477.20" departLane="best" departSpeed="max">
        <route edges="left1A1 A1B1 B1C1 C1D1 D1D0 D0bottom3" />
    </vehicle>
    <vehicle id="car2463" type="car" depart="1477.80" departLane="best" departSpeed="max">
        <route edges="B4C4 C4D4 D4E4 E4right4" />
    </vehicle>
    <vehicle id="car2464" type="car" depart="1478.40" departLane="best" departSpeed="max">
        <route edges="right4E4 E4D4 D4C4 C4B4 B4A4 A4A3 A3A2 A2A1 A1left1" />
    </vehicle>
    <vehicle id="car2465" type="car" depart="1479.00" departLane="best" departSpeed="max">
        <route edges="right4E4 E4D4 D4C4 C4C3 C3C2 C2B2" />
    </vehicle>
    <vehicle id="car2466" type="car" depart="1479.60" departLane="best" departSpeed="max">
        <route edges="top4E4 E4E3 E3E2 E2E1 E1D1 D1D0 D0E0" />
    </vehicle>
    <vehicle id="car2467" type="car" depart="1480.20" departLane="best" departSpeed="max">
        <route edges="right4E4 E4D4 D4C4 C4B4 B4B3 B3B2 B2B1 B1B0 B0C0" />
    </vehicle>
    <vehicle id="car2468" type="car" depart="1480.80" departLane="best" departSpeed="max">
        <route edges="right0E0 E0D0" />
    </vehicle>
    <vehicle id="car2469" type="car" depart="1481.40" departLane="best" departSpeed="max">
        <route edges="bottom4E0 E0E1 E1E2 E2E3 E3D3" />
    </vehicle>
    <vehicle id="car2470" type="car" depart="1482.00" departLane="best" departSpeed="max">
        <route edges="left0A0 A0A1 A1A2 A2left2" />
    </vehicle>
    <vehicle id="car2471" type="car" depart="1482.60" departLane="best" departSpeed="max">
        <route edges="bottom4E0 E0D0 D0C0 C0B0 B0A0 A0A1" />
    </vehicle>
    <vehicle id="car2472" type="car" depart="1483.20" departLane="best" departSpeed="max">
        <route edges="top4E4 E4E3 E3E2 E2E1 E1E0 E0D0 D0C0 C0B0 B0A0 A0left0" />
    </vehicle>
    <vehicle id="car2473" type="car" depart="1483.80" departLane="best" departSpeed="max">
        <route edges="bottom0A0 A0B0 B0C0 C0D0 D0E0 E0bottom4" />
    </vehicle>
    <vehicle id="car2474" type="car" depart="1484.40" departLane="best" departSpeed="max">
        <route edges="A2A3 A3B3 B3C3 C3D3" />
    </vehicle>
    <vehicle id="car2475" type="car" depart="1485.00" departLane="best" departSpeed="max">
        <route edges="bottom1B0 B0C0 C0D0 D0E0 E0right0" />
    </vehicle>
    <vehicle id="bus99" type="bus_bus" depart="1485.00" departLane="best" departSpeed="max">
        <route edges="bottom2C0 C0C1 C1C2 C2B2 B2A2 A2left2" />
    </vehicle>
    <vehicle id="truck165" type="truck_truck" depart="1485.00" departLane="best" departSpeed="max">
        <route edges="left3A3 A3B3 B3C3 C3D3 D3E3 E3E4 E4right4" />
    </vehicle>
    <vehicle id="moto165" type="moto_motorcycle" depart="1485.00" departLane="best" departSpeed="max">
        <route edges="top0A4 A4B4 B4C4 C4D4 D4E4 E4right4" />
    </vehicle>
    <vehicle id="car2476" type="car" depart="1485.60" departLane="best" departSpeed="max">
        <route edges="right3E3 E3D3 D3C3 C3C2 C2C1 C1C0 C0bottom2" />
    </vehicle>
    <vehicle id="car2477" type="car" depart="1486.20" departLane="best" departSpeed="max">
        <route edges="C3C2 C2B2 B2B3 B3B4 B4C4 C4top2" />
    </vehicle>
    <vehicle id="car2478" type="car" depart="1486.80" departLane="best" departSpeed="max">
        <route edges="A1A0 A0B0 B0C0 C0D0 D0D1 D1D2 D2D3 D3D4 D4top3" />
    </vehicle>
    <vehicle id="car2479" type="car" depart="1487.40" departLane="best" departSpeed="max">
        <route edges="top3D4 D4D3 D3D2 D2C2 C2B2 B2A2 A2left2" />
    </vehicle>
    <vehicle id="car2480" type="car" depart="1488.00" departLane="best" departSpeed="max">
        <route edges="D1D2 D2D3 D3D4 D4E4" />
    </vehicle>
    <vehicle id="car2481" type="car" depart="1488.60" departLane="best" departSpeed="max">
        <route edges="right4E4 E4E3 E3E2 E2E1 E1E0 E0bottom4" />
    </vehicle>
    <vehicle id="car2482" type="car" depart="1489.20" departLane="best" departSpeed="max">
        <route edges="A1B1 B1C1 C1C0 C0bottom2" />
    </vehicle>
    <vehicle id="car2483" type="car" depart="1489.80" departLane="best" departSpeed="max">
        <route edges="E2D2 D2D1 D1D0 D0E0 E0right0" />
    </vehicle>
    <vehicle id="car2484" type="car" depart="1490.40" departLane="best" departSpeed="max">
        <route edges="D4E4 E4E3 E3E2 E2E1 E1E0 E0D0 D0C0 C0bottom2" />
    </vehicle>
    <vehicle id="car2485" type="car" depart="1491.00" departLane="best" departSpeed="max">
        <route edges="left1A1 A1B1 B1C1 C1D1 D1E1 E1E2 E2E3" />
    </vehicle>
    <vehicle id="car2486" type="car" depart="1491.60" departLane="best" departSpeed="max">
        <route edges="A4B4 B4C4 C4D4 D4E4 E4E3 E3D3" />
    </vehicle>
    <vehicle id="car2487" type="car" depart="1492.20" departLane="best" departSpeed="max">
        <route edges="D2E2 E2E1 E1E0 E0D0 D0C0 C0B0 B0A0 A0bottom0" />
    </vehicle>
    <vehicle id="car2488" type="car" depart="1492.80" departLane="best" departSpeed="max">
        <route edges="E3E2 E2E1 E1E0 E0D0 D0C0 C0B0 B0A0" />
    </vehicle>
    <vehicle id="car2489" type="car" depart="1493.40" departLane="best" departSpeed="max">
        <route edges="top3D4 D4C4 C4C3" />
    </vehicle>
    <vehicle id="car2490" type="car" depart="1494.00" departLane="best" departSpeed="max">
        <route edges="right2E2 E2E1 E1E0 E0right0" />
    </vehicle>
    <vehicle id="truck166" type="truck_truck" depart="1494.00" departLane="best" departSpeed="max">
        <route edges="B1B0 B0C0 C0D0 D0E0 E0E1 E1E2 E2right2" />
    </vehicle>
    <vehicle id="moto166" type="moto_motorcycle" depart="1494.00" departLane="best" departSpeed="max">
        <route edges="top3D4 D4E4 E4right4" />
    </vehicle>
    <vehicle id="car2491" type="car" depart="1494.60" departLane="best" departSpeed="max">
        <route edges="B0B1 B1B2 B2C2 C2D2 D2E2 E2right2" />
    </vehicle>
    <vehicle id="car2492" type="car" depart="1495.20" departLane="best" departSpeed="max">
        <route edges="right0E0 E0D0 D0C0 C0B0 B0A0 A0left0" />
    </vehicle>
    <vehicle id="car2493" type="car" depart="1495.80" departLane="best" departSpeed="max">
        <route edges="top3D4 D4D3 D3D2" />
    </vehicle>
    <vehicle id="car2494" type="car" depart="1496.40" departLane="best" departSpeed="max">
        <route edges="top0A4 A4A3 A3A2 A2A1 A1left1" />
    </vehicle>
    <vehicle id="car2495" type="car" depart="1497.00" departLane="best" departSpeed="max">
        <route edges="D4D3 D3D2 D2D1 D1D0 D0bottom3" />
    </vehicle>
    <vehicle id="car2496" type="car" depart="1497.60" departLane="best" departSpeed="max">
        <route edges="D4D3 D3C3 C3B3 B3A3 A3left3" />
    </vehicle>
    <vehicle id="car2497" type="car" depart="1498.20" departLane="best" departSpeed="max">
        <route edges="bottom4E0 E0E1 E1D1 D1C1 C1B1 B1A1 A1A0" />
    </vehicle>
    <vehicle id="car2498" type="car" depart="1498.80" departLane="best" departSpeed="max">
        <route edges="top4E4 E4D4 D4C4 C4B4 B4A4 A4left4" />
    </vehicle>
    <vehicle id="car2499" type="car" depart="1499.40" departLane="best" departSpeed="max">
        <route edges="top2C4 C4C3 C3C2 C2C1 C1D1 D1D0 D0C0" />
    </vehicle>
    <vehicle id="car2500" type="car" depart="1500.00" departLane="best" departSpeed="max">
        <route edges="top3D4 D4D3 D3C3 C3B3 B3A3 A3A4 A4B4" />
    </vehicle>
    <vehicle id="bus100" type="bus_bus" depart="1500.00" departLane="best" departSpeed="max">
        <route edges="right3E3 E3D3 D3C3 C3B3 B3B2 B2B1 B1B0 B0bottom1" />
    </vehicle>
    <vehicle id="car2501" type="car" depart="1500.60" departLane="best" departSpeed="max">
        <route edges="right0E0 E0D0 D0C0 C0B0 B0A0 A0A1 A1A2 A2A3 A3A4 A4left4" />
    </vehicle>
    <vehicle id="car2502" type="car" depart="1501.20" departLane="best" departSpeed="max">
        <route edges="D3E3 E3E2 E2E1 E1E0 E0D0 D0C0 C0B0 B0A0" />
    </vehicle>
    <vehicle id="car2503" type="car" depart="1501.80" departLane="best" departSpeed="max">
        <route edges="left3A3 A3A2 A2A1 A1A0 A0B0 B0B1" />
    </vehicle>
    <vehicle id="car2504" type="car" depart="1502.40" departLane="best" departSpeed="max">
        <route edges="bottom1B0 B0B1 B1B2 B2B3 B3C3 C3C4" />
    </vehicle>
    <vehicle id="car2505" type="car" depart="1503.00" departLane="best" departSpeed="max">
        <route edges="B2B3 B3B4 B4C4 C4D4 D4top3" />
    </vehicle>
    <vehicle id="truck167" type="truck_truck" depart="1503.00" departLane="best" departSpeed="max">
        <route edges="B2B1 B1C1 C1D1 D1E1 E1E2 E2E3 E3right3" />
    </vehicle>
    <vehicle id="moto167" type="moto_motorcycle" depart="1503.00" departLane="best" departSpeed="max">
        <route edges="E2E3 E3E4 E4D4 D4C4 C4B4 B4top1" />
    </vehicle>
    <vehicle id="car2506" type="car" depart="1503.60" departLane="best" departSpeed="max">
        <route edges="left3A3 A3B3 B3C3 C3D3" />
    </vehicle>
    <vehicle id="car2507" type="car" depart="1504.20" departLane="best" departSpeed="max">
        <route edges="D1C1 C1C0 C0D0 D0bottom3" />
    </vehicle>
    <vehicle id="car2508" type="car" depart="1504.80" departLane="best" departSpeed="max">
        <route edges="right2E2 E2E3 E3E4 E4right4" />
    </vehicle>
    <vehicle id="car2509" type="car" depart="1505.40" departLane="best" departSpeed="max">
        <route edges="A4A3 A3B3 B3C3 C3D3 D3D4 D4E4 E4E3 E3D3" />
    </vehicle>
    <vehicle id="car2510" type="car" depart="1506.00" departLane="best" departSpeed="max">
        <route edges="bottom0A0 A0A1 A1B1" />
    </vehicle>
    <vehicle id="car2511" type="car" depart="1506.60" departLane="best" departSpeed="max">
        <route edges="top1B4 B4B3 B3B2 B2B1 B1B0 B0bottom1" />
    </vehicle>
    <vehicle id="car2512" type="car" depart="1507.20" departLane="best" departSpeed="max">
        <route edges="top3D4 D4D3 D3D2 D2D1 D1C1 C1B1 B1A1 A1left1" />
    </vehicle>
    <vehicle id="car2513" type="car" depart="1507.80" departLane="best" departSpeed="max">
        <route edges="D0C0 C0C1 C1C2 C2C3 C3C4 C4D4 D4D3" />
    </vehicle>
    <vehicle id="car2514" type="car" depart="1508.40" departLane="best" departSpeed="max">
        <route edges="bottom1B0 B0B1 B1B2 B2C2 C2D2 D2E2 E2right2" />
    </vehicle>
    <vehicle id="car2515" type="car" depart="1509.00" departLane="best" departSpeed="max">
        <route edges="bottom2C0 C0D0 D0D1 D1C1" />
    </vehicle>
    <vehicle id="car2516" type="car" depart="1509.60" departLane="best" departSpeed="max">
        <route edges="D1C1 C1C2 C2C3 C3C4 C4D4 D4E4 E4right4" />
    </vehicle>
    <vehicle id="car2517" type="car" depart="1510.20" departLane="best" departSpeed="max">
        <route edges="bottom3D0 D0D1 D1D2 D2C2 C2B2 B2A2 A2left2" />
    </vehicle>
    <vehicle id="car2518" type="car" depart="1510.80" departLane="best" departSpeed="max">
        <route edges="D3D4 D4C4 C4C3 C3C2 C2C1 C1C0 C0bottom2" />
    </vehicle>
    <vehicle id="car2519" type="car" depart="1511.40" departLane="best" departSpeed="max">
        <route edges="left2A2 A2B2 B2B1 B1B0 B0bottom1" />
    </vehicle>
    <vehicle id="car2520" type="car" depart="1512.00" departLane="best" departSpeed="max">
        <route edges="A4A3 A3A2 A2B2 B2C2 C2D2 D2E2 E2right2" />
    </vehicle>
    <vehicle id="truck168" type="truck_truck" depart="1512.00" departLane="best" departSpeed="max">
        <route edges="D1E1 E1E2 E2E3 E3D3 D3C3 C3B3" />
    </vehicle>
    <vehicle id="moto168" type="moto_motorcycle" depart="1512.00" departLane="best" departSpeed="max">
        <route edges="top4E4 E4E3 E3E2 E2E1 E1E0 E0D0 D0C0 C0B0 B0A0 A0bottom0" />
    </vehicle>
    <vehicle id="car2521" type="car" depart="1512.60" departLane="best" departSpeed="max">
        <route edges="C2D2 D2E2 E2E3 E3E4 E4right4" />
    </vehicle>
    <vehicle id="car2522" type="car" depart="1513.20" departLane="best" departSpeed="max">
        <route edges="left2A2 A2B2 B2B3 B3B4 B4top1" />
    </vehicle>
    <vehicle id="car2523" type="car" depart="1513.80" departLane="best" departSpeed="max">
        <route edges="D2D3 D3E3 E3E2 E2E1 E1D1 D1D0 D0E0" />
    </vehicle>
    <vehicle id="car2524" type="car" depart="1514.40" departLane="best" departSpeed="max">
        <route edges="left4A4 A4B4 B4C4 C4D4 D4E4 E4E3 E3E2 E2E1 E1right1" />
    </vehicle>
    <vehicle id="car2525" type="car" depart="1515.00" departLane="best" departSpeed="max">
        <route edges="B2C2 C2D2 D2E2 E2E1 E1E0 E0right0" />
    </vehicle>
    <vehicle id="bus101" type="bus_bus" depart="1515.00" departLane="best" departSpeed="max">
        <route edges="right1E1 E1D1 D1C1 C1B1 B1A1 A1A2 A2A3 A3A4 A4top0" />
    </vehicle>
    <vehicle id="car2526" type="car" depart="1515.60" departLane="best" departSpeed="max">
        <route edges="bottom1B0 B0B1 B1B2 B2B3 B3B4 B4C4 C4D4 D4E4 E4right4" />
    </vehicle>
    <vehicle id="car2527" type="car" depart="1516.20" departLane="best" departSpeed="max">
        <route edges="right1E1 E1D1 D1C1 C1B1 B1A1 A1A0 A0left0" />
    </vehicle>
    <vehicle id="car2528" type="car" depart="1516.80" departLane="best" departSpeed="max">
        <route edges="D3E3 E3E2 E2E1 E1E0 E0D0 D0C0 C0bottom2" />
    </vehicle>
    <vehicle id="car2529" type="car" depart="1517.40" departLane="best" departSpeed="max">
        <route edges="B4B3 B3C3 C3D3 D3E3 E3right3" />
    </vehicle>
    <vehicle id="car2530" type="car" depart="1518.00" departLane="best" departSpeed="max">
        <route edges="left4A4 A4B4 B4B3 B3B2 B2B1 B1B0 B0bottom1" />
    </vehicle>
    <vehicle id="car2531" type="car" depart="1518.60" departLane="best" departSpeed="max">
        <route edges="top4E4 E4E3 E3E2 E2E1 E1right1" />
    </vehicle>
    <vehicle id="car2532" type="car" depart="1519.20" departLane="best" departSpeed="max">
        <route edges="left3A3 A3B3 B3C3 C3D3 D3D2 D2E2" />
    </vehicle>
    <vehicle id="car2533" type="car" depart="1519.80" departLane="best" departSpeed="max">
        <route edges="B3C3 C3C4 C4B4 B4A4 A4left4" />
    </vehicle>
    <vehicle id="car2534" type="car" depart="1520.40" departLane="best" departSpeed="max">
        <route edges="B2B3 B3B4 B4A4 A4top0" />
    </vehicle>
    <vehicle id="car2535" type="car" depart="1521.00" departLane="best" departSpeed="max">
        <route edges="C0D0 D0D1 D1D2 D2D3 D3D4 D4C4 C4top2" />
    </vehicle>
    <vehicle id="truck169" type="truck_truck" depart="1521.00" departLane="best" departSpeed="max">
        <route edges="top3D4 D4D3 D3D2 D2C2 C2B2 B2A2 A2left2" />
    </vehicle>
    <vehicle id="moto169" type="moto_motorcycle" depart="1521.00" departLane="best" departSpeed="max">
        <route edges="top3D4 D4D3 D3D2 D2D1 D1E1 E1right1" />
    </vehicle>
    <vehicle id="car2536" type="car" depart="1521.60" departLane="best" departSpeed="max">
        <route edges="A2A3 A3B3 B3B2 B2B1 B1B0" />
    </vehicle>
    <vehicle id="car2537" type="car" depart="1522.20" departLane="best" departSpeed="max">
        <route edges="bottom3D0 D0D1 D1D2 D2D3 D3C3 C3B3 B3A3 A3A4" />
    </vehicle>
    <vehicle id="car2538" type="car" depart="1522.80" departLane="best" departSpeed="max">
        <route edges="D1D2 D2D3 D3E3 E3right3" />
    </vehicle>
    <vehicle id="car2539" type="car" depart="1523.40" departLane="best" departSpeed="max">
        <route edges="E2D2 D2C2 C2C1" />
    </vehicle>
    <vehicle id="car2540" type="car" depart="1524.00" departLane="best" departSpeed="max">
        <route edges="B3B4 B4C4 C4C3 C3C2 C2C1 C1C0 C0bottom2" />
    </vehicle>
    <vehicle id="car2541" type="car" depart="1524.60" departLane="best" departSpeed="max">
        <route edges="D2D1 D1D0 D0C0 C0B0 B0A0 A0A1" />
    </vehicle>
    <vehicle id="car2542" type="car" depart="1525.20" departLane="best" departSpeed="max">
        <route edges="right0E0 E0E1 E1E2 E2E3 E3E4 E4top4" />
    </vehicle>
    <vehicle id="car2543" type="car" depart="1525.80" departLane="best" departSpeed="max">
        <route edges="D2E2 E2E3 E3D3 D3D4 D4E4" />
    </vehicle>
    <vehicle id="car2544" type="car" depart="1526.40" departLane="best" departSpeed="max">
        <route edges="top2C4 C4D4 D4E4 E4top4" />
    </vehicle>
    <vehicle id="car2545" type="car" depart="1527.00" departLane="best" departSpeed="max">
        <route edges="bottom4E0 E0E1 E1E2 E2D2 D2C2 C2B2 B2A2 A2left2" />
    </vehicle>
    <vehicle id="car2546" type="car" depart="1527.60" departLane="best" departSpeed="max">
        <route edges="bottom4E0 E0E1 E1E2 E2E3 E3right3" />
    </vehicle>
    <vehicle id="car2547" type="car" depart="1528.20" departLane="best" departSpeed="max">
        <route edges="E4E3 E3D3 D3D4 D4C4" />
    </vehicle>
    <vehicle id="car2548" type="car" depart="1528.80" departLane="best" departSpeed="max">
        <route edges="right0E0 E0E1 E1E2 E2E3 E3E4" />
    </vehicle>
    <vehicle id="car2549" type="car" depart="1529.40" departLane="best" departSpeed="max">
        <route edges="B3B2 B2C2 C2C3 C3C4 C4top2" />
    </vehicle>
    <vehicle id="car2550" type="car" depart="1530.00" departLane="best" departSpeed="max">
        <route edges="D1E1 E1E2 E2E3 E3E4 E4D4 D4C4 C4B4 B4top1" />
    </vehicle>
    <vehicle id="bus102" type="bus_bus" depart="1530.00" departLane="best" departSpeed="max">
        <route edges="E1E0 E0D0 D0C0 C0B0 B0B1 B1B2 B2B3 B3C3" />
    </vehicle>
    <vehicle id="truck170" type="truck_truck" depart="1530.00" departLane="best" departSpeed="max">
        <route edges="B0B1 B1B2 B2B3 B3B4 B4C4 C4D4 D4D3" />
    </vehicle>
    <vehicle id="moto170" type="moto_motorcycle" depart="1530.00" departLane="best" departSpeed="max">
        <route edges="top2C4 C4C3 C3C2 C2C1 C1C0 C0D0 D0E0 E0bottom4" />
    </vehicle>
    <vehicle id="car2551" type="car" depart="1530.60" departLane="best" departSpeed="max">
        <route edges="right4E4 E4D4 D4C4 C4C3 C3C2 C2C1 C1C0 C0bottom2" />
    </vehicle>
    <vehicle id="car2552" type="car" depart="1531.20" departLane="best" departSpeed="max">
        <route edges="B1A1 A1A0 A0left0" />
    </vehicle>
    <vehicle id="car2553" type="car" depart="1531.80" departLane="best" departSpeed="max">
        <route edges="left2A2 A2B2 B2C2 C2C1 C1C0 C0D0 D0D1" />
    </vehicle>
    <vehicle id="car2554" type="car" depart="1532.40" departLane="best" departSpeed="max">
        <route edges="C2C1 C1D1 D1E1 E1E2 E2E3 E3E4 E4D4" />
    </vehicle>
    <vehicle id="car2555" type="car" depart="1533.00" departLane="best" departSpeed="max">
        <route edges="D0D1 D1C1 C1B1 B1A1 A1A0 A0bottom0" />
    </vehicle>
    <vehicle id="car2556" type="car" depart="1533.60" departLane="best" departSpeed="max">
        <route edges="left3A3 A3A2 A2A1 A1left1" />
    </vehicle>
    <vehicle id="car2557" type="car" depart="1534.20" departLane="best" departSpeed="max">
        <route edges="bottom2C0 C0C1 C1C2 C2C3 C3B3 B3A3 A3left3" />
    </vehicle>
    <vehicle id="car2558" type="car" depart="1534.80" departLane="best" departSpeed="max">
        <route edges="D2D1 D1D0 D0bottom3" />
    </vehicle>
    <vehicle id="car2559" type="car" depart="1535.40" departLane="best" departSpeed="max">
        <route edges="top2C4 C4C3 C3D3 D3E3 E3right3" />
    </vehicle>
    <vehicle id="car2560" type="car" depart="1536.00" departLane="best" departSpeed="max">
        <route edges="D4C4 C4B4 B4A4 A4A3 A3A2 A2left2" />
    </vehicle>
    <vehicle id="car2561" type="car" depart="1536.60" departLane="best" departSpeed="max">
        <route edges="right4E4 E4D4 D4C4 C4C3 C3B3 B3B4" />
    </vehicle>
    <vehicle id="car2562" type="car" depart="1537.20" departLane="best" departSpeed="max">
        <route edges="E0D0 D0C0 C0B0 B0bottom1" />
    </vehicle>
    <vehicle id="car2563" type="car" depart="1537.80" departLane="best" departSpeed="max">
        <route edges="D3E3 E3E4 E4top4" />
    </vehicle>
    <vehicle id="car2564" type="car" depart="1538.40" departLane="best" departSpeed="max">
        <route edges="top0A4 A4A3 A3A2 A2A1 A1left1" />
    </vehicle>
    <vehicle id="car2565" type="car" depart="1539.00" departLane="best" departSpeed="max">
        <route edges="right0E0 E0D0 D0C0 C0bottom2" />
    </vehicle>
    <vehicle id="truck171" type="truck_truck" depart="1539.00" departLane="best" departSpeed="max">
        <route edges="C3D3 D3D2 D2D1 D1C1 C1B1 B1A1 A1A0 A0B0" />
    </vehicle>
    <vehicle id="moto171" type="moto_motorcycle" depart="1539.00" departLane="best" departSpeed="max">
        <route edges="right4E4 E4D4 D4C4 C4B4 B4B3 B3B2 B2B1 B1B0 B0bottom1" />
    </vehicle>
    <vehicle id="car2566" type="car" depart="1539.60" departLane="best" departSpeed="max">
        <route edges="top4E4 E4E3 E3E2 E2E1 E1D1" />
    </vehicle>
    <vehicle id="car2567" type="car" depart="1540.20" departLane="best" departSpeed="max">
        <route edges="top3D4 D4D3 D3D2 D2D1 D1D0 D0C0 C0B0" />
    </vehicle>
    <vehicle id="car2568" type="car" depart="1540.80" departLane="best" departSpeed="max">
        <route edges="top1B4 B4B3 B3B2 B2A2 A2left2" />
    </vehicle>
    <vehicle id="car2569" type="car" depart="1541.40" departLane="best" departSpeed="max">
        <route edges="top0A4 A4B4 B4C4 C4D4 D4E4 E4top4" />
    </vehicle>
    <vehicle id="car2570" type="car" depart="1542.00" departLane="best" departSpeed="max">
        <route edges="A4A3 A3B3 B3C3 C3D3 D3E3 E3E4 E4right4" />
    </vehicle>
    <vehicle id="car2571" type="car" depart="1542.60" departLane="best" departSpeed="max">
        <route edges="right1E1 E1D1 D1C1 C1B1 B1A1 A1left1" />
    </vehicle>
    <vehicle id="car2572" type="car" depart="1543.20" departLane="best" departSpeed="max">
        <route edges="E2E3 E3E4 E4D4 D4C4 C4top2" />
    </vehicle>
    <vehicle id="car2573" type="car" depart="1543.80" departLane="best" departSpeed="max">
        <route edges="left4A4 A4B4 B4C4 C4D4 D4E4 E4E3 E3E2 E2E1 E1E0 E0bottom4" />
    </vehicle>
    <vehicle id="car2574" type="car" depart="1544.40" departLane="best" departSpeed="max">
        <route edges="B3A3 A3left3" />
    </vehicle>
    <vehicle id="car2575" type="car" depart="1545.00" departLane="best" departSpeed="max">
        <route edges="E0E1 E1E2 E2E3 E3E4 E4D4 D4C4 C4top2" />
    </vehicle>
    <vehicle id="bus103" type="bus_bus" depart="1545.00" departLane="best" departSpeed="max">
        <route edges="E4E3 E3E2 E2E1 E1E0 E0D0 D0C0 C0bottom2" />
    </vehicle>
    <vehicle id="car2576" type="car" depart="1545.60" departLane="best" departSpeed="max">
        <route edges="A2B2 B2C2 C2D2 D2E2 E2E1 E1right1" />
    </vehicle>
    <vehicle id="car2577" type="car" depart="1546.20" departLane="best" departSpeed="max">
        <route edges="right4E4 E4D4 D4C4 C4B4 B4B3 B3B2 B2B1 B1B0 B0bottom1" />
    </vehicle>
    <vehicle id="car2578" type="car" depart="1546.80" departLane="best" departSpeed="max">
        <route edges="bottom4E0 E0D0 D0C0 C0bottom2" />
    </vehicle>
    <vehicle id="car2579" type="car" depart="1547.40" departLane="best" departSpeed="max">
        <route edges="C4C3 C3D3 D3E3 E3E4 E4right4" />
    </vehicle>
    <vehicle id="car2580" type="car" depart="1548.00" departLane="best" departSpeed="max">
        <route edges="right4E4 E4D4 D4C4 C4C3 C3C2 C2C1 C1C0" />
    </vehicle>
    <vehicle id="truck172" type="truck_truck" depart="1548.00" departLane="best" departSpeed="max">
        <route edges="D3D2 D2D1 D1D0 D0C0 C0B0 B0A0 A0left0" />
    </vehicle>
    <vehicle id="moto172" type="moto_motorcycle" depart="1548.00" departLane="best" departSpeed="max">
        <route edges="bottom2C0 C0C1 C1B1" />
    </vehicle>
    <vehicle id="car2581" type="car" depart="1548.60" departLane="best" departSpeed="max">
        <route edges="left2A2 A2B2 B2C2 C2D2 D2E2 E2E3 E3D3" />
    </vehicle>
    <vehicle id="car2582" type="car" depart="1549.20" departLane="best" departSpeed="max">
        <route edges="E3D3 D3C3 C3C2 C2B2" />
    </vehicle>
    <vehicle id="car2583" type="car" depart="1549.80" departLane="best" departSpeed="max">
        <route edges="left3A3 A3A4 A4top0" />
    </vehicle>
    <vehicle id="car2584" type="car" depart="1550.40" departLane="best" departSpeed="max">
        <route edges="top4E4 E4E3 E3E2 E2E1 E1D1 D1C1 C1B1 B1A1 A1A0" />
    </vehicle>
    <vehicle id="car2585" type="car" depart="1551.00" departLane="best" departSpeed="max">
        <route edges="right0E0 E0D0 D0C0" />
    </vehicle>
    <vehicle id="car2586" type="car" depart="1551.60" departLane="best" departSpeed="max">
        <route edges="bottom4E0 E0E1 E1E2 E2right2" />
    </vehicle>
    <vehicle id="car2587" type="car" depart="1552.20" departLane="best" departSpeed="max">
        <route edges="left1A1 A1B1 B1C1 C1C0" />
    </vehicle>
    <vehicle id="car2588" type="car" depart="1552.80" departLane="best" departSpeed="max">
        <route edges="bottom2C0 C0C1 C1C2 C2C3 C3C4 C4top2" />
    </vehicle>
    <vehicle id="car2589" type="car" depart="1553.40" departLane="best" departSpeed="max">
        <route edges="right4E4 E4D4 D4C4 C4B4 B4B3 B3A3 A3A4" />
    </vehicle>
    <vehicle id="car2590" type="car" depart="1554.00" departLane="best" departSpeed="max">
        <route edges="A3B3 B3B2 B2B1 B1B0" />
    </vehicle>
    <vehicle id="car2591" type="car" depart="1554.60" departLane="best" departSpeed="max">
        <route edges="top0A4 A4A3 A3A2 A2left2" />
    </vehicle>
    <vehicle id="car2592" type="car" depart="1555.20" departLane="best" departSpeed="max">
        <route edges="B4B3 B3B2 B2B1 B1C1 C1C0 C0B0 B0B1" />
    </vehicle>
    <vehicle id="car2593" type="car" depart="1555.80" departLane="best" departSpeed="max">
        <route edges="D4C4 C4B4 B4B3 B3B2 B2B1 B1B0 B0bottom1" />
    </vehicle>
    <vehicle id="car2594" type="car" depart="1556.40" departLane="best" departSpeed="max">
        <route edges="bottom3D0 D0D1 D1D2 D2D3 D3E3 E3E4 E4D4" />
    </vehicle>
    <vehicle id="car2595" type="car" depart="1557.00" departLane="best" departSpeed="max">
        <route edges="bottom2C0 C0D0 D0E0 E0bottom4" />
    </vehicle>
    <vehicle id="truck173" type="truck_truck" depart="1557.00" departLane="best" departSpeed="max">
        <route edges="top2C4 C4C3 C3C2 C2D2" />
    </vehicle>
    <vehicle id="moto173" type="moto_motorcycle" depart="1557.00" departLane="best" departSpeed="max">
        <route edges="top2C4 C4B4 B4A4 A4left4" />
    </vehicle>
    <vehicle id="car2596" type="car" depart="1557.60" departLane="best" departSpeed="max">
        <route edges="C0C1 C1B1 B1A1 A1left1" />
    </vehicle>
    <vehicle id="car2597" type="car" depart="1558.20" departLane="best" departSpeed="max">
        <route edges="right1E1 E1D1 D1D2 D2D3 D3D4 D4C4 C4C3" />
    </vehicle>
    <vehicle id="car2598" type="car" depart="1558.80" departLane="best" departSpeed="max">
        <route edges="top0A4 A4A3 A3A2 A2A1 A1B1 B1C1 C1D1 D1E1 E1right1" />
    </vehicle>
    <vehicle id="car2599" type="car" depart="1559.40" departLane="best" departSpeed="max">
        <route edges="left3A3 A3B3 B3B2 B2B1 B1B0 B0bottom1" />
    </vehicle>
    <vehicle id="car2600" type="car" depart="1560.00" departLane="best" departSpeed="max">
        <route edges="left3A3 A3B3 B3C3 C3D3 D3E3" />
    </vehicle>
    <vehicle id="bus104" type="bus_bus" depart="1560.00" departLane="best" departSpeed="max">
        <route edges="bottom0A0 A0A1 A1B1 B1C1 C1D1 D1D2 D2C2" />
    </vehicle>
    <vehicle id="car2601" type="car" depart="1560.60" departLane="best" departSpeed="max">
        <route edges="right3E3 E3D3 D3C3 C3B3 B3A3 A3A2 A2A1 A1A0 A0bottom0" />
    </vehicle>
    <vehicle id="car2602" type="car" depart="1561.20" departLane="best" departSpeed="max">
        <route edges="bottom2C0 C0C1 C1C2 C2B2 B2B3 B3C3" />
    </vehicle>
    <vehicle id="car2603" type="car" depart="1561.80" departLane="best" departSpeed="max">
        <route edges="bottom1B0 B0A0 A0A1 A1A2 A2B2 B2B1" />
    </vehicle>
    <vehicle id="car2604" type="car" depart="1562.40" departLane="best" departSpeed="max">
        <route edges="top1B4 B4B3 B3B2 B2B1 B1A1 A1left1" />
    </vehicle>
    <vehicle id="car2605" type="car" depart="1563.00" departLane="best" departSpeed="max">
        <route edges="B3C3 C3C4 C4B4 B4A4 A4left4" />
    </vehicle>
    <vehicle id="car2606" type="car" depart="1563.60" departLane="best" departSpeed="max">
        <route edges="C0D0 D0D1 D1D2 D2D3 D3E3 E3E2" />
    </vehicle>
    <vehicle id="car2607" type="car" depart="1564.20" departLane="best" departSpeed="max">
        <route edges="left1A1 A1B1 B1C1 C1D1 D1E1 E1right1" />
    </vehicle>
    <vehicle id="car2608" type="car" depart="1564.80" departLane="best" departSpeed="max">
        <route edges="bottom2C0 C0C1 C1C2 C2C3 C3D3" />
    </vehicle>
    <vehicle id="car2609" type="car" depart="1565.40" departLane="best" departSpeed="max">
        <route edges="B2A2 A2A1 A1A0 A0B0 B0C0 C0bottom2" />
    </vehicle>
    <vehicle id="car2610" type="car" depart="1566.00" departLane="best" departSpeed="max">
        <route edges="B0A0 A0A1 A1B1 B1C1 C1D1 D1E1 E1right1" />
    </vehicle>
    <vehicle id="truck174" type="truck_truck" depart="1566.00" departLane="best" departSpeed="max">
        <route edges="A2A1 A1A0 A0B0 B0C0 C0D0 D0E0 E0bottom4" />
    </vehicle>
    <vehicle id="moto174" type="moto_motorcycle" depart="1566.00" departLane="best" departSpeed="max">
        <route edges="left4A4 A4B4 B4C4 C4C3 C3D3 D3D4" />
    </vehicle>
    <vehicle id="car2611" type="car" depart="1566.60" departLane="best" departSpeed="max">
        <route edges="top2C4 C4C3 C3C2 C2D2 D2D1 D1C1 C1C2" />
    </vehicle>
    <vehicle id="car2612" type="car" depart="1567.20" departLane="best" departSpeed="max">
        <route edges="D2C2 C2C3 C3B3 B3B2" />
    </vehicle>
    <vehicle id="car2613" type="car" depart="1567.80" departLane="best" departSpeed="max">
        <route edges="right3E3 E3D3" />
    </vehicle>
    <vehicle id="car2614" type="car" depart="1568.40" departLane="best" departSpeed="max">
        <route edges="left0A0 A0B0 B0C0 C0D0 D0E0 E0bottom4" />
    </vehicle>
    <vehicle id="car2615" type="car" depart="1569.00" departLane="best" departSpeed="max">
        <route edges="D3D2 D2C2 C2C3 C3C4 C4D4 D4top3" />
    </vehicle>
    <vehicle id="car2616" type="car" depart="1569.60" departLane="best" departSpeed="max">
        <route edges="A2A1 A1B1 B1C1 C1D1 D1E1 E1E2" />
    </vehicle>
    <vehicle id="car2617" type="car" depart="1570.20" departLane="best" departSpeed="max">
        <route edges="C2C3 C3D3 D3D2 D2E2 E2E3" />
    </vehicle>
    <vehicle id="car2618" type="car" depart="1570.80" departLane="best" departSpeed="max">
        <route edges="B3B2 B2A2 A2A3 A3A4 A4left4" />
    </vehicle>
    <vehicle id="car2619" type="car" depart="1571.40" departLane="best" departSpeed="max">
        <route edges="B2B3 B3A3 A3A2 A2left2" />
    </vehicle>
    <vehicle id="car2620" type="car" depart="1572.00" departLane="best" departSpeed="max">
        <route edges="B0B1 B1B2 B2B3 B3C3 C3D3 D3D4 D4C4" />
    </vehicle>
    <vehicle id="car2621" type="car" depart="1572.60" departLane="best" departSpeed="max">
        <route edges="right2E2 E2D2 D2C2 C2B2 B2B1 B1A1 A1A2" />
    </vehicle>
    <vehicle id="car2622" type="car" depart="1573.20" departLane="best" departSpeed="max">
        <route edges="right1E1 E1E0 E0bottom4" />
    </vehicle>
    <vehicle id="car2623" type="car" depart="1573.80" departLane="best" departSpeed="max">
        <route edges="right2E2 E2D2 D2C2 C2C3 C3B3" />
    </vehicle>
    <vehicle id="car2624" type="car" depart="1574.40" departLane="best" departSpeed="max">
        <route edges="C3D3 D3D2 D2D1 D1D0 D0C0 C0B0 B0A0 A0left0" />
    </vehicle>
    <vehicle id="car2625" type="car" depart="1575.00" departLane="best" departSpeed="max">
        <route edges="left3A3 A3B3 B3C3 C3D3 D3E3 E3E2 E2E1 E1E0 E0bottom4" />
    </vehicle>
    <vehicle id="bus105" type="bus_bus" depart="1575.00" departLane="best" departSpeed="max">
        <route edges="B1C1 C1C2 C2C3 C3D3 D3D2" />
    </vehicle>
    <vehicle id="truck175" type="truck_truck" depart="1575.00" departLane="best" departSpeed="max">
        <route edges="C3B3 B3B2 B2C2 C2D2 D2E2 E2right2" />
    </vehicle>
    <vehicle id="moto175" type="moto_motorcycle" depart="1575.00" departLane="best" departSpeed="max">
        <route edges="B2C2 C2C1 C1C0 C0B0 B0bottom1" />
    </vehicle>
    <vehicle id="car2626" type="car" depart="1575.60" departLane="best" departSpeed="max">
        <route edges="C1C2 C2C3 C3D3 D3E3 E3E4" />
    </vehicle>
    <vehicle id="car2627" type="car" depart="1576.20" departLane="best" departSpeed="max">
        <route edges="C0D0 D0D1 D1C1 C1B1 B1B2 B2C2" />
    </vehicle>
    <vehicle id="car2628" type="car" depart="1576.80" departLane="best" departSpeed="max">
        <route edges="B1A1 A1A2 A2A3 A3B3 B3C3 C3D3 D3E3 E3E2 E2D2" />
    </vehicle>
    <vehicle id="car2629" type="car" depart="1577.40" departLane="best" departSpeed="max">
        <route edges="top2C4 C4D4 D4E4 E4right4" />
    </vehicle>
    <vehicle id="car2630" type="car" depart="1578.00" departLane="best" departSpeed="max">
        <route edges="D3D4 D4C4 C4B4 B4A4 A4A3 A3A2" />
    </vehicle>
    <vehicle id="car2631" type="car" depart="1578.60" departLane="best" departSpeed="max">
        <route edges="bottom2C0 C0C1 C1C2 C2C3 C3C4 C4D4 D4top3" />
    </vehicle>
    <vehicle id="car2632" type="car" depart="1579.20" departLane="best" departSpeed="max">
        <route edges="C3C2 C2B2 B2B3 B3B4 B4C4 C4top2" />
    </vehicle>
    <vehicle id="car2633" type="car" depart="1579.80" departLane="best" departSpeed="max">
        <route edges="A1A0 A0B0 B0B1 B1B2 B2B3 B3B4 B4A4 A4left4" />
    </vehicle>
    <vehicle id="car2634" type="car" depart="1580.40" departLane="best" departSpeed="max">
        <route edges="top4E4 E4E3 E3E2 E2E1 E1D1 D1C1 C1B1 B1A1 A1left1" />
    </vehicle>
    <vehicle id="car2635" type="car" depart="1581.00" departLane="best" departSpeed="max">
        <route edges="left4A4 A4B4 B4B3 B3B2" />
    </vehicle>
    <vehicle id="car2636" type="car" depart="1581.60" departLane="best" departSpeed="max">
        <route edges="left0A0 A0B0 B0C0 C0bottom2" />
    </vehicle>
    <vehicle id="car2637" type="car" depart="1582.20" departLane="best" departSpeed="max">
        <route edges="top3D4 D4D3 D3C3 C3B3 B3A3 A3left3" />
    </vehicle>
    <vehicle id="car2638" type="car" depart="1582.80" departLane="best" departSpeed="max">
        <route edges="D3E3 E3E4 E4D4 D4C4 C4B4 B4A4" />
    </vehicle>
    <vehicle id="car2639" type="car" depart="1583.40" departLane="best" departSpeed="max">
        <route edges="C2B2 B2A2 A2A3 A3A4 A4left4" />
    </vehicle>
    <vehicle id="car2640" type="car" depart="1584.00" departLane="best" departSpeed="max">
        <route edges="B2A2 A2A3 A3A4 A4B4 B4C4 C4D4 D4E4 E4top4" />
    </vehicle>
    <vehicle id="truck176" type="truck_truck" depart="1584.00" departLane="best" departSpeed="max">
        <route edges="D4E4 E4E3 E3E2 E2E1 E1right1" />
    </vehicle>
    <vehicle id="moto176" type="moto_motorcycle" depart="1584.00" departLane="best" departSpeed="max">
        <route edges="B2A2 A2A3 A3A4 A4B4 B4C4 C4D4 D4top3" />
    </vehicle>
    <vehicle id="car2641" type="car" depart="1584.60" departLane="best" departSpeed="max">
        <route edges="B2B3 B3A3 A3A2 A2A1 A1left1" />
    </vehicle>
    <vehicle id="car2642" type="car" depart="1585.20" departLane="best" departSpeed="max">
        <route edges="B3A3 A3A2 A2A1 A1A0 A0B0 B0C0 C0D0 D0E0 E0bottom4" />
    </vehicle>
    <vehicle id="car2643" type="car" depart="1585.80" departLane="best" departSpeed="max">
        <route edges="left4A4 A4B4 B4C4 C4top2" />
    </vehicle>
    <vehicle id="car2644" type="car" depart="1586.40" departLane="best" departSpeed="max">
        <route edges="A2B2 B2B1 B1C1" />
    </vehicle>
    <vehicle id="car2645" type="car" depart="1587.00" departLane="best" departSpeed="max">
        <route edges="B2A2 A2A1 A1A0 A0B0 B0bottom1" />
    </vehicle>
    <vehicle id="car2646" type="car" depart="1587.60" departLane="best" departSpeed="max">
        <route edges="top4E4 E4E3 E3E2 E2E1 E1E0 E0D0 D0C0 C0bottom2" />
    </vehicle>
    <vehicle id="car2647" type="car" depart="1588.20" departLane="best" departSpeed="max">
        <route edges="bottom3D0 D0C0 C0B0 B0bottom1" />
    </vehicle>
    <vehicle id="car2648" type="car" depart="1588.80" departLane="best" departSpeed="max">
        <route edges="right4E4 E4D4 D4C4 C4B4 B4A4 A4A3 A3left3" />
    </vehicle>
    <vehicle id="car2649" type="car" depart="1589.40" departLane="best" departSpeed="max">
        <route edges="A4B4 B4C4 C4D4 D4E4 E4E3 E3E2 E2E1 E1right1" />
    </vehicle>
    <vehicle id="car2650" type="car" depart="1590.00" departLane="best" departSpeed="max">
        <route edges="bottom1B0 B0B1 B1B2 B2B3 B3C3 C3D3 D3D4" />
    </vehicle>
    <vehicle id="bus106" type="bus_bus" depart="1590.00" departLane="best" departSpeed="max">
        <route edges="bottom1B0 B0B1 B1C1 C1D1 D1E1 E1right1" />
    </vehicle>
    <vehicle id="car2651" type="car" depart="1590.60" departLane="best" departSpeed="max">
        <route edges="C0C1 C1C2 C2C3 C3C4 C4D4 D4E4 E4top4" />
    </vehicle>
    <vehicle id="car2652" type="car" depart="1591.20" departLane="best" departSpeed="max">
        <route edges="bottom1B0 B0B1 B1A1 A1left1" />
    </vehicle>
    <vehicle id="car2653" type="car" depart="1591.80" departLane="best" departSpeed="max">
        <route edges="B0C0 C0C1 C1C2 C2B2 B2A2 A2left2" />
    </vehicle>
    <vehicle id="car2654" type="car" depart="1592.40" departLane="best" departSpeed="max">
        <route edges="E2D2 D2D1 D1D0 D0E0" />
    </vehicle>
    <vehicle id="car2655" type="car" depart="1593.00" departLane="best" departSpeed="max">
        <route edges="B1B2 B2B3 B3C3 C3D3 D3E3 E3right3" />
    </vehicle>
    <vehicle id="truck177" type="truck_truck" depart="1593.00" departLane="best" departSpeed="max">
        <route edges="top2C4 C4D4 D4E4 E4right4" />
    </vehicle>
    <vehicle id="moto177" type="moto_motorcycle" depart="1593.00" departLane="best" departSpeed="max">
        <route edges="bottom1B0 B0B1 B1A1 A1left1" />
    </vehicle>
    <vehicle id="car2656" type="car" depart="1593.60" departLane="best" departSpeed="max">
        <route edges="top4E4 E4E3 E3E2 E2E1 E1E0 E0D0 D0C0 C0B0 B0A0 A0left0" />
    </vehicle>
    <vehicle id="car2657" type="car" depart="1594.20" departLane="best" departSpeed="max">
        <route edges="top4E4 E4E3 E3E2 E2D2 D2C2 C2B2 B2A2" />
    </vehicle>
    <vehicle id="car2658" type="car" depart="1594.80" departLane="best" departSpeed="max">
        <route edges="left0A0 A0B0 B0C0 C0D0 D0E0 E0E1 E1E2 E2E3 E3E4 E4top4" />
    </vehicle>
    <vehicle id="car2659" type="car" depart="1595.40" departLane="best" departSpeed="max">
        <route edges="B2B3 B3C3 C3D3 D3E3 E3E2 E2E1 E1right1" />
    </vehicle>
    <vehicle id="car2660" type="car" depart="1596.00" departLane="best" departSpeed="max">
        <route edges="right0E0 E0D0 D0C0 C0C1 C1B1 B1B0 B0C0" />
    </vehicle>
    <vehicle id="car2661" type="car" depart="1596.60" departLane="best" departSpeed="max">
        <route edges="left4A4 A4B4 B4C4 C4D4 D4D3 D3D2 D2D1 D1D0 D0C0" />
    </vehicle>
    <vehicle id="car2662" type="car" depart="1597.20" departLane="best" departSpeed="max">
        <route edges="D0C0 C0C1 C1D1 D1E1 E1E0 E0right0" />
    </vehicle>
    <vehicle id="car2663" type="car" depart="1597.80" departLane="best" departSpeed="max">
        <route edges="left2A2 A2B2 B2B3 B3B4 B4top1" />
    </vehicle>
    <vehicle id="car2664" type="car" depart="1598.40" departLane="best" departSpeed="max">
        <route edges="bottom1B0 B0C0 C0D0 D0bottom3" />
    </vehicle>
    <vehicle id="car2665" type="car" depart="1599.00" departLane="best" departSpeed="max">
        <route edges="B1C1 C1C2 C2C3 C3C4 C4B4 B4A4 A4top0" />
    </vehicle>
    <vehicle id="car2666" type="car" depart="1599.60" departLane="best" departSpeed="max">
        <route edges="bottom1B0 B0B1 B1C1 C1D1 D1D0" />
    </vehicle>
    <vehicle id="car2667" type="car" depart="1600.20" departLane="best" departSpeed="max">
        <route edges="B3A3 A3A2 A2A1 A1left1" />
    </vehicle>
    <vehicle id="car2668" type="car" depart="1600.80" departLane="best" departSpeed="max">
        <route edges="A3A4 A4B4 B4B3 B3B2 B2B1 B1A1 A1A0" />
    </vehicle>
    <vehicle id="car2669" type="car" depart="1601.40" departLane="best" departSpeed="max">
        <route edges="left3A3 A3B3 B3C3 C3D3 D3E3 E3E4 E4right4" />
    </vehicle>
    <vehicle id="car2670" type="car" depart="1602.00" departLane="best" departSpeed="max">
        <route edges="E0E1 E1E2 E2E3 E3D3 D3D4" />
    </vehicle>
    <vehicle id="truck178" type="truck_truck" depart="1602.00" departLane="best" departSpeed="max">
        <route edges="C1D1 D1D2 D2C2 C2B2 B2B3 B3C3" />
    </vehicle>
    <vehicle id="moto178" type="moto_motorcycle" depart="1602.00" departLane="best" departSpeed="max">
        <route edges="right4E4 E4D4 D4C4 C4C3" />
    </vehicle>
    <vehicle id="car2671" type="car" depart="1602.60" departLane="best" departSpeed="max">
        <route edges="B3C3 C3D3 D3D2 D2D1 D1D0 D0bottom3" />
    </vehicle>
    <vehicle id="car2672" type="car" depart="1603.20" departLane="best" departSpeed="max">
        <route edges="right1E1 E1E0 E0bottom4" />
    </vehicle>
    <vehicle id="car2673" type="car" depart="1603.80" departLane="best" departSpeed="max">
        <route edges="right2E2 E2D2 D2C2 C2B2 B2B3 B3B4 B4A4 A4A3" />
    </vehicle>
    <vehicle id="car2674" type="car" depart="1604.40" departLane="best" departSpeed="max">
        <route edges="left2A2 A2A3 A3B3 B3C3 C3C2 C2B2" />
    </vehicle>
    <vehicle id="car2675" type="car" depart="1605.00" departLane="best" departSpeed="max">
        <route edges="C4C3 C3C2 C2B2 B2B1" />
    </vehicle>
    <vehicle id="bus107" type="bus_bus" depart="1605.00" departLane="best" departSpeed="max">
        <route edges="D0E0 E0E1 E1E2 E2E3 E3D3 D3C3" />
    </vehicle>
    <vehicle id="car2676" type="car" depart="1605.60" departLane="best" departSpeed="max">
        <route edges="right4E4 E4E3 E3D3 D3C3 C3C4 C4D4" />
    </vehicle>
    <vehicle id="car2677" type="car" depart="1606.20" departLane="best" departSpeed="max">
        <route edges="top3D4 D4D3 D3D2 D2D1 D1D0 D0C0 C0B0 B0A0 A0bottom0" />
    </vehicle>
    <vehicle id="car2678" type="car" depart="1606.80" departLane="best" departSpeed="max">
        <route edges="E1D1 D1C1 C1B1 B1A1" />
    </vehicle>
    <vehicle id="car2679" type="car" depart="1607.40" departLane="best" departSpeed="max">
        <route edges="E0D0 D0C0 C0bottom2" />
    </vehicle>
    <vehicle id="car2680" type="car" depart="1608.00" departLane="best" departSpeed="max">
        <route edges="A2A1 A1B1 B1C1 C1C2 C2C3 C3C4 C4top2" />
    </vehicle>
    <vehicle id="car2681" type="car" depart="1608.60" departLane="best" departSpeed="max">
        <route edges="right4E4 E4D4 D4C4 C4B4 B4B3 B3B2 B2B1 B1B0 B0bottom1" />
    </vehicle>
    <vehicle id="car2682" type="car" depart="1609.20" departLane="best" departSpeed="max">
        <route edges="left4A4 A4B4 B4C4 C4C3 C3C2 C2B2" />
    </vehicle>
    <vehicle id="car2683" type="car" depart="1609.80" departLane="best" departSpeed="max">
        <route edges="B3A3 A3A4 A4B4 B4C4 C4D4 D4top3" />
    </vehicle>
    <vehicle id="car2684" type="car" depart="1610.40" departLane="best" departSpeed="max">
        <route edges="bottom1B0 B0B1 B1A1 A1left1" />
    </vehicle>
    <vehicle id="car2685" type="car" depart="1611.00" departLane="best" departSpeed="max">
        <route edges="left3A3 A3B3 B3C3 C3C2 C2D2 D2D3" />
    </vehicle>
    <vehicle id="truck179" type="truck_truck" depart="1611.00" departLane="best" departSpeed="max">
        <route edges="right4E4 E4D4 D4D3 D3D2 D2D1 D1E1 E1E2" />
    </vehicle>
    <vehicle id="moto179" type="moto_motorcycle" depart="1611.00" departLane="best" departSpeed="max">
        <route edges="left2A2 A2A3 A3A4 A4top0" />
    </vehicle>
    <vehicle id="car2686" type="car" depart="1611.60" departLane="best" departSpeed="max">
        <route edges="left3A3 A3B3 B3C3 C3C4 C4top2" />
    </vehicle>
    <vehicle id="car2687" type="car" depart="1612.20" departLane="best" departSpeed="max">
        <route edges="bottom1B0 B0B1 B1B2 B2C2 C2D2 D2E2 E2E1" />
    </vehicle>
    <vehicle id="car2688" type="car" depart="1612.80" departLane="best" departSpeed="max">
        <route edges="bottom2C0 C0C1 C1C2 C2C3 C3B3 B3B4 B4C4" />
    </vehicle>
    <vehicle id="car2689" type="car" depart="1613.40" departLane="best" departSpeed="max">
        <route edges="bottom1B0 B0B1 B1B2 B2B3 B3B4 B4C4 C4D4 D4E4 E4right4" />
    </vehicle>
    <vehicle id="car2690" type="car" depart="1614.00" departLane="best" departSpeed="max">
        <route edges="left1A1 A1A2 A2B2 B2C2" />
    </vehicle>
    <vehicle id="car2691" type="car" depart="1614.60" departLane="best" departSpeed="max">
        <route edges="top4E4 E4E3 E3E2 E2E1 E1D1 D1C1 C1B1 B1B0" />
    </vehicle>
    <vehicle id="car2692" type="car" depart="1615.20" departLane="best" departSpeed="max">
        <route edges="A2A1 A1A0 A0left0" />
    </vehicle>
    <vehicle id="car2693" type="car" depart="1615.80" departLane="best" departSpeed="max">
        <route edges="right4E4 E4D4 D4C4 C4C3 C3C2 C2B2 B2B3" />
    </vehicle>
    <vehicle id="car2694" type="car" depart="1616.40" departLane="best" departSpeed="max">
        <route edges="right0E0 E0D0 D0C0 C0B0 B0A0 A0bottom0" />
    </vehicle>
    <vehicle id="car2695" type="car" depart="1617.00" departLane="best" departSpeed="max">
        <route edges="top1B4 B4B3 B3B2 B2B1" />
    </vehicle>
    <vehicle id="car2696" type="car" depart="1617.60" departLane="best" departSpeed="max">
        <route edges="B1B0 B0A0 A0A1 A1A2 A2B2 B2B3" />
    </vehicle>
    <vehicle id="car2697" type="car" depart="1618.20" departLane="best" departSpeed="max">
        <route edges="D4C4 C4B4 B4B3 B3B2 B2C2" />
    </vehicle>
    <vehicle id="car2698" type="car" depart="1618.80" departLane="best" departSpeed="max">
        <route edges="left2A2 A2A3 A3A4 A4top0" />
    </vehicle>
    <vehicle id="car2699" type="car" depart="1619.40" departLane="best" departSpeed="max">
        <route edges="left2A2 A2B2 B2C2 C2D2 D2D1 D1D0 D0E0" />
    </vehicle>
    <vehicle id="car2700" type="car" depart="1620.00" departLane="best" departSpeed="max">
        <route edges="top1B4 B4B3 B3B2 B2B1 B1B0 B0A0 A0left0" />
    </vehicle>
    <vehicle id="bus108" type="bus_bus" depart="1620.00" departLane="best" departSpeed="max">
        <route edges="C1D1 D1D2 D2D3 D3C3 C3C4 C4D4 D4D3" />
    </vehicle>
    <vehicle id="truck180" type="truck_truck" depart="1620.00" departLane="best" departSpeed="max">
        <route edges="top2C4 C4C3 C3C2 C2B2 B2A2 A2A1 A1B1" />
    </vehicle>
    <vehicle id="moto180" type="moto_motorcycle" depart="1620.00" departLane="best" departSpeed="max">
        <route edges="top4E4 E4E3 E3E2 E2E1 E1D1 D1C1 C1B1 B1A1 A1A0" />
    </vehicle>
    <vehicle id="car2701" type="car" depart="1620.60" departLane="best" departSpeed="max">
        <route edges="D1D2 D2C2 C2B2 B2A2" />
    </vehicle>
    <vehicle id="car2702" type="car" depart="1621.20" departLane="best" departSpeed="max">
        <route edges="bottom0A0 A0A1 A1A2 A2B2 B2C2 C2D2 D2E2 E2right2" />
    </vehicle>
    <vehicle id="car2703" type="car" depart="1621.80" departLane="best" departSpeed="max">
        <route edges="bottom4E0 E0E1 E1E2 E2E3 E3E4" />
    </vehicle>
    <vehicle id="car2704" type="car" depart="1622.40" departLane="best" departSpeed="max">
        <route edges="left0A0 A0B0 B0C0 C0D0 D0E0 E0E1 E1E2 E2E3 E3E4 E4top4" />
    </vehicle>
    <vehicle id="car2705" type="car" depart="1623.00" departLane="best" departSpeed="max">
        <route edges="E0D0 D0C0 C0B0 B0B1 B1B2 B2B3 B3B4 B4C4" />
    </vehicle>
    <vehicle id="car2706" type="car" depart="1623.60" departLane="best" departSpeed="max">
        <route edges="B1B2 B2B3 B3C3 C3D3 D3D2" />
    </vehicle>
    <vehicle id="car2707" type="car" depart="1624.20" departLane="best" departSpeed="max">
        <route edges="right1E1 E1D1 D1C1 C1C2 C2B2 B2B1" />
    </vehicle>
    <vehicle id="car2708" type="car" depart="1624.80" departLane="best" departSpeed="max">
        <route edges="left1A1 A1A2 A2A3 A3B3 B3B2" />
    </vehicle>
    <vehicle id="car2709" type="car" depart="1625.40" departLane="best" departSpeed="max">
        <route edges="E4D4 D4C4 C4C3 C3C2 C2C1" />
    </vehicle>
    <vehicle id="car2710" type="car" depart="1626.00" departLane="best" departSpeed="max">
        <route edges="right4E4 E4E3 E3E2 E2E1 E1E0 E0right0" />
    </vehicle>
    <vehicle id="car2711" type="car" depart="1626.60" departLane="best" departSpeed="max">
        <route edges="right4E4 E4D4 D4C4 C4B4" />
    </vehicle>
    <vehicle id="car2712" type="car" depart="1627.20" departLane="best" departSpeed="max">
        <route edges="D0E0 E0E1 E1D1 D1C1 C1B1 B1A1 A1A0 A0left0" />
    </vehicle>
    <vehicle id="car2713" type="car" depart="1627.80" departLane="best" departSpeed="max">
        <route edges="top4E4 E4D4 D4C4 C4B4 B4top1" />
    </vehicle>
    <vehicle id="car2714" type="car" depart="1628.40" departLane="best" departSpeed="max">
        <route edges="C2C3 C3D3 D3D2 D2D1 D1D0 D0E0 E0E1" />
    </vehicle>
    <vehicle id="car2715" type="car" depart="1629.00" departLane="best" departSpeed="max">
        <route edges="B1A1 A1A2 A2B2 B2C2 C2D2 D2E2 E2E1 E1right1" />
    </vehicle>
    <vehicle id="truck181" type="truck_truck" depart="1629.00" departLane="best" departSpeed="max">
        <route edges="A2A3 A3A4 A4B4 B4top1" />
    </vehicle>
    <vehicle id="moto181" type="moto_motorcycle" depart="1629.00" departLane="best" departSpeed="max">
        <route edges="A3A2 A2B2 B2B3 B3B4 B4C4" />
    </vehicle>
    <vehicle id="car2716" type="car" depart="1629.60" departLane="best" departSpeed="max">
        <route edges="A4B4 B4C4 C4D4 D4E4 E4E3 E3E2 E2E1 E1D1" />
    </vehicle>
    <vehicle id="car2717" type="car" depart="1630.20" departLane="best" departSpeed="max">
        <route edges="bottom1B0 B0B1 B1B2 B2B3 B3A3 A3A4 A4B4" />
    </vehicle>
    <vehicle id="car2718" type="car" depart="1630.80" departLane="best" departSpeed="max">
        <route edges="right2E2 E2D2 D2D1" />
    </vehicle>
    <vehicle id="car2719" type="car" depart="1631.40" departLane="best" departSpeed="max">
        <route edges="E3E4 E4D4 D4C4 C4C3" />
    </vehicle>
    <vehicle id="car2720" type="car" depart="1632.00" departLane="best" departSpeed="max">
        <route edges="C1C2 C2C3 C3C4 C4B4 B4top1" />
    </vehicle>
    <vehicle id="car2721" type="car" depart="1632.60" departLane="best" departSpeed="max">
        <route edges="left1A1 A1B1 B1C1 C1C0 C0bottom2" />
    </vehicle>
    <vehicle id="car2722" type="car" depart="1633.20" departLane="best" departSpeed="max">
        <route edges="right1E1 E1D1 D1C1 C1B1 B1A1 A1A2 A2A3 A3left3" />
    </vehicle>
    <vehicle id="car2723" type="car" depart="1633.80" departLane="best" departSpeed="max">
        <route edges="A1A2 A2A3 A3A4 A4B4 B4C4 C4D4 D4E4" />
    </vehicle>
    <vehicle id="car2724" type="car" depart="1634.40" departLane="best" departSpeed="max">
        <route edges="top0A4 A4B4 B4C4 C4top2" />
    </vehicle>
    <vehicle id="car2725" type="car" depart="1635.00" departLane="best" departSpeed="max">
        <route edges="C2B2 B2B3 B3B4 B4C4 C4D4 D4E4 E4right4" />
    </vehicle>
    <vehicle id="bus109" type="bus_bus" depart="1635.00" departLane="best" departSpeed="max">
        <route edges="left3A3 A3A4 A4B4 B4C4 C4C3" />
    </vehicle>
    <vehicle id="car2726" type="car" depart="1635.60" departLane="best" departSpeed="max">
        <route edges="right0E0 E0D0 D0C0 C0C1 C1B1" />
    </vehicle>
    <vehicle id="car2727" type="car" depart="1636.20" departLane="best" departSpeed="max">
        <route edges="top2C4 C4C3 C3D3" />
    </vehicle>
    <vehicle id="car2728" type="car" depart="1636.80" departLane="best" departSpeed="max">
        <route edges="left1A1 A1B1 B1C1 C1D1 D1E1 E1E0 E0bottom4" />
    </vehicle>
    <vehicle id="car2729" type="car" depart="1637.40" departLane="best" departSpeed="max">
        <route edges="E4D4 D4C4 C4top2" />
    </vehicle>
    <vehicle id="car2730" type="car" depart="1638.00" departLane="best" departSpeed="max">
        <route edges="left1A1 A1B1 B1C1 C1C2 C2C3 C3C4" />
    </vehicle>
    <vehicle id="truck182" type="truck_truck" depart="1638.00" departLane="best" departSpeed="max">
        <route edges="E2E3 E3D3 D3D4" />
    </vehicle>
    <vehicle id="moto182" type="moto_motorcycle" depart="1638.00" departLane="best" departSpeed="max">
        <route edges="B3A3 A3A2 A2left2" />
    </vehicle>
    <vehicle id="car2731" type="car" depart="1638.60" departLane="best" departSpeed="max">
        <route edges="D4D3 D3D2 D2C2 C2B2 B2A2 A2left2" />
    </vehicle>
    <vehicle id="car2732" type="car" depart="1639.20" departLane="best" departSpeed="max">
        <route edges="B3C3 C3D3 D3E3" />
    </vehicle>
    <vehicle id="car2733" type="car" depart="1639.80" departLane="best" departSpeed="max">
        <route edges="D2D1 D1E1 E1right1" />
    </vehicle>
    <vehicle id="car2734" type="car" depart="1640.40" departLane="best" departSpeed="max">
        <route edges="left2A2 A2A3 A3A4 A4top0" />
    </vehicle>
    <vehicle id="car2735" type="car" depart="1641.00" departLane="best" departSpeed="max">
        <route edges="left0A0 A0B0 B0B1 B1B2 B2B3 B3B4 B4top1" />
    </vehicle>
    <vehicle id="car2736" type="car" depart="1641.60" departLane="best" departSpeed="max">
        <route edges="B2A2 A2A3 A3left3" />
    </vehicle>
    <vehicle id="car2737" type="car" depart="1642.20" departLane="best" departSpeed="max">
        <route edges="C3C4 C4D4 D4E4 E4E3 E3E2 E2E1 E1right1" />
    </vehicle>
    <vehicle id="car2738" type="car" depart="1642.80" departLane="best" departSpeed="max">
        <route edges="bottom0A0 A0A1 A1A2 A2A3 A3A4 A4B4 B4C4 C4top2" />
    </vehicle>
    <vehicle id="car2739" type="car" depart="1643.40" departLane="best" departSpeed="max">
        <route edges="E4D4 D4D3 D3D2 D2C2" />
    </vehicle>
    <vehicle id="car2740" type="car" depart="1644.00" departLane="best" departSpeed="max">
        <route edges="B3A3 A3A4 A4top0" />
    </vehicle>
    <vehicle id="car2741" type="car" depart="1644.60" departLane="best" departSpeed="max">
        <route edges="right2E2 E2D2 D2D3" />
    </vehicle>
    <vehicle id="car2742" type="car" depart="1645.20" departLane="best" departSpeed="max">
        <route edges="C0B0 B0B1 B1B2 B2C2 C2D2 D2E2 E2E1" />
    </vehicle>
    <vehicle id="car2743" type="car" depart="1645.80" departLane="best" departSpeed="max">
        <route edges="top3D4 D4D3 D3D2 D2C2 C2C1 C1D1" />
    </vehicle>
    <vehicle id="car2744" type="car" depart="1646.40" departLane="best" departSpeed="max">
        <route edges="A1A2 A2B2 B2C2 C2D2 D2E2 E2E3" />
    </vehicle>
    <vehicle id="car2745" type="car" depart="1647.00" departLane="best" departSpeed="max">
        <route edges="B0C0 C0D0 D0bottom3" />
    </vehicle>
    <vehicle id="truck183" type="truck_truck" depart="1647.00" departLane="best" departSpeed="max">
        <route edges="E4E3 E3E2 E2E1 E1right1" />
    </vehicle>
    <vehicle id="moto183" type="moto_motorcycle" depart="1647.00" departLane="best" departSpeed="max">
        <route edges="right1E1 E1D1 D1C1 C1C2 C2C3 C3C4 C4D4" />
    </vehicle>
    <vehicle id="car2746" type="car" depart="1647.60" departLane="best" departSpeed="max">
        <route edges="top0A4 A4A3 A3B3 B3C3 C3D3 D3E3 E3E4" />
    </vehicle>
    <vehicle id="car2747" type="car" depart="1648.20" departLane="best" departSpeed="max">
        <route edges="E2E1 E1D1 D1C1 C1C2 C2C3 C3B3 B3B2" />
    </vehicle>
    <vehicle id="car2748" type="car" depart="1648.80" departLane="best" departSpeed="max">
        <route edges="B3B2 B2A2 A2A1" />
    </vehicle>
    <vehicle id="car2749" type="car" depart="1649.40" departLane="best" departSpeed="max">
        <route edges="right0E0 E0E1 E1E2 E2E3 E3right3" />
    </vehicle>
    <vehicle id="car2750" type="car" depart="1650.00" departLane="best" departSpeed="max">
        <route edges="bottom2C0 C0C1 C1D1 D1E1 E1right1" />
    </vehicle>
    <vehicle id="bus110" type="bus_bus" depart="1650.00" departLane="best" departSpeed="max">
        <route edges="bottom1B0 B0B1 B1B2 B2B3 B3B4 B4C4 C4D4 D4E4 E4right4" />
    </vehicle>
    <vehicle id="car2751" type="car" depart="1650.60" departLane="best" departSpeed="max">
        <route edges="top3D4 D4D3 D3E3 E3right3" />
    </vehicle>
    <vehicle id="car2752" type="car" depart="1651.20" departLane="best" departSpeed="max">
        <route edges="C3D3 D3E3 E3E2 E2right2" />
    </vehicle>
    <vehicle id="car2753" type="car" depart="1651.80" departLane="best" departSpeed="max">
        <route edges="right3E3 E3D3 D3C3 C3B3 B3B2 B2B1 B1C1" />
    </vehicle>
    <vehicle id="car2754" type="car" depart="1652.40" departLane="best" departSpeed="max">
        <route edges="left0A0 A0B0 B0B1 B1B2 B2B3 B3B4 B4C4" />
    </vehicle>
    <vehicle id="car2755" type="car" depart="1653.00" departLane="best" departSpeed="max">
        <route edges="right0E0 E0D0 D0C0 C0B0 B0A0 A0A1 A1A2 A2A3 A3A4 A4left4" />
    </vehicle>
    <vehicle id="car2756" type="car" depart="1653.60" departLane="best" departSpeed="max">
        <route edges="E3E2 E2D2 D2C2 C2B2 B2A2 A2left2" />
    </vehicle>
    <vehicle id="car2757" type="car" depart="1654.20" departLane="best" departSpeed="max">
        <route edges="C0B0 B0B1 B1B2 B2B3 B3B4 B4C4 C4D4 D4E4 E4right4" />
    </vehicle>
    <vehicle id="car2758" type="car" depart="1654.80" departLane="best" departSpeed="max">
        <route edges="E4E3 E3D3 D3C3 C3B3 B3A3 A3A4 A4top0" />
    </vehicle>
    <vehicle id="car2759" type="car" depart="1655.40" departLane="best" departSpeed="max">
        <route edges="left0A0 A0B0 B0C0 C0C1 C1C2 C2B2" />
    </vehicle>
    <vehicle id="car2760" type="car" depart="1656.00" departLane="best" departSpeed="max">
        <route edges="E0D0 D0D1 D1D2 D2D3 D3D4 D4E4 E4right4" />
    </vehicle>
    <vehicle id="truck184" type="truck_truck" depart="1656.00" departLane="best" departSpeed="max">
        <route edges="B3C3 C3D3 D3D2 D2D1 D1D0 D0E0" />
    </vehicle>
    <vehicle id="moto184" type="moto_motorcycle" depart="1656.00" departLane="best" departSpeed="max">
        <route edges="left2A2 A2B2 B2C2 C2D2 D2E2 E2E1 E1E0 E0bottom4" />
    </vehicle>
    <vehicle id="car2761" type="car" depart="1656.60" departLane="best" departSpeed="max">
        <route edges="D2C2 C2C1 C1C0 C0B0" />
    </vehicle>
    <vehicle id="car2762" type="car" depart="1657.20" departLane="best" departSpeed="max">
        <route edges="left3A3 A3B3 B3C3 C3D3 D3E3 E3E4 E4right4" />
    </vehicle>
    <vehicle id="car2763" type="car" depart="1657.80" departLane="best" departSpeed="max">
        <route edges="top0A4 A4A3 A3B3 B3C3 C3D3 D3E3 E3E4 E4D4" />
    </vehicle>
    <vehicle id="car2764" type="car" depart="1658.40" departLane="best" departSpeed="max">
        <route edges="right3E3 E3D3 D3C3 C3B3 B3A3 A3A2 A2A1 A1A0 A0bottom0" />
    </vehicle>
    <vehicle id="car2765" type="car" depart="1659.00" departLane="best" departSpeed="max">
        <route edges="top3D4 D4D3 D3D2 D2D1 D1D0 D0bottom3" />
    </vehicle>
    <vehicle id="car2766" type="car" depart="1659.60" departLane="best" departSpeed="max">
        <route edges="right4E4 E4D4 D4D3 D3D2 D2E2" />
    </vehicle>
    <vehicle id="car2767" type="car" depart="1660.20" departLane="best" departSpeed="max">
        <route edges="right2E2 E2D2 D2C2 C2B2 B2A2 A2A3 A3A4 A4top0" />
    </vehicle>
    <vehicle id="car2768" type="car" depart="1660.80" departLane="best" departSpeed="max">
        <route edges="bottom3D0 D0C0 C0B0 B0bottom1" />
    </vehicle>
    <vehicle id="car2769" type="car" depart="1661.40" departLane="best" departSpeed="max">
        <route edges="top3D4 D4D3 D3C3 C3B3 B3B2" />
    </vehicle>
    <vehicle id="car2770" type="car" depart="1662.00" departLane="best" departSpeed="max">
        <route edges="right3E3 E3D3 D3C3 C3B3 B3B2 B2A2 A2A3" />
    </vehicle>
    <vehicle id="car2771" type="car" depart="1662.60" departLane="best" departSpeed="max">
        <route edges="top0A4 A4A3 A3A2 A2B2 B2C2 C2D2 D2E2 E2E3" />
    </vehicle>
    <vehicle id="car2772" type="car" depart="1663.20" departLane="best" departSpeed="max">
        <route edges="E1D1 D1D2 D2D3 D3E3 E3right3" />
    </vehicle>
    <vehicle id="car2773" type="car" depart="1663.80" departLane="best" departSpeed="max">
        <route edges="E1E0 E0D0 D0D1 D1D2 D2D3 D3D4 D4E4 E4top4" />
    </vehicle>
    <vehicle id="car2774" type="car" depart="1664.40" departLane="best" departSpeed="max">
        <route edges="C3D3 D3D2 D2D1 D1C1 C1B1 B1A1 A1left1" />
    </vehicle>
    <vehicle id="car2775" type="car" depart="1665.00" departLane="best" departSpeed="max">
        <route edges="right3E3 E3D3 D3C3 C3B3 B3A3 A3A4 A4left4" />
    </vehicle>
    <vehicle id="bus111" type="bus_bus" depart="1665.00" departLane="best" departSpeed="max">
        <route edges="D4C4 C4B4 B4A4 A4A3 A3A2 A2A1 A1B1" />
    </vehicle>
    <vehicle id="truck185" type="truck_truck" depart="1665.00" departLane="best" departSpeed="max">
        <route edges="D2C2 C2B2 B2A2" />
    </vehicle>
    <vehicle id="moto185" type="moto_motorcycle" depart="1665.00" departLane="best" departSpeed="max">
        <route edges="B0C0 C0C1 C1C2 C2C3 C3B3 B3A3 A3left3" />
    </vehicle>
    <vehicle id="car2776" type="car" depart="1665.60" departLane="best" departSpeed="max">
        <route edges="C1D1 D1E1 E1E2 E2E3 E3D3" />
    </vehicle>
    <vehicle id="car2777" type="car" depart="1666.20" departLane="best" departSpeed="max">
        <route edges="top1B4 B4B3 B3B2 B2B1 B1C1 C1D1 D1D0" />
    </vehicle>
    <vehicle id="car2778" type="car" depart="1666.80" departLane="best" departSpeed="max">
        <route edges="top0A4 A4A3 A3A2 A2A1 A1A0 A0B0 B0C0 C0D0 D0E0 E0bottom4" />
    </vehicle>
    <vehicle id="car2779" type="car" depart="1667.40" departLane="best" departSpeed="max">
        <route edges="E2E1 E1E0 E0D0 D0C0 C0B0 B0A0 A0bottom0" />
    </vehicle>
    <vehicle id="car2780" type="car" depart="1668.00" departLane="best" departSpeed="max">
        <route edges="top0A4 A4A3 A3A2 A2A1 A1B1 B1C1 C1D1 D1E1 E1right1" />
    </vehicle>
    <vehicle id="car2781" type="car" depart="1668.60" departLane="best" departSpeed="max">
        <route edges="top2C4 C4C3 C3C2 C2C1 C1B1" />
    </vehicle>
    <vehicle id="car2782" type="car" depart="1669.20" departLane="best" departSpeed="max">
        <route edges="left4A4 A4B4 B4C4 C4D4 D4E4 E4E3 E3E2 E2right2" />
    </vehicle>
    <vehicle id="car2783" type="car" depart="1669.80" departLane="best" departSpeed="max">
        <route edges="right3E3 E3E2 E2E1 E1right1" />
    </vehicle>
    <vehicle id="car2784" type="car" depart="1670.40" departLane="best" departSpeed="max">
        <route edges="left4A4 A4B4 B4C4 C4C3 C3C2 C2D2" />
    </vehicle>
    <vehicle id="car2785" type="car" depart="1671.00" departLane="best" departSpeed="max">
        <route edges="D3E3 E3E2 E2E1 E1E0 E0D0 D0bottom3" />
    </vehicle>
    <vehicle id="car2786" type="car" depart="1671.60" departLane="best" departSpeed="max">
        <route edges="right3E3 E3E2 E2E1 E1E0 E0D0" />
    </vehicle>
    <vehicle id="car2787" type="car" depart="1672.20" departLane="best" departSpeed="max">
        <route edges="A3A4 A4B4 B4C4 C4D4 D4D3 D3D2 D2D1 D1E1" />
    </vehicle>
    <vehicle id="car2788" type="car" depart="1672.80" departLane="best" departSpeed="max">
        <route edges="left1A1 A1B1 B1C1 C1D1 D1E1 E1E0 E0right0" />
    </vehicle>
    <vehicle id="car2789" type="car" depart="1673.40" departLane="best" departSpeed="max">
        <route edges="B3A3 A3A4 A4B4 B4top1" />
    </vehicle>
    <vehicle id="car2790" type="car" depart="1674.00" departLane="best" departSpeed="max">
        <route edges="B0B1 B1B2 B2B3 B3A3 A3A2" />
    </vehicle>
    <vehicle id="truck186" type="truck_truck" depart="1674.00" departLane="best" departSpeed="max">
        <route edges="C4D4 D4D3 D3D2 D2D1 D1D0 D0C0 C0B0 B0A0 A0bottom0" />
    </vehicle>
    <vehicle id="moto186" type="moto_motorcycle" depart="1674.00" departLane="best" departSpeed="max">
        <route edges="bottom0A0 A0A1 A1B1 B1B2" />
    </vehicle>
    <vehicle id="car2791" type="car" depart="1674.60" departLane="best" departSpeed="max">
        <route edges="bottom2C0 C0C1 C1C2 C2C3 C3C4 C4D4 D4E4 E4right4" />
    </vehicle>
    <vehicle id="car2792" type="car" depart="1675.20" departLane="best" departSpeed="max">
        <route edges="right3E3 E3E2 E2E1 E1E0 E0bottom4" />
    </vehicle>
    <vehicle id="car2793" type="car" depart="1675.80" departLane="best" departSpeed="max">
        <route edges="right2E2 E2D2 D2C2 C2B2 B2B1 B1B0" />
    </vehicle>
    <vehicle id="car2794" type="car" depart="1676.40" departLane="best" departSpeed="max">
        <route edges="bottom1B0 B0B1 B1C1 C1D1 D1E1 E1E0 E0D0" />
    </vehicle>
    <vehicle id="car2795" type="car" depart="1677.00" departLane="best" departSpeed="max">
        <route edges="C4B4 B4B3 B3C3 C3D3 D3E3" />
    </vehicle>
    <vehicle id="car2796" type="car" depart="1677.60" departLane="best" departSpeed="max">
        <route edges="right3E3 E3E2 E2E1 E1E0 E0right0" />
    </vehicle>
    <vehicle id="car2797" type="car" depart="1678.20" departLane="best" departSpeed="max">
        <route edges="C1C0 C0B0 B0B1 B1B2 B2B3 B3B4 B4top1" />
    </vehicle>
    <vehicle id="car2798" type="car" depart="1678.80" departLane="best" departSpeed="max">
        <route edges="C0C1 C1C2 C2D2 D2E2 E2right2" />
    </vehicle>
    <vehicle id="car2799" type="car" depart="1679.40" departLane="best" departSpeed="max">
        <route edges="top3D4 D4D3 D3D2 D2E2 E2right2" />
    </vehicle>
    <vehicle id="car2800" type="car" depart="1680.00" departLane="best" departSpeed="max">
        <route edges="C2C3 C3C4 C4D4 D4E4 E4right4" />
    </vehicle>
    <vehicle id="bus112" type="bus_bus" depart="1680.00" departLane="best" departSpeed="max">
        <route edges="D2E2 E2E1 E1E0 E0D0 D0C0 C0B0 B0A0 A0left0" />
    </vehicle>
    <vehicle id="car2801" type="car" depart="1680.60" departLane="best" departSpeed="max">
        <route edges="top2C4 C4D4 D4D3 D3D2 D2C2" />
    </vehicle>
    <vehicle id="car2802" type="car" depart="1681.20" departLane="best" departSpeed="max">
        <route edges="left1A1 A1B1 B1C1 C1D1 D1E1 E1E2 E2E3 E3right3" />
    </vehicle>
    <vehicle id="car2803" type="car" depart="1681.80" departLane="best" departSpeed="max">
        <route edges="top4E4 E4E3 E3D3 D3C3 C3B3 B3A3 A3left3" />
    </vehicle>
    <vehicle id="car2804" type="car" depart="1682.40" departLane="best" departSpeed="max">
        <route edges="left4A4 A4A3 A3B3" />
    </vehicle>
    <vehicle id="car2805" type="car" depart="1683.00" departLane="best" departSpeed="max">
        <route edges="E2D2 D2D1 D1D0 D0C0 C0C1" />
    </vehicle>
    <vehicle id="truck187" type="truck_truck" depart="1683.00" departLane="best" departSpeed="max">
        <route edges="B1B0 B0C0 C0D0 D0D1 D1D2 D2D3 D3C3" />
    </vehicle>
    <vehicle id="moto187" type="moto_motorcycle" depart="1683.00" departLane="best" departSpeed="max">
        <route edges="right4E4 E4D4 D4C4 C4top2" />
    </vehicle>
    <vehicle id="car2806" type="car" depart="1683.60" departLane="best" departSpeed="max">
        <route edges="C4B4 B4A4 A4A3 A3A2 A2A1 A1left1" />
    </vehicle>
    <vehicle id="car2807" type="car" depart="1684.20" departLane="best" departSpeed="max">
        <route edges="D4E4 E4right4" />
    </vehicle>
    <vehicle id="car2808" type="car" depart="1684.80" departLane="best" departSpeed="max">
        <route edges="B2B1 B1C1 C1D1 D1D2 D2D3 D3D4 D4top3" />
    </vehicle>
    <vehicle id="car2809" type="car" depart="1685.40" departLane="best" departSpeed="max">
        <route edges="bottom0A0 A0A1 A1A2 A2A3 A3B3 B3C3 C3D3 D3D2" />
    </vehicle>
    <vehicle id="car2810" type="car" depart="1686.00" departLane="best" departSpeed="max">
        <route edges="B2B1 B1C1 C1D1 D1D2 D2D3 D3D4 D4top3" />
    </vehicle>
    <vehicle id="car2811" type="car" depart="1686.60" departLane="best" departSpeed="max">
        <route edges="C1B1 B1B2 B2C2 C2D2 D2E2 E2right2" />
    </vehicle>
    <vehicle id="car2812" type="car" depart="1687.20" departLane="best" departSpeed="max">
        <route edges="right2E2 E2D2 D2C2 C2B2 B2B1 B1B0 B0bottom1" />
    </vehicle>
    <vehicle id="car2813" type="car" depart="1687.80" departLane="best" departSpeed="max">
        <route edges="bottom1B0 B0B1 B1B2 B2A2 A2left2" />
    </vehicle>
    <vehicle id="car2814" type="car" depart="1688.40" departLane="best" departSpeed="max">
        <route edges="right4E4 E4D4 D4D3 D3D2 D2D1 D1D0 D0bottom3" />
    </vehicle>
    <vehicle id="car2815" type="car" depart="1689.00" departLane="best" departSpeed="max">
        <route edges="top4E4 E4E3 E3E2 E2E1 E1D1 D1C1 C1B1 B1B0 B0C0" />
    </vehicle>
    <vehicle id="car2816" type="car" depart="1689.60" departLane="best" departSpeed="max">
        <route edges="left3A3 A3B3 B3B4 B4top1" />
    </vehicle>
    <vehicle id="car2817" type="car" depart="1690.20" departLane="best" departSpeed="max">
        <route edges="E2E1 E1D1 D1C1 C1B1 B1A1 A1A2 A2left2" />
    </vehicle>
    <vehicle id="car2818" type="car" depart="1690.80" departLane="best" departSpeed="max">
        <route edges="D1C1 C1B1 B1A1 A1A2 A2A3 A3A4 A4top0" />
    </vehicle>
    <vehicle id="car2819" type="car" depart="1691.40" departLane="best" departSpeed="max">
        <route edges="left1A1 A1B1 B1C1 C1D1 D1E1 E1E2 E2E3 E3right3" />
    </vehicle>
    <vehicle id="car2820" type="car" depart="1692.00" departLane="best" departSpeed="max">
        <route edges="left3A3 A3B3 B3C3 C3D3 D3E3" />
    </vehicle>
    <vehicle id="truck188" type="truck_truck" depart="1692.00" departLane="best" departSpeed="max">
        <route edges="left2A2 A2B2 B2C2 C2D2 D2D3" />
    </vehicle>
    <vehicle id="moto188" type="moto_motorcycle" depart="1692.00" departLane="best" departSpeed="max">
        <route edges="bottom0A0 A0A1 A1A2 A2A3 A3A4 A4B4 B4C4" />
    </vehicle>
    <vehicle id="car2821" type="car" depart="1692.60" departLane="best" departSpeed="max">
        <route edges="left4A4 A4B4 B4C4 C4D4 D4top3" />
    </vehicle>
    <vehicle id="car2822" type="car" depart="1693.20" departLane="best" departSpeed="max">
        <route edges="right0E0 E0D0 D0C0 C0B0 B0A0 A0A1 A1A2 A2A3 A3A4 A4top0" />
    </vehicle>
    <vehicle id="car2823" type="car" depart="1693.80" departLane="best" departSpeed="max">
        <route edges="B1B0 B0A0 A0left0" />
    </vehicle>
    <vehicle id="car2824" type="car" depart="1694.40" departLane="best" departSpeed="max">
        <route edges="D2E2 E2E3 E3E4 E4D4 D4C4 C4B4 B4A4 A4left4" />
    </vehicle>
    <vehicle id="car2825" type="car" depart="1695.00" departLane="best" departSpeed="max">
        <route edges="top1B4 B4C4 C4D4 D4E4 E4top4" />
    </vehicle>
    <vehicle id="bus113" type="bus_bus" depart="1695.00" departLane="best" departSpeed="max">
        <route edges="top1B4 B4B3 B3B2 B2B1 B1C1 C1D1 D1E1 E1right1" />
    </vehicle>
    <vehicle id="car2826" type="car" depart="1695.60" departLane="best" departSpeed="max">
        <route edges="top2C4 C4D4 D4E4 E4right4" />
    </vehicle>
    <vehicle id="car2827" type="car" depart="1696.20" departLane="best" departSpeed="max">
        <route edges="left0A0 A0B0 B0C0 C0D0 D0E0 E0bottom4" />
    </vehicle>
    <vehicle id="car2828" type="car" depart="1696.80" departLane="best" departSpeed="max">
        <route edges="A3A2 A2B2 B2B3 B3B4 B4A4 A4top0" />
    </vehicle>
    <vehicle id="car2829" type="car" depart="1697.40" departLane="best" departSpeed="max">
        <route edges="left1A1 A1B1 B1B0 B0bottom1" />
    </vehicle>
    <vehicle id="car2830" type="car" depart="1698.00" departLane="best" departSpeed="max">
        <route edges="E1E2 E2E3 E3D3 D3C3 C3B3 B3B4" />
    </vehicle>
    <vehicle id="car2831" type="car" depart="1698.60" departLane="best" departSpeed="max">
        <route edges="bottom4E0 E0E1 E1E2 E2E3 E3E4 E4D4 D4C4 C4B4 B4A4 A4top0" />
    </vehicle>
    <vehicle id="car2832" type="car" depart="1699.20" departLane="best" departSpeed="max">
        <route edges="bottom2C0 C0C1 C1C2 C2C3 C3D3 D3E3 E3right3" />
    </vehicle>
    <vehicle id="car2833" type="car" depart="1699.80" departLane="best" departSpeed="max">
        <route edges="top0A4 A4A3 A3A2 A2left2" />
    </vehicle>
    <vehicle id="car2834" type="car" depart="1700.40" departLane="best" departSpeed="max">
        <route edges="top0A4 A4A3 A3A2 A2A1 A1B1 B1C1 C1D1 D1E1 E1right1" />
    </vehicle>
    <vehicle id="car2835" type="car" depart="1701.00" departLane="best" departSpeed="max">
        <route edges="right0E0 E0E1 E1E2 E2E3 E3right3" />
    </vehicle>
    <vehicle id="truck189" type="truck_truck" depart="1701.00" departLane="best" departSpeed="max">
        <route edges="E3E4 E4D4 D4D3 D3D2 D2D1 D1D0 D0E0" />
    </vehicle>
    <vehicle id="moto189" type="moto_motorcycle" depart="1701.00" departLane="best" departSpeed="max">
        <route edges="B4C4 C4C3 C3B3 B3A3 A3left3" />
    </vehicle>
    <vehicle id="car2836" type="car" depart="1701.60" departLane="best" departSpeed="max">
        <route edges="D0D1 D1D2 D2E2 E2right2" />
    </vehicle>
    <vehicle id="car2837" type="car" depart="1702.20" departLane="best" departSpeed="max">
        <route edges="left1A1 A1B1 B1C1 C1D1 D1E1 E1E0 E0bottom4" />
    </vehicle>
    <vehicle id="car2838" type="car" depart="1702.80" departLane="best" departSpeed="max">
        <route edges="C4C3 C3C2 C2C1 C1B1 B1A1" />
    </vehicle>
    <vehicle id="car2839" type="car" depart="1703.40" departLane="best" departSpeed="max">
        <route edges="top1B4 B4B3 B3B2 B2B1 B1A1" />
    </vehicle>
    <vehicle id="car2840" type="car" depart="1704.00" departLane="best" departSpeed="max">
        <route edges="top4E4 E4E3 E3E2 E2E1 E1E0 E0bottom4" />
    </vehicle>
    <vehicle id="car2841" type="car" depart="1704.60" departLane="best" departSpeed="max">
        <route edges="B3C3 C3D3 D3E3 E3E2 E2E1" />
    </vehicle>
    <vehicle id="car2842" type="car" depart="1705.20" departLane="best" departSpeed="max">
        <route edges="left2A2 A2B2 B2C2 C2D2 D2E2 E2E1 E1E0 E0right0" />
    </vehicle>
    <vehicle id="car2843" type="car" depart="1705.80" departLane="best" departSpeed="max">
        <route edges="C2D2 D2D1 D1D0 D0C0 C0B0 B0A0 A0bottom0" />
    </vehicle>
    <vehicle id="car2844" type="car" depart="1706.40" departLane="best" departSpeed="max">
        <route edges="top2C4 C4C3 C3C2 C2C1 C1C0 C0B0 B0A0 A0left0" />
    </vehicle>
    <vehicle id="car2845" type="car" depart="1707.00" departLane="best" departSpeed="max">
        <route edges="bottom1B0 B0B1 B1C1 C1C2 C2B2" />
    </vehicle>
    <vehicle id="car2846" type="car" depart="1707.60" departLane="best" departSpeed="max">
        <route edges="right4E4 E4E3 E3E2 E2right2" />
    </vehicle>
    <vehicle id="car2847" type="car" depart="1708.20" departLane="best" departSpeed="max">
        <route edges="B2B3 B3A3 A3A2 A2A1 A1left1" />
    </vehicle>
    <vehicle id="car2848" type="car" depart="1708.80" departLane="best" departSpeed="max">
        <route edges="top0A4 A4A3 A3left3" />
    </vehicle>
    <vehicle id="car2849" type="car" depart="1709.40" departLane="best" departSpeed="max">
        <route edges="B4C4 C4C3 C3C2 C2D2" />
    </vehicle>
    <vehicle id="car2850" type="car" depart="1710.00" departLane="best" departSpeed="max">
        <route edges="D0C0 C0C1 C1C2 C2D2 D2E2 E2E3 E3D3" />
    </vehicle>
    <vehicle id="bus114" type="bus_bus" depart="1710.00" departLane="best" departSpeed="max">
        <route edges="C1C2 C2D2 D2E2 E2E1" />
    </vehicle>
    <vehicle id="truck190" type="truck_truck" depart="1710.00" departLane="best" departSpeed="max">
        <route edges="right2E2 E2E3 E3E4 E4top4" />
    </vehicle>
    <vehicle id="moto190" type="moto_motorcycle" depart="1710.00" departLane="best" departSpeed="max">
        <route edges="D0C0 C0B0 B0A0 A0bottom0" />
    </vehicle>
    <vehicle id="car2851" type="car" depart="1710.60" departLane="best" departSpeed="max">
        <route edges="left0A0 A0B0 B0C0 C0D0 D0D1" />
    </vehicle>
    <vehicle id="car2852" type="car" depart="1711.20" departLane="best" departSpeed="max">
        <route edges="bottom4E0 E0E1 E1E2 E2E3 E3E4 E4D4 D4C4 C4B4 B4top1" />
    </vehicle>
    <vehicle id="car2853" type="car" depart="1711.80" departLane="best" departSpeed="max">
        <route edges="B0A0 A0A1 A1B1 B1C1 C1D1 D1E1 E1E0 E0bottom4" />
    </vehicle>
    <vehicle id="car2854" type="car" depart="1712.40" departLane="best" departSpeed="max">
        <route edges="left3A3 A3B3 B3C3 C3D3 D3E3 E3E2 E2right2" />
    </vehicle>
    <vehicle id="car2855" type="car" depart="1713.00" departLane="best" departSpeed="max">
        <route edges="A1B1 B1C1 C1D1 D1D2 D2D3 D3D4" />
    </vehicle>
    <vehicle id="car2856" type="car" depart="1713.60" departLane="best" departSpeed="max">
        <route edges="left3A3 A3A4 A4B4 B4C4" />
    </vehicle>
    <vehicle id="car2857" type="car" depart="1714.20" departLane="best" departSpeed="max">
        <route edges="left0A0 A0B0 B0C0 C0D0 D0E0 E0E1 E1E2 E2E3 E3E4 E4right4" />
    </vehicle>
    <vehicle id="car2858" type="car" depart="1714.80" departLane="best" departSpeed="max">
        <route edges="right4E4 E4D4 D4C4 C4B4 B4A4 A4A3 A3A2 A2left2" />
    </vehicle>
    <vehicle id="car2859" type="car" depart="1715.40" departLane="best" departSpeed="max">
        <route edges="B0B1 B1C1 C1D1 D1E1 E1right1" />
    </vehicle>
    <vehicle id="car2860" type="car" depart="1716.00" departLane="best" departSpeed="max">
        <route edges="left2A2 A2B2 B2C2 C2C1 C1C0 C0bottom2" />
    </vehicle>
    <vehicle id="car2861" type="car" depart="1716.60" departLane="best" departSpeed="max">
        <route edges="top3D4 D4D3 D3D2 D2D1 D1D0 D0E0" />
    </vehicle>
    <vehicle id="car2862" type="car" depart="1717.20" departLane="best" departSpeed="max">
        <route edges="A0B0 B0C0 C0D0 D0E0 E0E1 E1E2 E2E3 E3E4 E4right4" />
    </vehicle>
    <vehicle id="car2863" type="car" depart="1717.80" departLane="best" departSpeed="max">
        <route edges="left2A2 A2B2 B2C2 C2D2 D2E2 E2E3 E3E4 E4right4" />
    </vehicle>
    <vehicle id="car2864" type="car" depart="1718.40" departLane="best" departSpeed="max">
        <route edges="D2D3 D3D4 D4top3" />
    </vehicle>
    <vehicle id="car2865" type="car" depart="1719.00" departLane="best" departSpeed="max">
        <route edges="right0E0 E0E1 E1E2 E2E3 E3E4 E4right4" />
    </vehicle>
    <vehicle id="truck191" type="truck_truck" depart="1719.00" departLane="best" departSpeed="max">
        <route edges="E1E0 E0bottom4" />
    </vehicle>
    <vehicle id="moto191" type="moto_motorcycle" depart="1719.00" departLane="best" departSpeed="max">
        <route edges="B4B3 B3B2 B2B1 B1B0 B0C0 C0D0 D0D1" />
    </vehicle>
    <vehicle id="car2866" type="car" depart="1719.60" departLane="best" departSpeed="max">
        <route edges="bottom4E0 E0E1 E1E2 E2E3 E3E4 E4D4 D4C4 C4B4 B4A4 A4left4" />
    </vehicle>
    <vehicle id="car2867" type="car" depart="1720.20" departLane="best" departSpeed="max">
        <route edges="A3A2 A2A1 A1B1 B1C1 C1D1 D1E1" />
    </vehicle>
    <vehicle id="car2868" type="car" depart="1720.80" departLane="best" departSpeed="max">
        <route edges="D2D3 D3C3 C3B3 B3A3 A3A2 A2A1 A1A0 A0left0" />
    </vehicle>
    <vehicle id="car2869" type="car" depart="1721.40" departLane="best" departSpeed="max">
        <route edges="A4B4 B4C4 C4D4 D4E4 E4right4" />
    </vehicle>
    <vehicle id="car2870" type="car" depart="1722.00" departLane="best" departSpeed="max">
        <route edges="E0E1 E1E2 E2E3 E3E4 E4D4 D4C4 C4B4 B4top1" />
    </vehicle>
    <vehicle id="car2871" type="car" depart="1722.60" departLane="best" departSpeed="max">
        <route edges="C0C1 C1C2 C2C3 C3C4 C4D4 D4E4 E4right4" />
    </vehicle>
    <vehicle id="car2872" type="car" depart="1723.20" departLane="best" departSpeed="max">
        <route edges="top0A4 A4A3 A3A2 A2A1 A1left1" />
    </vehicle>
    <vehicle id="car2873" type="car" depart="1723.80" departLane="best" departSpeed="max">
        <route edges="right4E4 E4D4 D4C4 C4B4 B4B3 B3A3 A3A4" />
    </vehicle>
    <vehicle id="car2874" type="car" depart="1724.40" departLane="best" departSpeed="max">
        <route edges="right2E2 E2D2 D2C2 C2B2 B2B1 B1B0 B0bottom1" />
    </vehicle>
    <vehicle id="car2875" type="car" depart="1725.00" departLane="best" departSpeed="max">
        <route edges="right1E1 E1E2 E2D2 D2D1" />
    </vehicle>
    <vehicle id="bus115" type="bus_bus" depart="1725.00" departLane="best" departSpeed="max">
        <route edges="E2E3 E3D3 D3C3 C3B3 B3A3 A3A2 A2A1 A1A0 A0left0" />
    </vehicle>
    <vehicle id="car2876" type="car" depart="1725.60" departLane="best" departSpeed="max">
        <route edges="E3E4 E4D4 D4D3 D3D2 D2D1 D1E1 E1E0" />
    </vehicle>
    <vehicle id="car2877" type="car" depart="1726.20" departLane="best" departSpeed="max">
        <route edges="D1E1 E1E2 E2D2 D2D3 D3E3" />
    </vehicle>
    <vehicle id="car2878" type="car" depart="1726.80" departLane="best" departSpeed="max">
        <route edges="B2C2 C2D2 D2E2" />
    </vehicle>
    <vehicle id="car2879" type="car" depart="1727.40" departLane="best" departSpeed="max">
        <route edges="right3E3 E3D3 D3C3 C3B3" />
    </vehicle>
    <vehicle id="car2880" type="car" depart="1728.00" departLane="best" departSpeed="max">
        <route edges="bottom1B0 B0B1 B1B2 B2C2 C2D2 D2E2 E2right2" />
    </vehicle>
    <vehicle id="truck192" type="truck_truck" depart="1728.00" departLane="best" departSpeed="max">
        <route edges="right3E3 E3E2 E2D2" />
    </vehicle>
    <vehicle id="moto192" type="moto_motorcycle" depart="1728.00" departLane="best" departSpeed="max">
        <route edges="bottom2C0 C0B0 B0B1 B1B2 B2C2 C2C1" />
    </vehicle>
    <vehicle id="car2881" type="car" depart="1728.60" departLane="best" departSpeed="max">
        <route edges="bottom1B0 B0B1 B1B2 B2B3 B3B4 B4C4 C4top2" />
    </vehicle>
    <vehicle id="car2882" type="car" depart="1729.20" departLane="best" departSpeed="max">
        <route edges="E3E2 E2E1 E1E0 E0bottom4" />
    </vehicle>
    <vehicle id="car2883" type="car" depart="1729.80" departLane="best" departSpeed="max">
        <route edges="right3E3 E3D3 D3D2 D2D1 D1D0 D0bottom3" />
    </vehicle>
    <vehicle id="car2884" type="car" depart="1730.40" departLane="best" departSpeed="max">
        <route edges="E4D4 D4C4 C4C3 C3C2 C2C1 C1C0 C0B0" />
    </vehicle>
    <vehicle id="car2885" type="car" depart="1731.00" departLane="best" departSpeed="max">
        <route edges="bottom0A0 A0A1 A1A2 A2A3 A3A4 A4left4" />
    </vehicle>
    <vehicle id="car2886" type="car" depart="1731.60" departLane="best" departSpeed="max">
        <route edges="bottom1B0 B0B1 B1C1 C1D1 D1D0" />
    </vehicle>
    <vehicle id="car2887" type="car" depart="1732.20" departLane="best" departSpeed="max">
        <route edges="bottom1B0 B0B1 B1B2 B2A2 A2left2" />
    </vehicle>
    <vehicle id="car2888" type="car" depart="1732.80" departLane="best" departSpeed="max">
        <route edges="B2C2 C2D2 D2E2 E2E3 E3E4" />
    </vehicle>
    <vehicle id="car2889" type="car" depart="1733.40" departLane="best" departSpeed="max">
        <route edges="right4E4 E4E3 E3D3 D3C3 C3C4" />
    </vehicle>
    <vehicle id="car2890" type="car" depart="1734.00" departLane="best" departSpeed="max">
        <route edges="D1D0 D0C0 C0B0 B0A0 A0left0" />
    </vehicle>
    <vehicle id="car2891" type="car" depart="1734.60" departLane="best" departSpeed="max">
        <route edges="B0A0 A0left0" />
    </vehicle>
    <vehicle id="car2892" type="car" depart="1735.20" departLane="best" departSpeed="max">
        <route edges="B1B0 B0C0 C0D0 D0D1 D1D2 D2D3" />
    </vehicle>
    <vehicle id="car2893" type="car" depart="1735.80" departLane="best" departSpeed="max">
        <route edges="bottom4E0 E0E1 E1E2 E2E3 E3E4 E4D4 D4C4 C4B4 B4A4 A4top0" />
    </vehicle>
    <vehicle id="car2894" type="car" depart="1736.40" departLane="best" departSpeed="max">
        <route edges="C3D3 D3D2 D2C2 C2B2 B2A2 A2A1 A1B1" />
    </vehicle>
    <vehicle id="car2895" type="car" depart="1737.00" departLane="best" departSpeed="max">
        <route edges="bottom2C0 C0C1 C1C2 C2B2 B2A2 A2A1" />
    </vehicle>
    <vehicle id="truck193" type="truck_truck" depart="1737.00" departLane="best" departSpeed="max">
        <route edges="right3E3 E3D3 D3C3 C3C4 C4top2" />
    </vehicle>
    <vehicle id="moto193" type="moto_motorcycle" depart="1737.00" departLane="best" departSpeed="max">
        <route edges="bottom3D0 D0D1 D1D2 D2D3 D3D4 D4C4 C4top2" />
    </vehicle>
    <vehicle id="car2896" type="car" depart="1737.60" departLane="best" departSpeed="max">
        <route edges="C0C1 C1C2 C2C3 C3B3 B3B4 B4C4" />
    </vehicle>
    <vehicle id="car2897" type="car" depart="1738.20" departLane="best" departSpeed="max">
        <route edges="B0B1 B1B2 B2C2 C2D2 D2E2 E2right2" />
    </vehicle>
    <vehicle id="car2898" type="car" depart="1738.80" departLane="best" departSpeed="max">
        <route edges="bottom0A0 A0A1 A1A2 A2B2 B2C2 C2D2 D2D3 D3C3" />
    </vehicle>
    <vehicle id="car2899" type="car" depart="1739.40" departLane="best" departSpeed="max">
        <route edges="left1A1 A1A2 A2A3 A3A4 A4top0" />
    </vehicle>
    <vehicle id="car2900" type="car" depart="1740.00" departLane="best" departSpeed="max">
        <route edges="top3D4 D4D3 D3D2 D2E2 E2right2" />
    </vehicle>
    <vehicle id="bus116" type="bus_bus" depart="1740.00" departLane="best" departSpeed="max">
        <route edges="top1B4 B4B3 B3C3 C3D3 D3E3 E3right3" />
    </vehicle>
    <vehicle id="car2901" type="car" depart="1740.60" departLane="best" departSpeed="max">
        <route edges="C0D0 D0D1 D1D2 D2D3 D3C3 C3B3 B3A3 A3left3" />
    </vehicle>
    <vehicle id="car2902" type="car" depart="1741.20" departLane="best" departSpeed="max">
        <route edges="right0E0 E0D0 D0bottom3" />
    </vehicle>
    <vehicle id="car2903" type="car" depart="1741.80" departLane="best" departSpeed="max">
        <route edges="top0A4 A4A3 A3A2 A2A1 A1left1" />
    </vehicle>
    <vehicle id="car2904" type="car" depart="1742.40" departLane="best" departSpeed="max">
        <route edges="bottom3D0 D0D1 D1C1 C1B1 B1A1 A1A0 A0B0" />
    </vehicle>
    <vehicle id="car2905" type="car" depart="1743.00" departLane="best" departSpeed="max">
        <route edges="bottom1B0 B0B1 B1B2 B2B3 B3C3 C3D3 D3D4 D4C4" />
    </vehicle>
    <vehicle id="car2906" type="car" depart="1743.60" departLane="best" departSpeed="max">
        <route edges="top0A4 A4B4 B4C4 C4D4 D4E4 E4right4" />
    </vehicle>
    <vehicle id="car2907" type="car" depart="1744.20" departLane="best" departSpeed="max">
        <route edges="left0A0 A0B0 B0C0 C0C1 C1D1" />
    </vehicle>
    <vehicle id="car2908" type="car" depart="1744.80" departLane="best" departSpeed="max">
        <route edges="left1A1 A1B1 B1C1 C1D1 D1E1 E1E2 E2E3 E3E4 E4top4" />
    </vehicle>
    <vehicle id="car2909" type="car" depart="1745.40" departLane="best" departSpeed="max">
        <route edges="D4C4 C4C3 C3D3 D3D2" />
    </vehicle>
    <vehicle id="car2910" type="car" depart="1746.00" departLane="best" departSpeed="max">
        <route edges="left3A3 A3B3 B3B4 B4top1" />
    </vehicle>
    <vehicle id="truck194" type="truck_truck" depart="1746.00" departLane="best" departSpeed="max">
        <route edges="C1D1 D1D0 D0C0 C0B0 B0B1 B1A1 A1A0" />
    </vehicle>
    <vehicle id="moto194" type="moto_motorcycle" depart="1746.00" departLane="best" departSpeed="max">
        <route edges="top4E4 E4E3 E3D3 D3C3 C3C2" />
    </vehicle>
    <vehicle id="car2911" type="car" depart="1746.60" departLane="best" departSpeed="max">
        <route edges="D1D2 D2C2 C2B2 B2B1 B1A1 A1A2 A2B2" />
    </vehicle>
    <vehicle id="car2912" type="car" depart="1747.20" departLane="best" departSpeed="max">
        <route edges="A1A0 A0B0 B0C0 C0D0 D0E0 E0E1 E1E2 E2E3 E3E4 E4right4" />
    </vehicle>
    <vehicle id="car2913" type="car" depart="1747.80" departLane="best" departSpeed="max">
        <route edges="right4E4 E4D4 D4C4 C4B4 B4B3 B3A3 A3A4 A4B4" />
    </vehicle>
    <vehicle id="car2914" type="car" depart="1748.40" departLane="best" departSpeed="max">
        <route edges="left2A2 A2B2 B2C2 C2C3 C3D3 D3D2 D2C2" />
    </vehicle>
    <vehicle id="car2915" type="car" depart="1749.00" departLane="best" departSpeed="max">
        <route edges="E4D4 D4D3 D3D2 D2D1 D1C1" />
    </vehicle>
    <vehicle id="car2916" type="car" depart="1749.60" departLane="best" departSpeed="max">
        <route edges="right2E2 E2D2 D2C2 C2B2 B2A2 A2A3 A3left3" />
    </vehicle>
    <vehicle id="car2917" type="car" depart="1750.20" departLane="best" departSpeed="max">
        <route edges="D1D2 D2C2 C2C1 C1C0 C0bottom2" />
    </vehicle>
    <vehicle id="car2918" type="car" depart="1750.80" departLane="best" departSpeed="max">
        <route edges="B4B3 B3B2 B2A2 A2left2" />
    </vehicle>
    <vehicle id="car2919" type="car" depart="1751.40" departLane="best" departSpeed="max">
        <route edges="left4A4 A4B4 B4C4 C4D4 D4E4 E4right4" />
    </vehicle>
    <vehicle id="car2920" type="car" depart="1752.00" departLane="best" departSpeed="max">
        <route edges="bottom0A0 A0A1 A1A2 A2B2 B2C2 C2D2 D2E2 E2E3" />
    </vehicle>
    <vehicle id="car2921" type="car" depart="1752.60" departLane="best" departSpeed="max">
        <route edges="left0A0 A0B0 B0B1 B1B2 B2B3 B3B4 B4A4 A4A3" />
    </vehicle>
    <vehicle id="car2922" type="car" depart="1753.20" departLane="best" departSpeed="max">
        <route edges="bottom4E0 E0E1 E1right1" />
    </vehicle>
    <vehicle id="car2923" type="car" depart="1753.80" departLane="best" departSpeed="max">
        <route edges="A3A4 A4B4 B4B3 B3B2 B2B1 B1A1 A1A0 A0B0" />
    </vehicle>
    <vehicle id="car2924" type="car" depart="1754.40" departLane="best" departSpeed="max">
        <route edges="left1A1 A1B1 B1C1 C1D1 D1D2 D2D3 D3D4 D4top3" />
    </vehicle>
    <vehicle id="car2925" type="car" depart="1755.00" departLane="best" departSpeed="max">
        <route edges="top4E4 E4E3 E3E2 E2D2" />
    </vehicle>
    <vehicle id="bus117" type="bus_bus" depart="1755.00" departLane="best" departSpeed="max">
        <route edges="left1A1 A1A2 A2A3 A3A4 A4top0" />
    </vehicle>
    <vehicle id="truck195" type="truck_truck" depart="1755.00" departLane="best" departSpeed="max">
        <route edges="right2E2 E2D2 D2D3 D3C3" />
    </vehicle>
    <vehicle id="moto195" type="moto_motorcycle" depart="1755.00" departLane="best" departSpeed="max">
        <route edges="right1E1 E1D1 D1C1 C1B1 B1B0 B0bottom1" />
    </vehicle>
    <vehicle id="car2926" type="car" depart="1755.60" departLane="best" departSpeed="max">
        <route edges="right0E0 E0D0 D0bottom3" />
    </vehicle>
    <vehicle id="car2927" type="car" depart="1756.20" departLane="best" departSpeed="max">
        <route edges="bottom3D0 D0C0 C0B0 B0bottom1" />
    </vehicle>
    <vehicle id="car2928" type="car" depart="1756.80" departLane="best" departSpeed="max">
        <route edges="bottom1B0 B0B1 B1C1 C1D1" />
    </vehicle>
    <vehicle id="car2929" type="car" depart="1757.40" departLane="best" departSpeed="max">
        <route edges="left0A0 A0B0 B0C0 C0D0 D0bottom3" />
    </vehicle>
    <vehicle id="car2930" type="car" depart="1758.00" departLane="best" departSpeed="max">
        <route edges="left3A3 A3B3 B3C3 C3D3 D3E3 E3E2 E2E1 E1right1" />
    </vehicle>
    <vehicle id="car2931" type="car" depart="1758.60" departLane="best" departSpeed="max">
        <route edges="bottom1B0 B0B1 B1B2 B2B3 B3B4 B4C4 C4D4 D4top3" />
    </vehicle>
    <vehicle id="car2932" type="car" depart="1759.20" departLane="best" departSpeed="max">
        <route edges="bottom3D0 D0D1 D1D2 D2D3 D3D4 D4C4 C4B4 B4top1" />
    </vehicle>
    <vehicle id="car2933" type="car" depart="1759.80" departLane="best" departSpeed="max">
        <route edges="D2C2 C2B2 B2A2 A2A1 A1A0 A0left0" />
    </vehicle>
    <vehicle id="car2934" type="car" depart="1760.40" departLane="best" departSpeed="max">
        <route edges="bottom1B0 B0B1 B1B2 B2C2 C2C1" />
    </vehicle>
    <vehicle id="car2935" type="car" depart="1761.00" departLane="best" departSpeed="max">
        <route edges="top2C4 C4C3 C3C2 C2B2 B2B3" />
    </vehicle>
    <vehicle id="car2936" type="car" depart="1761.60" departLane="best" departSpeed="max">
        <route edges="left4A4 A4A3 A3A2 A2A1 A1A0 A0bottom0" />
    </vehicle>
    <vehicle id="car2937" type="car" depart="1762.20" departLane="best" departSpeed="max">
        <route edges="D0E0 E0E1 E1E2 E2E3 E3D3 D3C3 C3B3 B3A3 A3left3" />
    </vehicle>
    <vehicle id="car2938" type="car" depart="1762.80" departLane="best" departSpeed="max">
        <route edges="D3D2 D2C2 C2B2 B2A2 A2A3 A3A4 A4left4" />
    </vehicle>
    <vehicle id="car2939" type="car" depart="1763.40" departLane="best" departSpeed="max">
        <route edges="C2C1 C1D1 D1E1 E1E2 E2E3 E3right3" />
    </vehicle>
    <vehicle id="car2940" type="car" depart="1764.00" departLane="best" departSpeed="max">
        <route edges="D3D2 D2D1 D1D0 D0bottom3" />
    </vehicle>
    <vehicle id="truck196" type="truck_truck" depart="1764.00" departLane="best" departSpeed="max">
        <route edges="E3E2 E2D2 D2D1" />
    </vehicle>
    <vehicle id="moto196" type="moto_motorcycle" depart="1764.00" departLane="best" departSpeed="max">
        <route edges="right3E3 E3D3 D3C3 C3C4 C4B4" />
    </vehicle>
    <vehicle id="car2941" type="car" depart="1764.60" departLane="best" departSpeed="max">
        <route edges="right4E4 E4E3 E3E2 E2D2 D2D3" />
    </vehicle>
    <vehicle id="car2942" type="car" depart="1765.20" departLane="best" departSpeed="max">
        <route edges="B2C2 C2C1 C1C0 C0B0 B0bottom1" />
    </vehicle>
    <vehicle id="car2943" type="car" depart="1765.80" departLane="best" departSpeed="max">
        <route edges="left4A4 A4B4 B4C4 C4D4 D4E4 E4right4" />
    </vehicle>
    <vehicle id="car2944" type="car" depart="1766.40" departLane="best" departSpeed="max">
        <route edges="right3E3 E3D3 D3D2" />
    </vehicle>
    <vehicle id="car2945" type="car" depart="1767.00" departLane="best" departSpeed="max">
        <route edges="right2E2 E2D2" />
    </vehicle>
    <vehicle id="car2946" type="car" depart="1767.60" departLane="best" departSpeed="max">
        <route edges="left1A1 A1B1 B1B0 B0C0" />
    </vehicle>
    <vehicle id="car2947" type="car" depart="1768.20" departLane="best" departSpeed="max">
        <route edges="right0E0 E0D0 D0D1 D1D2 D2D3 D3C3" />
    </vehicle>
    <vehicle id="car2948" type="car" depart="1768.80" departLane="best" departSpeed="max">
        <route edges="B2C2 C2C3 C3B3 B3A3 A3left3" />
    </vehicle>
    <vehicle id="car2949" type="car" depart="1769.40" departLane="best" departSpeed="max">
        <route edges="E2E3 E3E4 E4top4" />
    </vehicle>
    <vehicle id="car2950" type="car" depart="1770.00" departLane="best" departSpeed="max">
        <route edges="D1D2 D2D3 D3C3 C3B3 B3A3 A3A4 A4B4" />
    </vehicle>
    <vehicle id="bus118" type="bus_bus" depart="1770.00" departLane="best" departSpeed="max">
        <route edges="right1E1 E1D1 D1C1 C1B1 B1A1 A1A0 A0left0" />
    </vehicle>
    <vehicle id="car2951" type="car" depart="1770.60" departLane="best" departSpeed="max">
        <route edges="A3A2 A2A1 A1A0 A0bottom0" />
    </vehicle>
    <vehicle id="car2952" type="car" depart="1771.20" departLane="best" departSpeed="max">
        <route edges="top0A4 A4B4 B4B3 B3A3" />
    </vehicle>
    <vehicle id="car2953" type="car" depart="1771.80" departLane="best" departSpeed="max">
        <route edges="B4A4 A4A3 A3A2 A2A1 A1B1 B1C1 C1D1 D1E1 E1right1" />
    </vehicle>
    <vehicle id="car2954" type="car" depart="1772.40" departLane="best" departSpeed="max">
        <route edges="top1B4 B4B3 B3B2 B2B1 B1B0 B0A0 A0bottom0" />
    </vehicle>
    <vehicle id="car2955" type="car" depart="1773.00" departLane="best" departSpeed="max">
        <route edges="A4A3 A3A2 A2A1 A1A0 A0B0 B0C0 C0C1" />
    </vehicle>
    <vehicle id="truck197" type="truck_truck" depart="1773.00" departLane="best" departSpeed="max">
        <route edges="B2B3 B3B4 B4C4 C4D4 D4D3" />
    </vehicle>
    <vehicle id="moto197" type="moto_motorcycle" depart="1773.00" departLane="best" departSpeed="max">
        <route edges="C1C0 C0D0 D0E0 E0E1 E1E2 E2E3 E3D3" />
    </vehicle>
    <vehicle id="car2956" type="car" depart="1773.60" departLane="best" departSpeed="max">
        <route edges="left1A1 A1A2 A2A3" />
    </vehicle>
    <vehicle id="car2957" type="car" depart="1774.20" departLane="best" departSpeed="max">
        <route edges="C2C3 C3C4 C4B4 B4A4 A4top0" />
    </vehicle>
    <vehicle id="car2958" type="car" depart="1774.80" departLane="best" departSpeed="max">
        <route edges="A3A2 A2B2 B2C2 C2D2 D2E2 E2right2" />
    </vehicle>
    <vehicle id="car2959" type="car" depart="1775.40" departLane="best" departSpeed="max">
        <route edges="C4D4 D4D3 D3D2 D2C2 C2B2 B2A2 A2left2" />
    </vehicle>
    <vehicle id="car2960" type="car" depart="1776.00" departLane="best" departSpeed="max">
        <route edges="left3A3 A3A4 A4B4 B4C4 C4C3 C3B3" />
    </vehicle>
    <vehicle id="car2961" type="car" depart="1776.60" departLane="best" departSpeed="max">
        <route edges="left3A3 A3B3 B3C3 C3D3 D3D4 D4top3" />
    </vehicle>
    <vehicle id="car2962" type="car" depart="1777.20" departLane="best" departSpeed="max">
        <route edges="top2C4 C4C3 C3C2 C2C1 C1C0 C0D0" />
    </vehicle>
    <vehicle id="car2963" type="car" depart="1777.80" departLane="best" departSpeed="max">
        <route edges="bottom0A0 A0A1 A1B1 B1C1 C1D1 D1E1 E1right1" />
    </vehicle>
    <vehicle id="car2964" type="car" depart="1778.40" departLane="best" departSpeed="max">
        <route edges="B1C1 C1C0 C0B0 B0A0 A0A1 A1left1" />
    </vehicle>
    <vehicle id="car2965" type="car" depart="1779.00" departLane="best" departSpeed="max">
        <route edges="left0A0 A0B0 B0C0 C0D0 D0E0 E0right0" />
    </vehicle>
    <vehicle id="car2966" type="car" depart="1779.60" departLane="best" departSpeed="max">
        <route edges="top3D4 D4D3 D3D2 D2D1 D1E1 E1right1" />
    </vehicle>
    <vehicle id="car2967" type="car" depart="1780.20" departLane="best" departSpeed="max">
        <route edges="left1A1 A1B1 B1C1 C1D1 D1E1 E1E2 E2right2" />
    </vehicle>
    <vehicle id="car2968" type="car" depart="1780.80" departLane="best" departSpeed="max">
        <route edges="top1B4 B4B3 B3A3 A3A2" />
    </vehicle>
    <vehicle id="car2969" type="car" depart="1781.40" departLane="best" departSpeed="max">
        <route edges="D1C1 C1C0 C0bottom2" />
    </vehicle>
    <vehicle id="car2970" type="car" depart="1782.00" departLane="best" departSpeed="max">
        <route edges="bottom2C0 C0C1 C1C2 C2C3 C3C4 C4D4 D4top3" />
    </vehicle>
    <vehicle id="truck198" type="truck_truck" depart="1782.00" departLane="best" departSpeed="max">
        <route edges="D0C0 C0B0 B0A0 A0A1 A1A2 A2A3 A3A4 A4left4" />
    </vehicle>
    <vehicle id="moto198" type="moto_motorcycle" depart="1782.00" departLane="best" departSpeed="max">
        <route edges="left1A1 A1B1 B1C1 C1D1 D1E1 E1E2 E2E3 E3D3" />
    </vehicle>
    <vehicle id="car2971" type="car" depart="1782.60" departLane="best" departSpeed="max">
        <route edges="D3C3 C3B3 B3A3 A3A2 A2left2" />
    </vehicle>
    <vehicle id="car2972" type="car" depart="1783.20" departLane="best" departSpeed="max">
        <route edges="right4E4 E4D4 D4C4 C4C3 C3C2 C2C1 C1C0 C0bottom2" />
    </vehicle>
    <vehicle id="car2973" type="car" depart="1783.80" departLane="best" departSpeed="max">
        <route edges="E2E3 E3D3 D3D2 D2D1 D1D0 D0E0 E0bottom4" />
    </vehicle>
    <vehicle id="car2974" type="car" depart="1784.40" departLane="best" departSpeed="max">
        <route edges="C3C4 C4D4 D4E4 E4E3 E3E2 E2E1 E1E0" />
    </vehicle>
    <vehicle id="car2975" type="car" depart="1785.00" departLane="best" departSpeed="max">
        <route edges="B0C0 C0C1 C1C2 C2B2 B2B3 B3C3" />
    </vehicle>
    <vehicle id="bus119" type="bus_bus" depart="1785.00" departLane="best" departSpeed="max">
        <route edges="B1C1 C1C0 C0B0 B0bottom1" />
    </vehicle>
    <vehicle id="car2976" type="car" depart="1785.60" departLane="best" departSpeed="max">
        <route edges="right1E1 E1D1 D1C1 C1B1 B1B2 B2B3 B3A3" />
    </vehicle>
    <vehicle id="car2977" type="car" depart="1786.20" departLane="best" departSpeed="max">
        <route edges="right1E1 E1D1 D1C1 C1B1 B1B2 B2B3 B3B4 B4top1" />
    </vehicle>
    <vehicle id="car2978" type="car" depart="1786.80" departLane="best" departSpeed="max">
        <route edges="E2E3 E3E4 E4D4 D4C4 C4B4 B4top1" />
    </vehicle>
    <vehicle id="car2979" type="car" depart="1787.40" departLane="best" departSpeed="max">
        <route edges="bottom0A0 A0A1 A1A2 A2B2 B2C2 C2D2 D2E2 E2E1" />
    </vehicle>
    <vehicle id="car2980" type="car" depart="1788.00" departLane="best" departSpeed="max">
        <route edges="right2E2 E2D2 D2C2 C2C3 C3B3 B3B2" />
    </vehicle>
    <vehicle id="car2981" type="car" depart="1788.60" departLane="best" departSpeed="max">
        <route edges="A0B0 B0C0 C0D0 D0D1 D1E1 E1E0" />
    </vehicle>
    <vehicle id="car2982" type="car" depart="1789.20" departLane="best" departSpeed="max">
        <route edges="top2C4 C4C3 C3C2 C2C1 C1B1 B1A1 A1left1" />
    </vehicle>
    <vehicle id="car2983" type="car" depart="1789.80" departLane="best" departSpeed="max">
        <route edges="D2C2 C2C3 C3C4 C4D4 D4E4 E4top4" />
    </vehicle>
    <vehicle id="car2984" type="car" depart="1790.40" departLane="best" departSpeed="max">
        <route edges="B4B3 B3B2 B2B1 B1B0 B0A0 A0left0" />
    </vehicle>
    <vehicle id="car2985" type="car" depart="1791.00" departLane="best" departSpeed="max">
        <route edges="right1E1 E1D1 D1D2 D2D3" />
    </vehicle>
    <vehicle id="truck199" type="truck_truck" depart="1791.00" departLane="best" departSpeed="max">
        <route edges="B3B4 B4C4 C4D4 D4D3 D3E3" />
    </vehicle>
    <vehicle id="moto199" type="moto_motorcycle" depart="1791.00" departLane="best" departSpeed="max">
        <route edges="A3A2 A2A1 A1B1 B1C1 C1D1 D1E1 E1right1" />
    </vehicle>
    <vehicle id="car2986" type="car" depart="1791.60" departLane="best" departSpeed="max">
        <route edges="left2A2 A2B2 B2C2 C2D2 D2E2 E2E3 E3E4" />
    </vehicle>
    <vehicle id="car2987" type="car" depart="1792.20" departLane="best" departSpeed="max">
        <route edges="A3B3 B3C3 C3D3 D3D2 D2D1 D1D0" />
    </vehicle>
    <vehicle id="car2988" type="car" depart="1792.80" departLane="best" departSpeed="max">
        <route edges="left4A4 A4B4 B4C4 C4C3 C3C2 C2D2 D2D3" />
    </vehicle>
    <vehicle id="car2989" type="car" depart="1793.40" departLane="best" departSpeed="max">
        <route edges="E2D2 D2D3 D3D4" />
    </vehicle>
    <vehicle id="car2990" type="car" depart="1794.00" departLane="best" departSpeed="max">
        <route edges="bottom3D0 D0C0 C0B0 B0bottom1" />
    </vehicle>
    <vehicle id="car2991" type="car" depart="1794.60" departLane="best" departSpeed="max">
        <route edges="right0E0 E0E1 E1E2 E2E3 E3right3" />
    </vehicle>
    <vehicle id="car2992" type="car" depart="1795.20" departLane="best" departSpeed="max">
        <route edges="A0B0 B0C0" />
    </vehicle>
    <vehicle id="car2993" type="car" depart="1795.80" departLane="best" departSpeed="max">
        <route edges="bottom3D0 D0D1 D1D2 D2D3 D3E3 E3right3" />
    </vehicle>
    <vehicle id="car2994" type="car" depart="1796.40" departLane="best" departSpeed="max">
        <route edges="left4A4 A4B4 B4C4 C4C3 C3C2 C2C1 C1C0 C0bottom2" />
    </vehicle>
    <vehicle id="car2995" type="car" depart="1797.00" departLane="best" departSpeed="max">
        <route edges="C1C2 C2C3 C3B3 B3B4 B4C4 C4C3" />
    </vehicle>
    <vehicle id="car2996" type="car" depart="1797.60" departLane="best" departSpeed="max">
        <route edges="right2E2 E2D2 D2D1" />
    </vehicle>
    <vehicle id="car2997" type="car" depart="1798.20" departLane="best" departSpeed="max">
        <route edges="left4A4 A4B4 B4C4 C4D4 D4E4 E4E3 E3E2 E2right2" />
    </vehicle>
    <vehicle id="car2998" type="car" depart="1798.80" departLane="best" departSpeed="max">
        <route edges="right2E2 E2D2 D2C2 C2B2 B2B3 B3B4 B4top1" />
    </vehicle>
    <vehicle id="car2999" type="car" depart="1799.40" departLane="best" departSpeed="max">
        <route edges="C1C0 C0B0 B0bottom1" />
    </vehicle>
    <vehicle id="car3000" type="car" depart="1800.00" departLane="best" departSpeed="max">
        <route edges="B2B3 B3B4 B4C4 C4D4 D4E4 E4top4" />
    </vehicle>
</routes>