<?xml version='1.0' encoding='UTF-8'?>
<routes>
    <vType id="car" vClass="passenger" />
    <vType id="bus_bus" vClass="bus" />
    <vType id="truck_truck" vClass="truck" />
    <vType id="moto_motorcycle" vClass="motorcycle" />
    <vType id="bike_bicycle" vClass="bicycle" />
    <vehicle id="car0" type="car" depart="0.00" departLane="best" departSpeed="max">
        <route edges="left2A2 A2A1 A1A0 A0bottom0" />
    </vehicle>
    <vehicle id="bus0" type="bus_bus" depart="0.00" departLane="best" departSpeed="max">
        <route edges="A1B1 B1C1 C1C0 C0D0 D0D1" />
    </vehicle>
    <vehicle id="truck0" type="truck_truck" depart="0.00" departLane="best" departSpeed="max">
        <route edges="bottom0A0 A0B0 B0C0 C0bottom2" />
    </vehicle>
    <vehicle id="moto0" type="moto_motorcycle" depart="0.00" departLane="best" departSpeed="max">
        <route edges="C2D2 D2D3 D3C3 C3B3 B3top1" />
    </vehicle>
    <vehicle id="bike0" type="bike_bicycle" depart="0.00" departLane="best" departSpeed="max">
        <route edges="right0D0 D0C0 C0C1 C1C2 C2B2 B2B1" />
    </vehicle>
    <person id="ped0" depart="0.00">
        <walk edges="B3A3 B3C3 C2C3 C1C2 C0C1 C0D0" />
    </person>
    <person id="ped1" depart="1.00">
        <walk edges="C1B1 C2C1 B2C2" />
    </person>
    <vehicle id="car1" type="car" depart="1.40" departLane="best" departSpeed="max">
        <route edges="C3B3 B3A3 A3A2" />
    </vehicle>
    <person id="ped2" depart="2.00">
        <walk edges="C2B2 B2B3 B3top1" />
    </person>
    <vehicle id="car2" type="car" depart="2.80" departLane="best" departSpeed="max">
        <route edges="right1D1 D1C1 C1C2 C2C3 C3top2" />
    </vehicle>
    <person id="ped3" depart="3.00">
        <walk edges="A0left0 B0A0 C0B0 C0C1" />
    </person>
    <person id="ped4" depart="4.00">
        <walk edges="A0B0 A1A0 A2A1" />
    </person>
    <vehicle id="car3" type="car" depart="4.20" departLane="best" departSpeed="max">
        <route edges="top1B3 B3B2 B2B1 B1B0 B0A0 A0left0" />
    </vehicle>
    <person id="ped5" depart="5.00">
        <walk edges="B1B0 B2B1 B3B2 top1B3" />
    </person>
    <vehicle id="car4" type="car" depart="5.60" departLane="best" departSpeed="max">
        <route edges="left3A3 A3B3 B3C3 C3C2 C2C1 C1C0 C0bottom2" />
    </vehicle>
    <vehicle id="bike1" type="bike_bicycle" depart="5.60" departLane="best" departSpeed="max">
        <route edges="C3D3 D3D2 D2D1 D1right1" />
    </vehicle>
    <person id="ped6" depart="6.00">
        <walk edges="C1C2 C2D2" />
    </person>
    <vehicle id="car5" type="car" depart="7.00" departLane="best" departSpeed="max">
        <route edges="right3D3 D3D2 D2D1 D1D0 D0C0 C0B0 B0A0 A0A1" />
    </vehicle>
    <person id="ped7" depart="7.00">
        <walk edges="right1D1 D1D2 D2C2 C2B2 B2A2 A3A2 left3A3" />
    </person>
    <person id="ped8" depart="8.00">
        <walk edges="C3C2 C2C1 C1C0 B0C0" />
    </person>
    <vehicle id="car6" type="car" depart="8.40" departLane="best" departSpeed="max">
        <route edges="right3D3 D3C3 C3C2 C2C1 C1C0 C0D0 D0D1" />
    </vehicle>
    <person id="ped9" depart="9.00">
        <walk edges="C2C1 C3C2 C3B3 B3A3" />
    </person>
    <vehicle id="car7" type="car" depart="9.80" departLane="best" departSpeed="max">
        <route edges="D2C2 C2B2 B2A2 A2A1 A1left1" />
    </vehicle>
    <person id="ped10" depart="10.00">
        <walk edges="top0A3 A3A2 A2A1 A1A0 A0bottom0" />
    </person>
    <person id="ped11" depart="11.00">
        <walk edges="B3B2 C2B2 D2C2 D1D2 D1right1" />
    </person>
    <vehicle id="car8" type="car" depart="11.20" departLane="best" departSpeed="max">
        <route edges="top2C3 C3C2 C2C1 C1C0 C0B0 B0bottom1" />
    </vehicle>
    <vehicle id="bike2" type="bike_bicycle" depart="11.20" departLane="best" departSpeed="max">
        <route edges="B1B0 B0C0 C0C1" />
    </vehicle>
    <person id="ped12" depart="12.00">
        <walk edges="D0C0 C0C1 C1C2 C2C3 C3B3" />
    </person>
    <vehicle id="car9" type="car" depart="12.60" departLane="best" departSpeed="max">
        <route edges="top0A3 A3B3 B3C3 C3C2 C2C1" />
    </vehicle>
    <person id="ped13" depart="13.00">
        <walk edges="D3C3 C2C3 C1C2 C0C1 B0C0 B0bottom1" />
    </person>
    <vehicle id="car10" type="car" depart="14.00" departLane="best" departSpeed="max">
        <route edges="right3D3 D3D2 D2D1 D1D0 D0bottom3" />
    </vehicle>
    <person id="ped14" depart="14.00">
        <walk edges="bottom3D0 D0D1 right1D1" />
    </person>
    <person id="ped15" depart="15.00">
        <walk edges="A0bottom0 A0A1 A1A2 B2A2 B2B3" />
    </person>
    <vehicle id="car11" type="car" depart="15.40" departLane="best" departSpeed="max">
        <route edges="left0A0 A0B0 B0C0 C0D0 D0D1 D1D2 D2D3 D3top3" />
    </vehicle>
    <person id="ped16" depart="16.00">
        <walk edges="C2D2 B2C2 B2B1 B1A1" />
    </person>
    <vehicle id="car12" type="car" depart="16.80" departLane="best" departSpeed="max">
        <route edges="bottom0A0 A0B0 B0C0 C0bottom2" />
    </vehicle>
    <vehicle id="bike3" type="bike_bicycle" depart="16.80" departLane="best" departSpeed="max">
        <route edges="A1A0" />
    </vehicle>
    <person id="ped17" depart="17.00">
        <walk edges="D0right0 D1D0 D1C1 C1B1 B1A1 A2A1 left2A2" />
    </person>
    <person id="ped18" depart="18.00">
        <walk edges="right2D2 D1D2 D0D1 bottom3D0" />
    </person>
    <vehicle id="car13" type="car" depart="18.20" departLane="best" departSpeed="max">
        <route edges="top0A3 A3B3 B3C3 C3C2 C2C1 C1C0" />
    </vehicle>
    <person id="ped19" depart="19.00">
        <walk edges="B0B1 C1B1 D1C1 D1D2 D2right2" />
    </person>
    <vehicle id="car14" type="car" depart="19.60" departLane="best" departSpeed="max">
        <route edges="right0D0 D0C0 C0B0 B0A0 A0bottom0" />
    </vehicle>
    <person id="ped20" depart="20.00">
        <walk edges="D3D2 D2D1 D1D0 D0C0" />
    </person>
    <vehicle id="car15" type="car" depart="21.00" departLane="best" departSpeed="max">
        <route edges="C1C2 C2C3 C3B3 B3A3 A3top0" />
    </vehicle>
    <vehicle id="truck1" type="truck_truck" depart="21.00" departLane="best" departSpeed="max">
        <route edges="top0A3 A3A2 A2B2" />
    </vehicle>
    <vehicle id="moto1" type="moto_motorcycle" depart="21.00" departLane="best" departSpeed="max">
        <route edges="A3B3 B3B2 B2B1 B1A1 A1A0 A0B0" />
    </vehicle>
    <person id="ped21" depart="21.00">
        <walk edges="D1D0 D1C1 C1B1 B1B2" />
    </person>
    <person id="ped22" depart="22.00">
        <walk edges="D3D2 D2D1 D1D0 C0D0 B0C0 B0bottom1" />
    </person>
    <vehicle id="car16" type="car" depart="22.40" departLane="best" departSpeed="max">
        <route edges="B0A0 A0A1 A1A2 A2A3 A3B3" />
    </vehicle>
    <vehicle id="bike4" type="bike_bicycle" depart="22.40" departLane="best" departSpeed="max">
        <route edges="B2C2 C2D2 D2D1 D1C1" />
    </vehicle>
    <person id="ped23" depart="23.00">
        <walk edges="C3B3 B2B3 B2B1 B1A1" />
    </person>
    <vehicle id="car17" type="car" depart="23.80" departLane="best" departSpeed="max">
        <route edges="B0C0 C0C1 C1C2 C2C3 C3B3 B3A3 A3top0" />
    </vehicle>
    <person id="ped24" depart="24.00">
        <walk edges="C2C3 C2C1 B1C1 A1B1 A1A0 A0left0" />
    </person>
    <person id="ped25" depart="25.00">
        <walk edges="B2A2 C2B2 D2C2 D2D3 D3right3" />
    </person>
    <vehicle id="car18" type="car" depart="25.20" departLane="best" departSpeed="max">
        <route edges="left2A2 A2B2 B2B1 B1B0 B0bottom1" />
    </vehicle>
    <person id="ped26" depart="26.00">
        <walk edges="B1A1 B2B1 C2B2 D2C2 D2D3" />
    </person>
    <vehicle id="car19" type="car" depart="26.60" departLane="best" departSpeed="max">
        <route edges="D3D2 D2C2 C2B2 B2A2 A2left2" />
    </vehicle>
    <person id="ped27" depart="27.00">
        <walk edges="D3top3 D3D2 D2D1 D1D0 D0C0" />
    </person>
    <vehicle id="car20" type="car" depart="28.00" departLane="best" departSpeed="max">
        <route edges="C2D2 D2D3 D3right3" />
    </vehicle>
    <vehicle id="bike5" type="bike_bicycle" depart="28.00" departLane="best" departSpeed="max">
        <route edges="right2D2 D2D1 D1D0 D0C0 C0C1" />
    </vehicle>
    <person id="ped28" depart="28.00">
        <walk edges="D0bottom3 D0C0 C0B0 B0A0" />
    </person>
    <person id="ped29" depart="29.00">
        <walk edges="C1C2 C2C3 C3B3 B3A3 top0A3" />
    </person>
    <vehicle id="car21" type="car" depart="29.40" departLane="best" departSpeed="max">
        <route edges="left2A2 A2B2 B2C2 C2C1" />
    </vehicle>
    <person id="ped30" depart="30.00">
        <walk edges="top2C3 C3B3" />
    </person>
    <vehicle id="car22" type="car" depart="30.80" departLane="best" departSpeed="max">
        <route edges="B3A3 A3A2 A2A1 A1A0 A0B0 B0C0 C0D0 D0bottom3" />
    </vehicle>
    <person id="ped31" depart="31.00">
        <walk edges="C0bottom2 C1C0 C2C1 C3C2 top2C3" />
    </person>
    <person id="ped32" depart="32.00">
        <walk edges="C2D2 C1C2 C0C1 B0C0 A0B0 bottom0A0" />
    </person>
    <vehicle id="car23" type="car" depart="32.20" departLane="best" departSpeed="max">
        <route edges="top3D3 D3C3 C3C2" />
    </vehicle>
    <person id="ped33" depart="33.00">
        <walk edges="A1B1 B1B0" />
    </person>
    <vehicle id="car24" type="car" depart="33.60" departLane="best" departSpeed="max">
        <route edges="left0A0 A0B0 B0C0 C0C1 C1C2 C2C3 C3top2" />
    </vehicle>
    <vehicle id="bike6" type="bike_bicycle" depart="33.60" departLane="best" departSpeed="max">
        <route edges="top1B3 B3B2 B2C2 C2D2 D2right2" />
    </vehicle>
    <person id="ped34" depart="34.00">
        <walk edges="bottom1B0 B0B1 C1B1 C1C2 C2D2" />
    </person>
    <vehicle id="car25" type="car" depart="35.00" departLane="best" departSpeed="max">
        <route edges="right3D3 D3D2 D2D1 D1D0 D0right0" />
    </vehicle>
    <vehicle id="bus1" type="bus_bus" depart="35.00" departLane="best" departSpeed="max">
        <route edges="left3A3 A3B3 B3C3 C3D3 D3D2 D2D1 D1D0" />
    </vehicle>
    <person id="ped35" depart="35.00">
        <walk edges="D3right3 D2D3 D1D2 D0D1 C0D0" />
    </person>
    <person id="ped36" depart="36.00">
        <walk edges="right1D1 D0D1 C0D0 B0C0 A0B0 A0bottom0" />
    </person>
    <vehicle id="car26" type="car" depart="36.40" departLane="best" departSpeed="max">
        <route edges="C1C2 C2B2 B2A2 A2A1 A1A0 A0bottom0" />
    </vehicle>
    <person id="ped37" depart="37.00">
        <walk edges="B1B0 C0B0 D0C0 D0right0" />
    </person>
    <vehicle id="car27" type="car" depart="37.80" departLane="best" departSpeed="max">
        <route edges="D1C1 C1B1 B1A1 A1A2 A2A3 A3left3" />
    </vehicle>
    <person id="ped38" depart="38.00">
        <walk edges="C2C1 C1D1 D1D0" />
    </person>
    <person id="ped39" depart="39.00">
        <walk edges="C1C0 C1C2 D2C2" />
    </person>
    <vehicle id="car28" type="car" depart="39.20" departLane="best" departSpeed="max">
        <route edges="C1B1 B1B2 B2B3 B3C3 C3D3 D3right3" />
    </vehicle>
    <vehicle id="bike7" type="bike_bicycle" depart="39.20" departLane="best" departSpeed="max">
        <route edges="A2A1 A1B1 B1C1 C1D1 D1D2 D2D3 D3right3" />
    </vehicle>
    <person id="ped40" depart="40.00">
        <walk edges="D3top3 D3D2 C2D2 B2C2 B2B1" />
    </person>
    <vehicle id="car29" type="car" depart="40.60" departLane="best" departSpeed="max">
        <route edges="top0A3 A3A2 A2B2 B2B1 B1B0 B0A0" />
    </vehicle>
    <person id="ped41" depart="41.00">
        <walk edges="A0B0 B0bottom1" />
    </person>
    <vehicle id="car30" type="car" depart="42.00" departLane="best" departSpeed="max">
        <route edges="left3A3 A3A2 A2A1 A1B1 B1B2" />
    </vehicle>
    <vehicle id="truck2" type="truck_truck" depart="42.00" departLane="best" departSpeed="max">
        <route edges="C1C0 C0B0 B0A0 A0bottom0" />
    </vehicle>
    <vehicle id="moto2" type="moto_motorcycle" depart="42.00" departLane="best" departSpeed="max">
        <route edges="C3C2 C2C1 C1B1 B1A1 A1left1" />
    </vehicle>
    <person id="ped42" depart="42.00">
        <walk edges="B2C2 C3C2 D3C3 top3D3" />
    </person>
    <person id="ped43" depart="43.00">
        <walk edges="top0A3 B3A3 C3B3 D3C3 D2D3 D1D2 D1right1" />
    </person>
    <vehicle id="car31" type="car" depart="43.40" departLane="best" departSpeed="max">
        <route edges="C2C3 C3B3 B3A3 A3left3" />
    </vehicle>
    <person id="ped44" depart="44.00">
        <walk edges="A3left3 B3A3 C3B3 D3C3 D2D3 D1D2 right1D1" />
    </person>
    <vehicle id="car32" type="car" depart="44.80" departLane="best" departSpeed="max">
        <route edges="left0A0 A0A1 A1A2 A2A3 A3left3" />
    </vehicle>
    <vehicle id="bike8" type="bike_bicycle" depart="44.80" departLane="best" departSpeed="max">
        <route edges="C1D1 D1D2 D2C2 C2B2 B2A2 A2A3" />
    </vehicle>
    <person id="ped45" depart="45.00">
        <walk edges="D3right3 D2D3 C2D2 B2C2" />
    </person>
    <person id="ped46" depart="46.00">
        <walk edges="B3top1 B3B2 B2B1 B1B0" />
    </person>
    <vehicle id="car33" type="car" depart="46.20" departLane="best" departSpeed="max">
        <route edges="left1A1 A1B1 B1C1 C1D1 D1D2 D2right2" />
    </vehicle>
    <person id="ped47" depart="47.00">
        <walk edges="A0A1 A1A2 A2A3" />
    </person>
    <vehicle id="car34" type="car" depart="47.60" departLane="best" departSpeed="max">
        <route edges="bottom0A0 A0A1 A1A2 A2B2 B2B3 B3A3 A3A2" />
    </vehicle>
    <person id="ped48" depart="48.00">
        <walk edges="A1A2 A0A1 A0B0" />
    </person>
    <vehicle id="car35" type="car" depart="49.00" departLane="best" departSpeed="max">
        <route edges="top3D3 D3D2 D2D1 D1D0 D0C0 C0C1" />
    </vehicle>
    <person id="ped49" depart="49.00">
        <walk edges="A0left0 A1A0 A2A1 A3A2 A3left3" />
    </person>
    <person id="ped50" depart="50.00">
        <walk edges="C2B2 C1C2 C1D1" />
    </person>
    <vehicle id="car36" type="car" depart="50.40" departLane="best" departSpeed="max">
        <route edges="B1B0 B0C0 C0C1 C1C2 C2C3 C3B3" />
    </vehicle>
    <vehicle id="bike9" type="bike_bicycle" depart="50.40" departLane="best" departSpeed="max">
        <route edges="C1C2 C2B2 B2A2 A2A1 A1A0" />
    </vehicle>
    <person id="ped51" depart="51.00">
        <walk edges="D3right3 D2D3 D1D2 D0D1 C0D0 B0C0 A0B0 bottom0A0" />
    </person>
    <vehicle id="car37" type="car" depart="51.80" departLane="best" departSpeed="max">
        <route edges="right2D2 D2C2 C2B2 B2B3" />
    </vehicle>
    <person id="ped52" depart="52.00">
        <walk edges="C2C3 C3C2" />
    </person>
    <person id="ped53" depart="53.00">
        <walk edges="A0A1 A1A2" />
    </person>
    <vehicle id="car38" type="car" depart="53.20" departLane="best" departSpeed="max">
        <route edges="A3A2 A2B2 B2B1 B1A1" />
    </vehicle>
    <person id="ped54" depart="54.00">
        <walk edges="bottom2C0 C0C1 D1C1 right1D1" />
    </person>
    <vehicle id="car39" type="car" depart="54.60" departLane="best" departSpeed="max">
        <route edges="top3D3 D3D2 D2D1 D1D0 D0C0 C0bottom2" />
    </vehicle>
    <person id="ped55" depart="55.00">
        <walk edges="B2C2 B1B2 A1B1 left1A1" />
    </person>
    <vehicle id="car40" type="car" depart="56.00" departLane="best" departSpeed="max">
        <route edges="A0B0 B0C0 C0D0 D0bottom3" />
    </vehicle>
    <vehicle id="bike10" type="bike_bicycle" depart="56.00" departLane="best" departSpeed="max">
        <route edges="D3D2 D2C2 C2C1 C1C0 C0D0" />
    </vehicle>
    <person id="ped56" depart="56.00">
        <walk edges="left2A2 A2B2 B1B2 B0B1 B0C0" />
    </person>
    <person id="ped57" depart="57.00">
        <walk edges="A1A0 A1A2 A2A3" />
    </person>
    <vehicle id="car41" type="car" depart="57.40" departLane="best" departSpeed="max">
        <route edges="left3A3 A3B3 B3C3 C3C2 C2C1 C1C0 C0bottom2" />
    </vehicle>
    <person id="ped58" depart="58.00">
        <walk edges="C2D2 C1C2 C0C1 B0C0 B0bottom1" />
    </person>
    <vehicle id="car42" type="car" depart="58.80" departLane="best" departSpeed="max">
        <route edges="bottom2C0 C0C1 C1C2 C2C3 C3D3 D3right3" />
    </vehicle>
    <person id="ped59" depart="59.00">
        <walk edges="left3A3 A3B3 B3C3 C2C3" />
    </person>
    <person id="ped60" depart="60.00">
        <walk edges="C2D2 C2C3 D3C3" />
    </person>
    <vehicle id="car43" type="car" depart="60.20" departLane="best" departSpeed="max">
        <route edges="bottom3D0 D0C0 C0B0 B0A0 A0A1 A1A2 A2B2" />
    </vehicle>
    <person id="ped61" depart="61.00">
        <walk edges="D0D1 D1D2 D2D3 top3D3" />
    </person>
    <vehicle id="car44" type="car" depart="61.60" departLane="best" departSpeed="max">
        <route edges="top1B3 B3B2 B2C2 C2D2 D2right2" />
    </vehicle>
    <vehicle id="bike11" type="bike_bicycle" depart="61.60" departLane="best" departSpeed="max">
        <route edges="A2B2 B2B3 B3A3 A3left3" />
    </vehicle>
    <person id="ped62" depart="62.00">
        <walk edges="A1B1 B1C1 C1D1" />
    </person>
    <vehicle id="car45" type="car" depart="63.00" departLane="best" departSpeed="max">
        <route edges="D0C0 C0B0 B0B1 B1B2 B2B3 B3C3 C3C2" />
    </vehicle>
    <vehicle id="truck3" type="truck_truck" depart="63.00" departLane="best" departSpeed="max">
        <route edges="top3D3 D3D2 D2D1 D1D0 D0C0" />
    </vehicle>
    <vehicle id="moto3" type="moto_motorcycle" depart="63.00" departLane="best" departSpeed="max">
        <route edges="A1B1 B1C1 C1C2 C2D2" />
    </vehicle>
    <person id="ped63" depart="63.00">
        <walk edges="C3B3 B3A3 top0A3" />
    </person>
    <person id="ped64" depart="64.00">
        <walk edges="C0C1 C1C2 C2C3 C3B3 B3A3" />
    </person>
    <vehicle id="car46" type="car" depart="64.40" departLane="best" departSpeed="max">
        <route edges="right1D1 D1C1 C1C0 C0bottom2" />
    </vehicle>
    <person id="ped65" depart="65.00">
        <walk edges="B2A2 B2C2 C2D2 D1D2 D0D1 bottom3D0" />
    </person>
    <vehicle id="car47" type="car" depart="65.80" departLane="best" departSpeed="max">
        <route edges="right2D2 D2C2 C2C1 C1C0 C0bottom2" />
    </vehicle>
    <person id="ped66" depart="66.00">
        <walk edges="C1D1 C2C1 C2B2 B2A2 A2left2" />
    </person>
    <person id="ped67" depart="67.00">
        <walk edges="top1B3 A3B3 A2A3" />
    </person>
    <vehicle id="car48" type="car" depart="67.20" departLane="best" departSpeed="max">
        <route edges="A1A0 A0B0 B0C0 C0D0 D0D1 D1D2 D2D3 D3right3" />
    </vehicle>
    <vehicle id="bike12" type="bike_bicycle" depart="67.20" departLane="best" departSpeed="max">
        <route edges="C2C1 C1C0 C0D0 D0D1" />
    </vehicle>
    <person id="ped68" depart="68.00">
        <walk edges="C1B1 C2C1 D2C2 D2D3 D3right3" />
    </person>
    <vehicle id="car49" type="car" depart="68.60" departLane="best" departSpeed="max">
        <route edges="top0A3 A3A2 A2A1 A1B1 B1C1 C1D1 D1right1" />
    </vehicle>
    <person id="ped69" depart="69.00">
        <walk edges="bottom1B0 B0C0 C0D0" />
    </person>
    <vehicle id="car50" type="car" depart="70.00" departLane="best" departSpeed="max">
        <route edges="D0D1 D1C1 C1B1 B1A1 A1A0 A0left0" />
    </vehicle>
    <vehicle id="bus2" type="bus_bus" depart="70.00" departLane="best" departSpeed="max">
        <route edges="bottom2C0 C0C1 C1C2 C2C3 C3B3 B3top1" />
    </vehicle>
    <person id="ped70" depart="70.00">
        <walk edges="C3C2 C3D3 D3D2" />
    </person>
    <person id="ped71" depart="71.00">
        <walk edges="A1A2 A2A3 B3A3 C3B3 D3C3 D3top3" />
    </person>
    <vehicle id="car51" type="car" depart="71.40" departLane="best" departSpeed="max">
        <route edges="top0A3 A3B3 B3C3 C3D3 D3right3" />
    </vehicle>
    <person id="ped72" depart="72.00">
        <walk edges="D3right3 D2D3 D1D2 C1D1" />
    </person>
    <vehicle id="car52" type="car" depart="72.80" departLane="best" departSpeed="max">
        <route edges="B0A0 A0A1 A1A2 A2B2 B2B3 B3top1" />
    </vehicle>
    <vehicle id="bike13" type="bike_bicycle" depart="72.80" departLane="best" departSpeed="max">
        <route edges="B2A2 A2A1 A1B1" />
    </vehicle>
    <person id="ped73" depart="73.00">
        <walk edges="A2A3 A1A2 A0A1 A0B0 B0bottom1" />
    </person>
    <person id="ped74" depart="74.00">
        <walk edges="D3top3 C3D3 B3C3 A3B3" />
    </person>
    <vehicle id="car53" type="car" depart="74.20" departLane="best" departSpeed="max">
        <route edges="A3A2 A2A1 A1A0 A0B0 B0C0 C0D0 D0right0" />
    </vehicle>
    <person id="ped75" depart="75.00">
        <walk edges="A0B0 A1A0 A1left1" />
    </person>
    <vehicle id="car54" type="car" depart="75.60" departLane="best" departSpeed="max">
        <route edges="right2D2 D2C2 C2B2 B2A2 A2A1 A1left1" />
    </vehicle>
    <person id="ped76" depart="76.00">
        <walk edges="B1B2 B2C2 C2D2" />
    </person>
    <vehicle id="car55" type="car" depart="77.00" departLane="best" departSpeed="max">
        <route edges="bottom1B0 B0B1 B1B2 B2A2 A2left2" />
    </vehicle>
    <person id="ped77" depart="77.00">
        <walk edges="D1right1 right1D1" />
    </person>
    <person id="ped78" depart="78.00">
        <walk edges="top1B3 B3A3 A3top0" />
    </person>
    <vehicle id="car56" type="car" depart="78.40" departLane="best" departSpeed="max">
        <route edges="left0A0 A0B0 B0C0 C0D0 D0bottom3" />
    </vehicle>
    <vehicle id="bike14" type="bike_bicycle" depart="78.40" departLane="best" departSpeed="max">
        <route edges="B3B2 B2A2 A2A1 A1A0" />
    </vehicle>
    <person id="ped79" depart="79.00">
        <walk edges="D1D2 C1D1 B1C1 A1B1 A1A0 A0left0" />
    </person>
    <vehicle id="car57" type="car" depart="79.80" departLane="best" departSpeed="max">
        <route edges="C0C1 C1C2 C2B2 B2A2 A2A3 A3top0" />
    </vehicle>
    <person id="ped80" depart="80.00">
        <walk edges="B1B0 C1B1 C1C2" />
    </person>
    <person id="ped81" depart="81.00">
        <walk edges="A1A2 B2A2 C2B2 D2C2 D2D3 D3right3" />
    </person>
    <vehicle id="car58" type="car" depart="81.20" departLane="best" departSpeed="max">
        <route edges="bottom1B0 B0C0 C0D0" />
    </vehicle>
    <person id="ped82" depart="82.00">
        <walk edges="left2A2 B2A2 C2B2 D2C2" />
    </person>
    <vehicle id="car59" type="car" depart="82.60" departLane="best" departSpeed="max">
        <route edges="C1C2 C2C3 C3B3 B3A3 A3A2" />
    </vehicle>
    <person id="ped83" depart="83.00">
        <walk edges="C3top2 C2C3" />
    </person>
    <vehicle id="car60" type="car" depart="84.00" departLane="best" departSpeed="max">
        <route edges="C1C2 C2D2 D2right2" />
    </vehicle>
    <vehicle id="truck4" type="truck_truck" depart="84.00" departLane="best" departSpeed="max">
        <route edges="bottom0A0 A0A1 A1B1 B1C1" />
    </vehicle>
    <vehicle id="moto4" type="moto_motorcycle" depart="84.00" departLane="best" departSpeed="max">
        <route edges="B2A2 A2A1 A1B1 B1C1 C1D1 D1D0" />
    </vehicle>
    <vehicle id="bike15" type="bike_bicycle" depart="84.00" departLane="best" departSpeed="max">
        <route edges="B3A3 A3A2 A2A1 A1B1 B1C1 C1D1 D1right1" />
    </vehicle>
    <person id="ped84" depart="84.00">
        <walk edges="D3top3 C3D3" />
    </person>
    <person id="ped85" depart="85.00">
        <walk edges="C0B0 C1C0 D1C1 D1D2" />
    </person>
    <vehicle id="car61" type="car" depart="85.40" departLane="best" departSpeed="max">
        <route edges="top0A3 A3A2 A2A1 A1A0 A0left0" />
    </vehicle>
    <person id="ped86" depart="86.00">
        <walk edges="left3A3 A3B3 B3C3 C3D3 D2D3" />
    </person>
    <vehicle id="car62" type="car" depart="86.80" departLane="best" departSpeed="max">
        <route edges="C1D1 D1D2 D2C2 C2C3 C3top2" />
    </vehicle>
    <person id="ped87" depart="87.00">
        <walk edges="A1left1 A2A1 A3A2 B3A3 C3B3 D3C3 right3D3" />
    </person>
    <person id="ped88" depart="88.00">
        <walk edges="C2B2 B2A2" />
    </person>
    <vehicle id="car63" type="car" depart="88.20" departLane="best" departSpeed="max">
        <route edges="C1B1 B1A1 A1left1" />
    </vehicle>
    <person id="ped89" depart="89.00">
        <walk edges="top0A3 B3A3 C3B3 C2C3 C2D2" />
    </person>
    <vehicle id="car64" type="car" depart="89.60" departLane="best" departSpeed="max">
        <route edges="top2C3 C3C2 C2C1 C1C0" />
    </vehicle>
    <vehicle id="bike16" type="bike_bicycle" depart="89.60" departLane="best" departSpeed="max">
        <route edges="bottom1B0 B0B1 B1A1 A1A2 A2A3 A3B3" />
    </vehicle>
    <person id="ped90" depart="90.00">
        <walk edges="B3A3 A2A3 A2A1" />
    </person>
    <vehicle id="car65" type="car" depart="91.00" departLane="best" departSpeed="max">
        <route edges="right3D3 D3C3 C3B3 B3A3 A3A2 A2left2" />
    </vehicle>
    <person id="ped91" depart="91.00">
        <walk edges="right2D2 D1D2 D0D1 C0D0 B0C0 A0B0 left0A0" />
    </person>
    <person id="ped92" depart="92.00">
        <walk edges="D2right2 D3D2 D3C3 C3B3 B3A3" />
    </person>
    <vehicle id="car66" type="car" depart="92.40" departLane="best" departSpeed="max">
        <route edges="B0C0 C0C1 C1B1 B1B2 B2C2" />
    </vehicle>
    <person id="ped93" depart="93.00">
        <walk edges="B2C2 B1B2 A1B1 left1A1" />
    </person>
    <vehicle id="car67" type="car" depart="93.80" departLane="best" departSpeed="max">
        <route edges="bottom1B0 B0B1 B1B2 B2B3 B3top1" />
    </vehicle>
    <person id="ped94" depart="94.00">
        <walk edges="right2D2 D1D2 D0D1 D0bottom3" />
    </person>
    <person id="ped95" depart="95.00">
        <walk edges="B1B0 B0A0" />
    </person>
    <vehicle id="car68" type="car" depart="95.20" departLane="best" departSpeed="max">
        <route edges="right1D1 D1C1 C1C2 C2C3 C3top2" />
    </vehicle>
    <vehicle id="bike17" type="bike_bicycle" depart="95.20" departLane="best" departSpeed="max">
        <route edges="A2B2 B2B3 B3A3 A3top0" />
    </vehicle>
    <person id="ped96" depart="96.00">
        <walk edges="B0A0 left0A0" />
    </person>
    <vehicle id="car69" type="car" depart="96.60" departLane="best" departSpeed="max">
        <route edges="top3D3 D3C3 C3B3 B3A3 A3A2 A2A1 A1A0" />
    </vehicle>
    <person id="ped97" depart="97.00">
        <walk edges="bottom1B0 B0B1 B1B2 B2B3 B3A3 top0A3" />
    </person>
    <vehicle id="car70" type="car" depart="98.00" departLane="best" departSpeed="max">
        <route edges="C0B0 B0A0 A0A1 A1A2 A2A3 A3B3 B3B2" />
    </vehicle>
    <person id="ped98" depart="98.00">
        <walk edges="C0bottom2 C0C1 C1C2 D2C2 D2D3 D3right3" />
    </person>
    <person id="ped99" depart="99.00">
        <walk edges="B2B1 C1B1 C1D1 D1D0" />
    </person>
    <vehicle id="car71" type="car" depart="99.40" departLane="best" departSpeed="max">
        <route edges="bottom1B0 B0B1 B1B2 B2B3 B3A3 A3top0" />
    </vehicle>
    <person id="ped100" depart="100.00">
        <walk edges="A3A2 B2A2 C2B2 C1C2" />
    </person>
    <vehicle id="car72" type="car" depart="100.80" departLane="best" departSpeed="max">
        <route edges="C2B2 B2B3 B3C3 C3D3 D3right3" />
    </vehicle>
    <vehicle id="bike18" type="bike_bicycle" depart="100.80" departLane="best" departSpeed="max">
        <route edges="D0D1 D1D2 D2D3 D3C3 C3C2" />
    </vehicle>
    <person id="ped101" depart="101.00">
        <walk edges="A0bottom0 A1A0 left1A1" />
    </person>
    <person id="ped102" depart="102.00">
        <walk edges="C2C1 D1C1 D0D1" />
    </person>
    <vehicle id="car73" type="car" depart="102.20" departLane="best" departSpeed="max">
        <route edges="bottom1B0 B0B1 B1C1 C1D1 D1D2 D2D3" />
    </vehicle>
    <person id="ped103" depart="103.00">
        <walk edges="left0A0 B0A0 B0B1 B1C1" />
    </person>
    <vehicle id="car74" type="car" depart="103.60" departLane="best" departSpeed="max">
        <route edges="top3D3 D3D2 D2D1 D1right1" />
    </vehicle>
    <person id="ped104" depart="104.00">
        <walk edges="B2A2 C2B2 D2C2 right2D2" />
    </person>
    <vehicle id="car75" type="car" depart="105.00" departLane="best" departSpeed="max">
        <route edges="bottom2C0 C0C1 C1C2 C2B2 B2A2 A2left2" />
    </vehicle>
    <vehicle id="bus3" type="bus_bus" depart="105.00" departLane="best" departSpeed="max">
        <route edges="A1A0 A0B0 B0B1 B1B2 B2C2" />
    </vehicle>
    <vehicle id="truck5" type="truck_truck" depart="105.00" departLane="best" departSpeed="max">
        <route edges="right0D0 D0C0 C0B0 B0B1" />
    </vehicle>
    <vehicle id="moto5" type="moto_motorcycle" depart="105.00" departLane="best" departSpeed="max">
        <route edges="right1D1 D1C1 C1B1 B1A1 A1A2 A2left2" />
    </vehicle>
    <person id="ped105" depart="105.00">
        <walk edges="C0C1 C1D1" />
    </person>
    <person id="ped106" depart="106.00">
        <walk edges="top0A3 B3A3 B2B3 C2B2" />
    </person>
    <vehicle id="car76" type="car" depart="106.40" departLane="best" departSpeed="max">
        <route edges="bottom0A0 A0A1 A1A2 A2A3 A3B3 B3C3 C3D3 D3top3" />
    </vehicle>
    <vehicle id="bike19" type="bike_bicycle" depart="106.40" departLane="best" departSpeed="max">
        <route edges="D2C2 C2B2 B2A2 A2A1 A1A0" />
    </vehicle>
    <person id="ped107" depart="107.00">
        <walk edges="C2C1 B2C2 B2B1" />
    </person>
    <vehicle id="car77" type="car" depart="107.80" departLane="best" departSpeed="max">
        <route edges="bottom2C0 C0C1 C1B1 B1B2 B2B3" />
    </vehicle>
    <person id="ped108" depart="108.00">
        <walk edges="A0B0 C0B0 D0C0" />
    </person>
    <person id="ped109" depart="109.00">
        <walk edges="left1A1 A1A0 left0A0" />
    </person>
    <vehicle id="car78" type="car" depart="109.20" departLane="best" departSpeed="max">
        <route edges="left0A0 A0B0 B0C0 C0D0 D0bottom3" />
    </vehicle>
    <person id="ped110" depart="110.00">
        <walk edges="right1D1 D1D2 D2D3 D3C3 C3top2" />
    </person>
    <vehicle id="car79" type="car" depart="110.60" departLane="best" departSpeed="max">
        <route edges="B2B3 B3A3 A3top0" />
    </vehicle>
    <person id="ped111" depart="111.00">
        <walk edges="C3top2 D3C3 D2D3 D1D2 D0D1" />
    </person>
    <vehicle id="car80" type="car" depart="112.00" departLane="best" departSpeed="max">
        <route edges="top3D3 D3D2 D2D1 D1C1 C1C2" />
    </vehicle>
    <vehicle id="bike20" type="bike_bicycle" depart="112.00" departLane="best" departSpeed="max">
        <route edges="B2B1 B1A1 A1left1" />
    </vehicle>
    <person id="ped112" depart="112.00">
        <walk edges="C1B1 C2C1 C3C2 C3B3" />
    </person>
    <person id="ped113" depart="113.00">
        <walk edges="D1D2 D2C2 C3C2 B3C3" />
    </person>
    <vehicle id="car81" type="car" depart="113.40" departLane="best" departSpeed="max">
        <route edges="left0A0 A0B0 B0C0 C0D0 D0right0" />
    </vehicle>
    <person id="ped114" depart="114.00">
        <walk edges="A0left0 B0A0 C0B0 D0C0 D0D1" />
    </person>
    <vehicle id="car82" type="car" depart="114.80" departLane="best" departSpeed="max">
        <route edges="A2B2 B2B1 B1C1 C1C2" />
    </vehicle>
    <person id="ped115" depart="115.00">
        <walk edges="A3left3 A2A3 A1A2 A1B1" />
    </person>
    <person id="ped116" depart="116.00">
        <walk edges="C0B0 B0B1" />
    </person>
    <vehicle id="car83" type="car" depart="116.20" departLane="best" departSpeed="max">
        <route edges="B2C2 C2D2 D2D3 D3right3" />
    </vehicle>
    <person id="ped117" depart="117.00">
        <walk edges="A3left3 B3A3 C3B3 C3top2" />
    </person>
    <vehicle id="car84" type="car" depart="117.60" departLane="best" departSpeed="max">
        <route edges="B0A0 A0A1 A1A2 A2left2" />
    </vehicle>
    <vehicle id="bike21" type="bike_bicycle" depart="117.60" departLane="best" departSpeed="max">
        <route edges="C3B3 B3B2 B2B1 B1C1" />
    </vehicle>
    <person id="ped118" depart="118.00">
        <walk edges="A0A1 A1A2 A2left2" />
    </person>
    <vehicle id="car85" type="car" depart="119.00" departLane="best" departSpeed="max">
        <route edges="left1A1 A1B1 B1C1 C1C2 C2C3 C3top2" />
    </vehicle>
    <person id="ped119" depart="119.00">
        <walk edges="A1A2 A2A3 B3A3 B3top1" />
    </person>
    <person id="ped120" depart="120.00">
        <walk edges="B3C3 C3D3 D2D3 D2right2" />
    </person>
    <vehicle id="car86" type="car" depart="120.40" departLane="best" departSpeed="max">
        <route edges="C1D1 D1D0 D0C0 C0C1 C1B1 B1A1 A1left1" />
    </vehicle>
    <person id="ped121" depart="121.00">
        <walk edges="D0bottom3 D0D1 D1D2 D2D3" />
    </person>
    <vehicle id="car87" type="car" depart="121.80" departLane="best" departSpeed="max">
        <route edges="left1A1 A1B1 B1B2 B2C2 C2D2" />
    </vehicle>
    <person id="ped122" depart="122.00">
        <walk edges="C2B2 A2B2 A2A1" />
    </person>
    <person id="ped123" depart="123.00">
        <walk edges="D3top3 D3D2 D2D1 C1D1 C1C0 C0B0" />
    </person>
    <vehicle id="car88" type="car" depart="123.20" departLane="best" departSpeed="max">
        <route edges="bottom1B0 B0B1 B1C1 C1C2" />
    </vehicle>
    <vehicle id="bike22" type="bike_bicycle" depart="123.20" departLane="best" departSpeed="max">
        <route edges="bottom0A0 A0B0 B0C0 C0C1 C1B1" />
    </vehicle>
    <person id="ped124" depart="124.00">
        <walk edges="left3A3 A3A2 A2A1" />
    </person>
    <vehicle id="car89" type="car" depart="124.60" departLane="best" departSpeed="max">
        <route edges="bottom3D0 D0D1 D1D2 D2D3 D3right3" />
    </vehicle>
    <person id="ped125" depart="125.00">
        <walk edges="D0D1 right0D0" />
    </person>
    <vehicle id="car90" type="car" depart="126.00" departLane="best" departSpeed="max">
        <route edges="A3B3 B3C3" />
    </vehicle>
    <vehicle id="truck6" type="truck_truck" depart="126.00" departLane="best" departSpeed="max">
        <route edges="A3B3 B3C3 C3D3 D3D2 D2D1 D1right1" />
    </vehicle>
    <vehicle id="moto6" type="moto_motorcycle" depart="126.00" departLane="best" departSpeed="max">
        <route edges="top0A3 A3A2 A2A1 A1A0 A0B0 B0C0 C0D0 D0bottom3" />
    </vehicle>
    <person id="ped126" depart="126.00">
        <walk edges="C1D1 C0C1 C0bottom2" />
    </person>
    <person id="ped127" depart="127.00">
        <walk edges="bottom2C0 C0C1 C1C2 C2C3 C3B3 B3top1" />
    </person>
    <vehicle id="car91" type="car" depart="127.40" departLane="best" departSpeed="max">
        <route edges="C2C3 C3D3 D3right3" />
    </vehicle>
    <person id="ped128" depart="128.00">
        <walk edges="C2B2 C1C2 C0C1 C0D0" />
    </person>
    <vehicle id="car92" type="car" depart="128.80" departLane="best" departSpeed="max">
        <route edges="top0A3 A3A2 A2B2 B2C2 C2D2 D2right2" />
    </vehicle>
    <vehicle id="bike23" type="bike_bicycle" depart="128.80" departLane="best" departSpeed="max">
        <route edges="C3D3 D3D2 D2D1 D1C1 C1B1 B1A1 A1A2 A2B2" />
    </vehicle>
    <person id="ped129" depart="129.00">
        <walk edges="right1D1 D1C1 C1B1 B2B1" />
    </person>
    <person id="ped130" depart="130.00">
        <walk edges="bottom3D0 D0D1 D1C1 C1B1 B2B1 A2B2" />
    </person>
    <vehicle id="car93" type="car" depart="130.20" departLane="best" departSpeed="max">
        <route edges="D3D2 D2C2 C2B2 B2A2 A2A1" />
    </vehicle>
    <person id="ped131" depart="131.00">
        <walk edges="D2D1 C1D1" />
    </person>
    <vehicle id="car94" type="car" depart="131.60" departLane="best" departSpeed="max">
        <route edges="right3D3 D3D2 D2D1 D1D0 D0bottom3" />
    </vehicle>
    <person id="ped132" depart="132.00">
        <walk edges="D0right0 D1D0 D1C1 C1B1 B1A1 A2A1" />
    </person>
    <vehicle id="car95" type="car" depart="133.00" departLane="best" departSpeed="max">
        <route edges="left2A2 A2B2 B2C2 C2D2 D2D3 D3top3" />
    </vehicle>
    <person id="ped133" depart="133.00">
        <walk edges="C1C2 C2C3 C3B3 top1B3" />
    </person>
    <person id="ped134" depart="134.00">
        <walk edges="B3A3 A2A3 A1A2 A0A1 A0bottom0" />
    </person>
    <vehicle id="car96" type="car" depart="134.40" departLane="best" departSpeed="max">
        <route edges="left3A3 A3A2 A2A1 A1A0 A0B0" />
    </vehicle>
    <vehicle id="bike24" type="bike_bicycle" depart="134.40" departLane="best" departSpeed="max">
        <route edges="C2D2 D2D1 D1C1 C1B1 B1A1 A1A0" />
    </vehicle>
    <person id="ped135" depart="135.00">
        <walk edges="D0D1 C1D1 B1C1 A1B1" />
    </person>
    <vehicle id="car97" type="car" depart="135.80" departLane="best" departSpeed="max">
        <route edges="right3D3 D3C3 C3B3 B3A3 A3top0" />
    </vehicle>
    <person id="ped136" depart="136.00">
        <walk edges="B0B1 C0B0 D0C0 D0right0" />
    </person>
    <person id="ped137" depart="137.00">
        <walk edges="C2B2 C2D2 D2D1" />
    </person>
    <vehicle id="car98" type="car" depart="137.20" departLane="best" departSpeed="max">
        <route edges="left3A3 A3B3 B3C3 C3D3 D3right3" />
    </vehicle>
    <person id="ped138" depart="138.00">
        <walk edges="D3D2 D2C2 C2B2 B2A2" />
    </person>
    <vehicle id="car99" type="car" depart="138.60" departLane="best" departSpeed="max">
        <route edges="B1A1 A1A0 A0B0 B0C0 C0bottom2" />
    </vehicle>
    <person id="ped139" depart="139.00">
        <walk edges="D0C0 D1D0 right1D1" />
    </person>
    <vehicle id="car100" type="car" depart="140.00" departLane="best" departSpeed="max">
        <route edges="right0D0 D0C0 C0B0 B0A0 A0A1 A1A2 A2left2" />
    </vehicle>
    <vehicle id="bus4" type="bus_bus" depart="140.00" departLane="best" departSpeed="max">
        <route edges="D3D2 D2D1" />
    </vehicle>
    <vehicle id="bike25" type="bike_bicycle" depart="140.00" departLane="best" departSpeed="max">
        <route edges="A2A3 A3B3 B3C3 C3C2 C2C1 C1D1 D1D2" />
    </vehicle>
    <person id="ped140" depart="140.00">
        <walk edges="A1A0 B1A1 C1B1 D1C1 D2D1" />
    </person>
    <person id="ped141" depart="141.00">
        <walk edges="C1D1 C0C1 B0C0 B0bottom1" />
    </person>
    <vehicle id="car101" type="car" depart="141.40" departLane="best" departSpeed="max">
        <route edges="bottom2C0 C0C1 C1C2 C2D2 D2right2" />
    </vehicle>
    <person id="ped142" depart="142.00">
        <walk edges="D0C0 C0B0 B0A0 A0A1" />
    </person>
    <vehicle id="car102" type="car" depart="142.80" departLane="best" departSpeed="max">
        <route edges="top0A3 A3A2 A2A1 A1A0 A0left0" />
    </vehicle>
    <person id="ped143" depart="143.00">
        <walk edges="left1A1 A1B1 B1C1 C0C1 D0C0" />
    </person>
    <person id="ped144" depart="144.00">
        <walk edges="D0bottom3 D1D0 D2D1 D3D2 D3C3 C3B3" />
    </person>
    <vehicle id="car103" type="car" depart="144.20" departLane="best" departSpeed="max">
        <route edges="bottom1B0 B0B1 B1B2 B2B3 B3A3 A3top0" />
    </vehicle>
    <person id="ped145" depart="145.00">
        <walk edges="bottom0A0 A0A1 A2A1" />
    </person>
    <vehicle id="car104" type="car" depart="145.60" departLane="best" departSpeed="max">
        <route edges="A0A1 A1B1 B1C1 C1C0 C0D0 D0right0" />
    </vehicle>
    <vehicle id="bike26" type="bike_bicycle" depart="145.60" departLane="best" departSpeed="max">
        <route edges="B0B1 B1C1 C1C0 C0B0 B0A0 A0A1" />
    </vehicle>
    <person id="ped146" depart="146.00">
        <walk edges="A1A2 A2A3 B3A3 C3B3 C3top2" />
    </person>
    <vehicle id="car105" type="car" depart="147.00" departLane="best" departSpeed="max">
        <route edges="right1D1 D1C1 C1C0 C0bottom2" />
    </vehicle>
    <vehicle id="truck7" type="truck_truck" depart="147.00" departLane="best" departSpeed="max">
        <route edges="left2A2 A2A1 A1B1" />
    </vehicle>
    <vehicle id="moto7" type="moto_motorcycle" depart="147.00" departLane="best" departSpeed="max">
        <route edges="right0D0 D0D1 D1D2 D2D3 D3right3" />
    </vehicle>
    <person id="ped147" depart="147.00">
        <walk edges="B0bottom1 B0A0 A1A0 left1A1" />
    </person>
    <person id="ped148" depart="148.00">
        <walk edges="A1B1 C1B1 C2C1" />
    </person>
    <vehicle id="car106" type="car" depart="148.40" departLane="best" departSpeed="max">
        <route edges="A3B3 B3C3 C3D3 D3D2 D2right2" />
    </vehicle>
    <person id="ped149" depart="149.00">
        <walk edges="D2D1 C1D1 B1C1 A1B1" />
    </person>
    <vehicle id="car107" type="car" depart="149.80" departLane="best" departSpeed="max">
        <route edges="top1B3 B3B2 B2B1 B1B0 B0C0 C0bottom2" />
    </vehicle>
    <person id="ped150" depart="150.00">
        <walk edges="A2B2 B3B2 B3top1" />
    </person>
    <person id="ped151" depart="151.00">
        <walk edges="B2C2 B3B2 B3A3 top0A3" />
    </person>
    <vehicle id="car108" type="car" depart="151.20" departLane="best" departSpeed="max">
        <route edges="right3D3 D3D2 D2D1 D1C1 C1C2" />
    </vehicle>
    <vehicle id="bike27" type="bike_bicycle" depart="151.20" departLane="best" departSpeed="max">
        <route edges="D2D3 D3C3 C3B3 B3A3 A3A2 A2left2" />
    </vehicle>
    <person id="ped152" depart="152.00">
        <walk edges="B1C1 C1D1 D0D1 D0right0" />
    </person>
    <vehicle id="car109" type="car" depart="152.60" departLane="best" departSpeed="max">
        <route edges="B2B1 B1A1 A1left1" />
    </vehicle>
    <person id="ped153" depart="153.00">
        <walk edges="D1D2 C2D2 B2C2" />
    </person>
    <vehicle id="car110" type="car" depart="154.00" departLane="best" departSpeed="max">
        <route edges="D0D1 D1D2 D2right2" />
    </vehicle>
    <person id="ped154" depart="154.00">
        <walk edges="A1left1 B1A1 B2B1" />
    </person>
    <person id="ped155" depart="155.00">
        <walk edges="A0bottom0 bottom0A0" />
    </person>
    <vehicle id="car111" type="car" depart="155.40" departLane="best" departSpeed="max">
        <route edges="top1B3 B3B2 B2A2 A2left2" />
    </vehicle>
    <person id="ped156" depart="156.00">
        <walk edges="A2B2 B2B3" />
    </person>
    <vehicle id="car112" type="car" depart="156.80" departLane="best" departSpeed="max">
        <route edges="C2B2 B2B1 B1A1 A1A2" />
    </vehicle>
    <vehicle id="bike28" type="bike_bicycle" depart="156.80" departLane="best" departSpeed="max">
        <route edges="B2B3 B3C3 C3C2 C2C1 C1B1" />
    </vehicle>
    <person id="ped157" depart="157.00">
        <walk edges="top1B3 C3B3 C2C3 C1C2 C0C1 bottom2C0" />
    </person>
    <person id="ped158" depart="158.00">
        <walk edges="D3D2 D2D1 D1D0" />
    </person>
    <vehicle id="car113" type="car" depart="158.20" departLane="best" departSpeed="max">
        <route edges="bottom0A0 A0A1 A1A2 A2B2 B2C2 C2D2" />
    </vehicle>
    <person id="ped159" depart="159.00">
        <walk edges="right3D3 D2D3 D1D2 D0D1 C0D0" />
    </person>
    <vehicle id="car114" type="car" depart="159.60" departLane="best" departSpeed="max">
        <route edges="B2B3 B3C3 C3D3 D3right3" />
    </vehicle>
    <person id="ped160" depart="160.00">
        <walk edges="C2D2 C2C3 D3C3" />
    </person>
    <vehicle id="car115" type="car" depart="161.00" departLane="best" departSpeed="max">
        <route edges="top0A3 A3B3 B3C3 C3D3 D3top3" />
    </vehicle>
    <person id="ped161" depart="161.00">
        <walk edges="D1D2 D2D3 D3C3 C3B3 B3A3" />
    </person>
    <person id="ped162" depart="162.00">
        <walk edges="C2C1 C0C1 C0D0" />
    </person>
    <vehicle id="car116" type="car" depart="162.40" departLane="best" departSpeed="max">
        <route edges="A1A2 A2B2 B2C2 C2D2 D2D1 D1D0 D0bottom3" />
    </vehicle>
    <vehicle id="bike29" type="bike_bicycle" depart="162.40" departLane="best" departSpeed="max">
        <route edges="top0A3 A3A2 A2A1 A1A0 A0B0" />
    </vehicle>
    <person id="ped163" depart="163.00">
        <walk edges="C0bottom2 C0C1 D1C1 D1D2" />
    </person>
    <vehicle id="car117" type="car" depart="163.80" departLane="best" departSpeed="max">
        <route edges="D1D2 D2D3 D3right3" />
    </vehicle>
    <person id="ped164" depart="164.00">
        <walk edges="D2D3 D2D1 D1D0 C0D0 B0C0 A0B0" />
    </person>
    <person id="ped165" depart="165.00">
        <walk edges="top1B3 B3B2 B2B1 A1B1 A1A0 A0left0" />
    </person>
    <vehicle id="car118" type="car" depart="165.20" departLane="best" departSpeed="max">
        <route edges="right3D3 D3C3 C3B3 B3A3 A3left3" />
    </vehicle>
    <person id="ped166" depart="166.00">
        <walk edges="right3D3 D2D3 D1D2 D0D1 right0D0" />
    </person>
    <vehicle id="car119" type="car" depart="166.60" departLane="best" departSpeed="max">
        <route edges="right2D2 D2C2 C2C1 C1B1 B1A1 A1A2" />
    </vehicle>
    <person id="ped167" depart="167.00">
        <walk edges="C0bottom2 C0C1 C1C2 C2C3 C3D3" />
    </person>
    <vehicle id="car120" type="car" depart="168.00" departLane="best" departSpeed="max">
        <route edges="top0A3 A3B3 B3C3 C3D3 D3D2 D2D1" />
    </vehicle>
    <vehicle id="truck8" type="truck_truck" depart="168.00" departLane="best" departSpeed="max">
        <route edges="A3A2 A2A1 A1A0" />
    </vehicle>
    <vehicle id="moto8" type="moto_motorcycle" depart="168.00" departLane="best" departSpeed="max">
        <route edges="right1D1 D1C1 C1C0 C0B0 B0A0" />
    </vehicle>
    <vehicle id="bike30" type="bike_bicycle" depart="168.00" departLane="best" departSpeed="max">
        <route edges="D1D0 D0C0 C0B0 B0A0 A0bottom0" />
    </vehicle>
    <person id="ped168" depart="168.00">
        <walk edges="A1left1 A2A1 B2A2 B2B3" />
    </person>
    <person id="ped169" depart="169.00">
        <walk edges="D2right2 D1D2 C1D1 B1C1 A1B1 A1A0" />
    </person>
    <vehicle id="car121" type="car" depart="169.40" departLane="best" departSpeed="max">
        <route edges="bottom2C0 C0C1 C1C2 C2C3 C3B3 B3A3 A3top0" />
    </vehicle>
    <person id="ped170" depart="170.00">
        <walk edges="top2C3 D3C3" />
    </person>
    <vehicle id="car122" type="car" depart="170.80" departLane="best" departSpeed="max">
        <route edges="right2D2 D2C2 C2B2 B2A2 A2A3 A3B3" />
    </vehicle>
    <person id="ped171" depart="171.00">
        <walk edges="right1D1 D1D0" />
    </person>
    <person id="ped172" depart="172.00">
        <walk edges="C1C0 D1C1 right1D1" />
    </person>
    <vehicle id="car123" type="car" depart="172.20" departLane="best" departSpeed="max">
        <route edges="D1D2 D2D3" />
    </vehicle>
    <person id="ped173" depart="173.00">
        <walk edges="C2C1 D1C1 D1right1" />
    </person>
    <vehicle id="car124" type="car" depart="173.60" departLane="best" departSpeed="max">
        <route edges="top3D3 D3C3 C3B3 B3A3 A3top0" />
    </vehicle>
    <vehicle id="bike31" type="bike_bicycle" depart="173.60" departLane="best" departSpeed="max">
        <route edges="bottom1B0 B0B1 B1C1" />
    </vehicle>
    <person id="ped174" depart="174.00">
        <walk edges="A2A3 B2A2 C2B2 D2C2 D1D2 right1D1" />
    </person>
    <vehicle id="car125" type="car" depart="175.00" departLane="best" departSpeed="max">
        <route edges="left2A2 A2B2 B2B1 B1C1" />
    </vehicle>
    <vehicle id="bus5" type="bus_bus" depart="175.00" departLane="best" departSpeed="max">
        <route edges="left0A0 A0B0 B0C0 C0D0 D0right0" />
    </vehicle>
    <person id="ped175" depart="175.00">
        <walk edges="A3top0 A2A3 A1A2 A0A1 A0bottom0" />
    </person>
    <person id="ped176" depart="176.00">
        <walk edges="C1D1 right1D1" />
    </person>
    <vehicle id="car126" type="car" depart="176.40" departLane="best" departSpeed="max">
        <route edges="top3D3 D3D2 D2D1 D1D0 D0C0 C0bottom2" />
    </vehicle>
    <person id="ped177" depart="177.00">
        <walk edges="D1D2 D3D2" />
    </person>
    <vehicle id="car127" type="car" depart="177.80" departLane="best" departSpeed="max">
        <route edges="top2C3 C3C2 C2B2 B2A2 A2A1 A1B1" />
    </vehicle>
    <person id="ped178" depart="178.00">
        <walk edges="A1A2 A2B2 B2C2 C2D2 D2right2" />
    </person>
    <person id="ped179" depart="179.00">
        <walk edges="right0D0 D0C0 C1C0 B1C1" />
    </person>
    <vehicle id="car128" type="car" depart="179.20" departLane="best" departSpeed="max">
        <route edges="top3D3 D3C3 C3B3 B3A3 A3A2 A2B2" />
    </vehicle>
    <vehicle id="bike32" type="bike_bicycle" depart="179.20" departLane="best" departSpeed="max">
        <route edges="A2A1 A1B1 B1C1 C1C2 C2B2 B2B1" />
    </vehicle>
    <person id="ped180" depart="180.00">
        <walk edges="D0right0 C0D0 B0C0 A0B0 left0A0" />
    </person>
    <vehicle id="car129" type="car" depart="180.60" departLane="best" departSpeed="max">
        <route edges="top3D3 D3C3 C3B3 B3A3 A3left3" />
    </vehicle>
    <person id="ped181" depart="181.00">
        <walk edges="A0A1 B1A1 B1B2 B2C2" />
    </person>
    <vehicle id="car130" type="car" depart="182.00" departLane="best" departSpeed="max">
        <route edges="right1D1 D1C1 C1C0 C0B0 B0A0" />
    </vehicle>
    <person id="ped182" depart="182.00">
        <walk edges="A3top0 B3A3 B2B3 B1B2 B0B1" />
    </person>
    <person id="ped183" depart="183.00">
        <walk edges="right0D0 D0D1 D1C1 C1B1 B2B1 A2B2" />
    </person>
    <vehicle id="car131" type="car" depart="183.40" departLane="best" departSpeed="max">
        <route edges="left1A1 A1B1 B1B0 B0C0 C0C1" />
    </vehicle>
    <person id="ped184" depart="184.00">
        <walk edges="top1B3 C3B3 D3C3 D2D3 D1D2 D0D1" />
    </person>
    <vehicle id="car132" type="car" depart="184.80" departLane="best" departSpeed="max">
        <route edges="bottom0A0 A0A1 A1B1 B1C1 C1C0" />
    </vehicle>
    <vehicle id="bike33" type="bike_bicycle" depart="184.80" departLane="best" departSpeed="max">
        <route edges="D1D0 D0C0 C0B0 B0B1 B1B2 B2A2 A2A1" />
    </vehicle>
    <person id="ped185" depart="185.00">
        <walk edges="D3top3 D2D3 D1D2 D0D1 C0D0 B0C0 bottom1B0" />
    </person>
    <person id="ped186" depart="186.00">
        <walk edges="B2A2 B2C2 C1C2 C1D1 D1D0" />
    </person>
    <vehicle id="car133" type="car" depart="186.20" departLane="best" departSpeed="max">
        <route edges="C2C1 C1C0 C0D0 D0bottom3" />
    </vehicle>
    <person id="ped187" depart="187.00">
        <walk edges="C0C1 C1C2 C2C3 D3C3" />
    </person>
    <vehicle id="car134" type="car" depart="187.60" departLane="best" departSpeed="max">
        <route edges="A0A1 A1A2 A2A3 A3B3 B3C3 C3D3 D3right3" />
    </vehicle>
    <person id="ped188" depart="188.00">
        <walk edges="top1B3 B3B2 B2B1 A1B1 A1A0 A0left0" />
    </person>
    <vehicle id="car135" type="car" depart="189.00" departLane="best" departSpeed="max">
        <route edges="left0A0 A0B0 B0C0 C0D0 D0bottom3" />
    </vehicle>
    <vehicle id="truck9" type="truck_truck" depart="189.00" departLane="best" departSpeed="max">
        <route edges="top2C3 C3C2 C2C1 C1B1 B1A1 A1A2" />
    </vehicle>
    <vehicle id="moto9" type="moto_motorcycle" depart="189.00" departLane="best" departSpeed="max">
        <route edges="bottom0A0 A0A1 A1A2 A2B2 B2C2 C2D2 D2right2" />
    </vehicle>
    <person id="ped189" depart="189.00">
        <walk edges="C3C2 D2C2 D1D2 D1right1" />
    </person>
    <person id="ped190" depart="190.00">
        <walk edges="C1D1 B1C1 B1B0" />
    </person>
    <vehicle id="car136" type="car" depart="190.40" departLane="best" departSpeed="max">
        <route edges="right1D1 D1C1 C1C2 C2C3 C3top2" />
    </vehicle>
    <vehicle id="bike34" type="bike_bicycle" depart="190.40" departLane="best" departSpeed="max">
        <route edges="C0B0 B0B1 B1C1 C1C0 C0D0 D0D1" />
    </vehicle>
    <person id="ped191" depart="191.00">
        <walk edges="A1A0 A0B0" />
    </person>
    <vehicle id="car137" type="car" depart="191.80" departLane="best" departSpeed="max">
        <route edges="D3C3 C3C2 C2C1 C1C0 C0B0 B0A0 A0left0" />
    </vehicle>
    <person id="ped192" depart="192.00">
        <walk edges="A3top0 B3A3 C3B3 C2C3 C1C2 C0C1" />
    </person>
    <person id="ped193" depart="193.00">
        <walk edges="C2C1 B2C2" />
    </person>
    <vehicle id="car138" type="car" depart="193.20" departLane="best" departSpeed="max">
        <route edges="left3A3 A3A2 A2A1 A1A0 A0B0 B0C0" />
    </vehicle>
    <person id="ped194" depart="194.00">
        <walk edges="top1B3 B3B2 B2B1 A1B1 left1A1" />
    </person>
    <vehicle id="car139" type="car" depart="194.60" departLane="best" departSpeed="max">
        <route edges="right0D0 D0C0 C0B0 B0A0 A0A1 A1A2 A2A3 A3top0" />
    </vehicle>
    <person id="ped195" depart="195.00">
        <walk edges="top3D3 D3D2 D2D1 D1D0 D0bottom3" />
    </person>
    <vehicle id="car140" type="car" depart="196.00" departLane="best" departSpeed="max">
        <route edges="D0D1 D1D2 D2C2 C2B2 B2A2" />
    </vehicle>
    <vehicle id="bike35" type="bike_bicycle" depart="196.00" departLane="best" departSpeed="max">
        <route edges="left0A0 A0B0 B0B1 B1B2 B2B3 B3C3 C3D3" />
    </vehicle>
    <person id="ped196" depart="196.00">
        <walk edges="C0bottom2 bottom2C0" />
    </person>
    <person id="ped197" depart="197.00">
        <walk edges="top3D3 D3D2 C2D2 B2C2 A2B2 A1A2" />
    </person>
    <vehicle id="car141" type="car" depart="197.40" departLane="best" departSpeed="max">
        <route edges="bottom0A0 A0A1 A1A2 A2A3 A3top0" />
    </vehicle>
    <person id="ped198" depart="198.00">
        <walk edges="C1C0 C1B1 B1A1 A1A2" />
    </person>
    <vehicle id="car142" type="car" depart="198.80" departLane="best" departSpeed="max">
        <route edges="A0A1 A1A2 A2A3 A3top0" />
    </vehicle>
    <person id="ped199" depart="199.00">
        <walk edges="A3A2 B2A2 B1B2 B0B1 B0C0" />
    </person>
    <person id="ped200" depart="200.00">
        <walk edges="C0C1 C1C2 C2C3 D3C3 D3top3" />
    </person>
    <vehicle id="car143" type="car" depart="200.20" departLane="best" departSpeed="max">
        <route edges="bottom1B0 B0B1 B1C1 C1C2" />
    </vehicle>
    <person id="ped201" depart="201.00">
        <walk edges="B1C1 B2B1 B2A2 A2A3" />
    </person>
    <vehicle id="car144" type="car" depart="201.60" departLane="best" departSpeed="max">
        <route edges="bottom1B0 B0B1 B1B2 B2A2 A2left2" />
    </vehicle>
    <vehicle id="bike36" type="bike_bicycle" depart="201.60" departLane="best" departSpeed="max">
        <route edges="C1D1 D1D2 D2D3 D3C3 C3C2" />
    </vehicle>
    <person id="ped202" depart="202.00">
        <walk edges="C3C2 C2C1 B1C1 A1B1 A0A1" />
    </person>
    <vehicle id="car145" type="car" depart="203.00" departLane="best" departSpeed="max">
        <route edges="bottom2C0 C0C1 C1C2 C2D2 D2right2" />
    </vehicle>
    <person id="ped203" depart="203.00">
        <walk edges="C1C0 C2C1 C3C2 C3B3 top1B3" />
    </person>
    <person id="ped204" depart="204.00">
        <walk edges="B2B3 C2B2 D2C2 D1D2 D0D1 right0D0" />
    </person>
    <vehicle id="car146" type="car" depart="204.40" departLane="best" departSpeed="max">
        <route edges="right2D2 D2C2 C2B2 B2A2 A2A3" />
    </vehicle>
    <person id="ped205" depart="205.00">
        <walk edges="D1D0 D2D1 D3D2 C3D3" />
    </person>
    <vehicle id="car147" type="car" depart="205.80" departLane="best" departSpeed="max">
        <route edges="left2A2 A2B2 B2B1 B1B0 B0C0" />
    </vehicle>
    <person id="ped206" depart="206.00">
        <walk edges="B2B3 B2B1 B1B0 A0B0 bottom0A0" />
    </person>
    <person id="ped207" depart="207.00">
        <walk edges="C2D2 C2B2 B2A2 A3A2 left3A3" />
    </person>
    <vehicle id="car148" type="car" depart="207.20" departLane="best" departSpeed="max">
        <route edges="right3D3 D3D2 D2D1 D1D0 D0right0" />
    </vehicle>
    <vehicle id="bike37" type="bike_bicycle" depart="207.20" departLane="best" departSpeed="max">
        <route edges="A3B3 B3B2 B2A2" />
    </vehicle>
    <person id="ped208" depart="208.00">
        <walk edges="A2A1 B2A2" />
    </person>
    <vehicle id="car149" type="car" depart="208.60" departLane="best" departSpeed="max">
        <route edges="C0C1 C1B1 B1A1 A1A0 A0bottom0" />
    </vehicle>
    <person id="ped209" depart="209.00">
        <walk edges="A0left0 B0A0 B0B1" />
    </person>
    <vehicle id="car150" type="car" depart="210.00" departLane="best" departSpeed="max">
        <route edges="C2B2 B2B3 B3top1" />
    </vehicle>
    <vehicle id="bus6" type="bus_bus" depart="210.00" departLane="best" departSpeed="max">
        <route edges="bottom1B0 B0B1 B1A1 A1A2 A2B2" />
    </vehicle>
    <vehicle id="truck10" type="truck_truck" depart="210.00" departLane="best" departSpeed="max">
        <route edges="left2A2 A2B2 B2C2 C2D2 D2D3 D3top3" />
    </vehicle>
    <vehicle id="moto10" type="moto_motorcycle" depart="210.00" departLane="best" departSpeed="max">
        <route edges="right1D1 D1C1 C1C2 C2C3 C3top2" />
    </vehicle>
    <person id="ped210" depart="210.00">
        <walk edges="bottom1B0 B0B1 C1B1 C2C1" />
    </person>
    <person id="ped211" depart="211.00">
        <walk edges="D0C0 B0C0 A0B0 A0bottom0" />
    </person>
    <vehicle id="car151" type="car" depart="211.40" departLane="best" departSpeed="max">
        <route edges="top0A3 A3A2 A2A1 A1A0 A0left0" />
    </vehicle>
    <person id="ped212" depart="212.00">
        <walk edges="C3B3 B2B3 B1B2 A1B1 A1A0 A0left0" />
    </person>
    <vehicle id="car152" type="car" depart="212.80" departLane="best" departSpeed="max">
        <route edges="bottom1B0 B0B1 B1B2 B2C2 C2C3 C3B3" />
    </vehicle>
    <vehicle id="bike38" type="bike_bicycle" depart="212.80" departLane="best" departSpeed="max">
        <route edges="B2B3 B3A3 A3A2 A2A1" />
    </vehicle>
    <person id="ped213" depart="213.00">
        <walk edges="left3A3 A3B3 B2B3 B1B2 B1C1 C1C0" />
    </person>
    <person id="ped214" depart="214.00">
        <walk edges="A1left1 B1A1 B1B2" />
    </person>
    <vehicle id="car153" type="car" depart="214.20" departLane="best" departSpeed="max">
        <route edges="bottom3D0 D0D1 D1D2 D2D3 D3C3 C3B3 B3A3 A3left3" />
    </vehicle>
    <person id="ped215" depart="215.00">
        <walk edges="D1D2 D1D0 D0bottom3" />
    </person>
    <vehicle id="car154" type="car" depart="215.60" departLane="best" departSpeed="max">
        <route edges="left3A3 A3B3 B3B2 B2B1 B1B0 B0A0 A0A1" />
    </vehicle>
    <person id="ped216" depart="216.00">
        <walk edges="B3top1 B2B3 B2C2" />
    </person>
    <vehicle id="car155" type="car" depart="217.00" departLane="best" departSpeed="max">
        <route edges="B1A1 A1A2 A2B2 B2B3" />
    </vehicle>
    <person id="ped217" depart="217.00">
        <walk edges="left2A2 B2A2" />
    </person>
    <person id="ped218" depart="218.00">
        <walk edges="D2D1 C1D1 B1C1 A1B1 A1A0" />
    </person>
    <vehicle id="car156" type="car" depart="218.40" departLane="best" departSpeed="max">
        <route edges="B3B2 B2C2 C2C3 C3D3 D3right3" />
    </vehicle>
    <vehicle id="bike39" type="bike_bicycle" depart="218.40" departLane="best" departSpeed="max">
        <route edges="A1A0 A0left0" />
    </vehicle>
    <person id="ped219" depart="219.00">
        <walk edges="right1D1 C1D1 C1C0" />
    </person>
    <vehicle id="car157" type="car" depart="219.80" departLane="best" departSpeed="max">
        <route edges="bottom3D0 D0C0 C0B0 B0A0 A0bottom0" />
    </vehicle>
    <person id="ped220" depart="220.00">
        <walk edges="D2D3 D2C2 C2B2 B2B3" />
    </person>
    <person id="ped221" depart="221.00">
        <walk edges="A1left1 A1A0 left0A0" />
    </person>
    <vehicle id="car158" type="car" depart="221.20" departLane="best" departSpeed="max">
        <route edges="bottom2C0 C0C1 C1D1 D1D2" />
    </vehicle>
    <person id="ped222" depart="222.00">
        <walk edges="right3D3 C3D3 B3C3 B3B2" />
    </person>
    <vehicle id="car159" type="car" depart="222.60" departLane="best" departSpeed="max">
        <route edges="left3A3 A3B3 B3C3 C3D3 D3top3" />
    </vehicle>
    <person id="ped223" depart="223.00">
        <walk edges="A1left1 A2A1 B2A2 B2B3 B3C3" />
    </person>
    <vehicle id="car160" type="car" depart="224.00" departLane="best" departSpeed="max">
        <route edges="left1A1 A1B1 B1C1 C1D1 D1D2 D2D3 D3right3" />
    </vehicle>
    <vehicle id="bike40" type="bike_bicycle" depart="224.00" departLane="best" departSpeed="max">
        <route edges="top2C3 C3C2 C2B2 B2A2" />
    </vehicle>
    <person id="ped224" depart="224.00">
        <walk edges="A3left3 A3A2 A2A1 A1A0 A0bottom0" />
    </person>
    <person id="ped225" depart="225.00">
        <walk edges="C3D3 D2D3 D1D2" />
    </person>
    <vehicle id="car161" type="car" depart="225.40" departLane="best" departSpeed="max">
        <route edges="right0D0 D0C0 C0B0" />
    </vehicle>
    <person id="ped226" depart="226.00">
        <walk edges="bottom0A0 A0A1 A1A2 A2A3 B3A3 C3B3 top2C3" />
    </person>
    <vehicle id="car162" type="car" depart="226.80" departLane="best" departSpeed="max">
        <route edges="right3D3 D3C3 C3C2 C2C1 C1C0 C0bottom2" />
    </vehicle>
    <person id="ped227" depart="227.00">
        <walk edges="A2B2 B1B2 B0B1" />
    </person>
    <person id="ped228" depart="228.00">
        <walk edges="A0A1 B0A0 C0B0 C0D0" />
    </person>
    <vehicle id="car163" type="car" depart="228.20" departLane="best" departSpeed="max">
        <route edges="top1B3 B3B2 B2B1 B1B0 B0C0 C0D0 D0right0" />
    </vehicle>
    <person id="ped229" depart="229.00">
        <walk edges="D2C2 D3D2 C3D3" />
    </person>
    <vehicle id="car164" type="car" depart="229.60" departLane="best" departSpeed="max">
        <route edges="bottom2C0 C0C1 C1C2 C2C3 C3B3 B3A3 A3left3" />
    </vehicle>
    <vehicle id="bike41" type="bike_bicycle" depart="229.60" departLane="best" departSpeed="max">
        <route edges="B2C2 C2C1" />
    </vehicle>
    <person id="ped230" depart="230.00">
        <walk edges="A2B2 C2B2 D2C2 D3D2" />
    </person>
    <vehicle id="car165" type="car" depart="231.00" departLane="best" departSpeed="max">
        <route edges="right2D2 D2C2 C2C1 C1C0 C0D0" />
    </vehicle>
    <vehicle id="truck11" type="truck_truck" depart="231.00" departLane="best" departSpeed="max">
        <route edges="bottom2C0 C0C1 C1C2 C2C3 C3D3 D3D2" />
    </vehicle>
    <vehicle id="moto11" type="moto_motorcycle" depart="231.00" departLane="best" departSpeed="max">
        <route edges="top0A3 A3A2 A2A1 A1A0 A0B0 B0C0 C0D0 D0bottom3" />
    </vehicle>
    <person id="ped231" depart="231.00">
        <walk edges="B3C3 C3D3 D2D3 D1D2 D0D1 D0right0" />
    </person>
    <person id="ped232" depart="232.00">
        <walk edges="top3D3 D3D2 D2D1 C1D1 B1C1 B1B0" />
    </person>
    <vehicle id="car166" type="car" depart="232.40" departLane="best" departSpeed="max">
        <route edges="C2D2 D2D1 D1D0 D0C0 C0B0 B0A0" />
    </vehicle>
    <person id="ped233" depart="233.00">
        <walk edges="bottom2C0 C0C1 C1C2 C2B2 B2A2 A2left2" />
    </person>
    <vehicle id="car167" type="car" depart="233.80" departLane="best" departSpeed="max">
        <route edges="right0D0 D0C0 C0B0 B0A0 A0left0" />
    </vehicle>
    <person id="ped234" depart="234.00">
        <walk edges="A0left0 A0B0 B0bottom1" />
    </person>
    <person id="ped235" depart="235.00">
        <walk edges="D2D3 C2D2 B2C2 A2B2" />
    </person>
    <vehicle id="car168" type="car" depart="235.20" departLane="best" departSpeed="max">
        <route edges="bottom0A0 A0B0 B0C0 C0bottom2" />
    </vehicle>
    <vehicle id="bike42" type="bike_bicycle" depart="235.20" departLane="best" departSpeed="max">
        <route edges="D3C3 C3C2 C2D2 D2D1" />
    </vehicle>
    <person id="ped236" depart="236.00">
        <walk edges="right0D0 D0D1 D1C1 C1B1 B2B1 A2B2" />
    </person>
    <vehicle id="car169" type="car" depart="236.60" departLane="best" departSpeed="max">
        <route edges="bottom1B0 B0B1 B1B2 B2A2 A2left2" />
    </vehicle>
    <person id="ped237" depart="237.00">
        <walk edges="C2C1 B2C2 A2B2" />
    </person>
    <vehicle id="car170" type="car" depart="238.00" departLane="best" departSpeed="max">
        <route edges="bottom1B0 B0B1 B1B2 B2C2 C2D2 D2right2" />
    </vehicle>
    <person id="ped238" depart="238.00">
        <walk edges="left0A0 A1A0 A2A1 A3A2 B3A3 C3B3 D3C3 right3D3" />
    </person>
    <person id="ped239" depart="239.00">
        <walk edges="C3C2 B2C2 A2B2 left2A2" />
    </person>
    <vehicle id="car171" type="car" depart="239.40" departLane="best" departSpeed="max">
        <route edges="left1A1 A1B1 B1C1 C1C0 C0D0 D0D1" />
    </vehicle>
    <person id="ped240" depart="240.00">
        <walk edges="C2D2 C3C2 C3B3 top1B3" />
    </person>
    <vehicle id="car172" type="car" depart="240.80" departLane="best" departSpeed="max">
        <route edges="top0A3 A3A2 A2A1 A1A0 A0B0 B0C0 C0D0 D0right0" />
    </vehicle>
    <vehicle id="bike43" type="bike_bicycle" depart="240.80" departLane="best" departSpeed="max">
        <route edges="right2D2 D2C2 C2B2 B2A2 A2A1 A1A0 A0left0" />
    </vehicle>
    <person id="ped241" depart="241.00">
        <walk edges="D0C0 D1D0 D2D1 D3D2 C3D3" />
    </person>
    <person id="ped242" depart="242.00">
        <walk edges="A0B0 B1B0 B2B1 C2B2 D2C2 D2D3 D3right3" />
    </person>
    <vehicle id="car173" type="car" depart="242.20" departLane="best" departSpeed="max">
        <route edges="D2D3 D3C3 C3C2 C2C1 C1C0 C0D0 D0right0" />
    </vehicle>
    <person id="ped243" depart="243.00">
        <walk edges="D0bottom3 D1D0 D2D1 D2C2 C2B2 B2A2 A2left2" />
    </person>
    <vehicle id="car174" type="car" depart="243.60" departLane="best" departSpeed="max">
        <route edges="top0A3 A3B3 B3C3 C3D3 D3right3" />
    </vehicle>
    <person id="ped244" depart="244.00">
        <walk edges="B0C0 B1B0 B2B1 B2A2 A2A3" />
    </person>
    <vehicle id="car175" type="car" depart="245.00" departLane="best" departSpeed="max">
        <route edges="bottom1B0 B0C0 C0D0 D0right0" />
    </vehicle>
    <vehicle id="bus7" type="bus_bus" depart="245.00" departLane="best" departSpeed="max">
        <route edges="top0A3 A3A2 A2A1 A1B1 B1C1 C1D1 D1right1" />
    </vehicle>
    <person id="ped245" depart="245.00">
        <walk edges="left3A3 A3B3 B2B3 B1B2" />
    </person>
    <person id="ped246" depart="246.00">
        <walk edges="C1C2 C1C0 B0C0 A0B0 bottom0A0" />
    </person>
    <vehicle id="car176" type="car" depart="246.40" departLane="best" departSpeed="max">
        <route edges="left0A0 A0A1 A1A2 A2B2 B2C2 C2C1" />
    </vehicle>
    <vehicle id="bike44" type="bike_bicycle" depart="246.40" departLane="best" departSpeed="max">
        <route edges="B1B2 B2A2" />
    </vehicle>
    <person id="ped247" depart="247.00">
        <walk edges="C1D1 C0C1 B0C0 bottom1B0" />
    </person>
    <vehicle id="car177" type="car" depart="247.80" departLane="best" departSpeed="max">
        <route edges="C1C0 C0B0 B0B1 B1B2 B2B3 B3A3 A3A2" />
    </vehicle>
    <person id="ped248" depart="248.00">
        <walk edges="D0C0 C0B0" />
    </person>
    <person id="ped249" depart="249.00">
        <walk edges="right2D2 D1D2 D0D1 C0D0 C0bottom2" />
    </person>
    <vehicle id="car178" type="car" depart="249.20" departLane="best" departSpeed="max">
        <route edges="D2C2 C2C3 C3top2" />
    </vehicle>
    <person id="ped250" depart="250.00">
        <walk edges="A3left3 A3B3 B3C3 C2C3 C1C2 C0C1 C0D0" />
    </person>
    <vehicle id="car179" type="car" depart="250.60" departLane="best" departSpeed="max">
        <route edges="bottom0A0 A0A1 A1A2 A2A3" />
    </vehicle>
    <person id="ped251" depart="251.00">
        <walk edges="D3top3 D3D2 D2D1 C1D1 B1C1 A1B1 left1A1" />
    </person>
    <vehicle id="car180" type="car" depart="252.00" departLane="best" departSpeed="max">
        <route edges="bottom2C0 C0C1 C1B1 B1A1 A1left1" />
    </vehicle>
    <vehicle id="truck12" type="truck_truck" depart="252.00" departLane="best" departSpeed="max">
        <route edges="C0B0 B0B1 B1B2 B2B3 B3A3 A3left3" />
    </vehicle>
    <vehicle id="moto12" type="moto_motorcycle" depart="252.00" departLane="best" departSpeed="max">
        <route edges="D2D1 D1C1 C1C2 C2C3 C3B3" />
    </vehicle>
    <vehicle id="bike45" type="bike_bicycle" depart="252.00" departLane="best" departSpeed="max">
        <route edges="B2B3 B3C3 C3C2 C2C1 C1C0 C0bottom2" />
    </vehicle>
    <person id="ped252" depart="252.00">
        <walk edges="C1D1 C1C0 C0B0" />
    </person>
    <person id="ped253" depart="253.00">
        <walk edges="B3B2 B2A2" />
    </person>
    <vehicle id="car181" type="car" depart="253.40" departLane="best" departSpeed="max">
        <route edges="left2A2 A2A1 A1A0 A0bottom0" />
    </vehicle>
    <person id="ped254" depart="254.00">
        <walk edges="left3A3 B3A3 B3top1" />
    </person>
    <vehicle id="car182" type="car" depart="254.80" departLane="best" departSpeed="max">
        <route edges="bottom0A0 A0B0 B0C0 C0C1 C1B1" />
    </vehicle>
    <person id="ped255" depart="255.00">
        <walk edges="bottom2C0 B0C0 A0B0 A0bottom0" />
    </person>
    <person id="ped256" depart="256.00">
        <walk edges="D3D2 D2D1 C1D1 B1C1 B1B0" />
    </person>
    <vehicle id="car183" type="car" depart="256.20" departLane="best" departSpeed="max">
        <route edges="A1A2 A2A3 A3B3 B3C3 C3D3" />
    </vehicle>
    <person id="ped257" depart="257.00">
        <walk edges="C1C0 C1B1 B1A1 A2A1" />
    </person>
    <vehicle id="car184" type="car" depart="257.60" departLane="best" departSpeed="max">
        <route edges="right1D1 D1C1 C1B1 B1A1" />
    </vehicle>
    <vehicle id="bike46" type="bike_bicycle" depart="257.60" departLane="best" departSpeed="max">
        <route edges="B1B2 B2C2 C2D2 D2D1" />
    </vehicle>
    <person id="ped258" depart="258.00">
        <walk edges="left2A2 A2B2 B2C2 C1C2 D1C1" />
    </person>
    <vehicle id="car185" type="car" depart="259.00" departLane="best" departSpeed="max">
        <route edges="C2C1 C1C0 C0B0 B0A0 A0left0" />
    </vehicle>
    <person id="ped259" depart="259.00">
        <walk edges="C3top2 B3C3 B3B2" />
    </person>
    <person id="ped260" depart="260.00">
        <walk edges="D0right0 D1D0 D2D1 D2C2 C2B2 B2A2 A3A2 left3A3" />
    </person>
    <vehicle id="car186" type="car" depart="260.40" departLane="best" departSpeed="max">
        <route edges="A1A0 A0B0 B0C0 C0bottom2" />
    </vehicle>
    <person id="ped261" depart="261.00">
        <walk edges="D1D0 D2D1 D2C2 C3C2" />
    </person>
    <vehicle id="car187" type="car" depart="261.80" departLane="best" departSpeed="max">
        <route edges="top3D3 D3D2 D2D1 D1D0 D0C0 C0B0 B0bottom1" />
    </vehicle>
    <person id="ped262" depart="262.00">
        <walk edges="A2left2 A1A2 B1A1" />
    </person>
    <person id="ped263" depart="263.00">
        <walk edges="A3A2 A2A1 A1A0 left0A0" />
    </person>
    <vehicle id="car188" type="car" depart="263.20" departLane="best" departSpeed="max">
        <route edges="left3A3 A3B3 B3C3 C3D3 D3D2 D2D1 D1D0 D0right0" />
    </vehicle>
    <vehicle id="bike47" type="bike_bicycle" depart="263.20" departLane="best" departSpeed="max">
        <route edges="B3A3 A3A2 A2B2 B2C2 C2D2 D2D1" />
    </vehicle>
    <person id="ped264" depart="264.00">
        <walk edges="D3top3 D3D2 D2D1 C1D1 C1C0 C0B0" />
    </person>
    <vehicle id="car189" type="car" depart="264.60" departLane="best" departSpeed="max">
        <route edges="left3A3 A3B3 B3C3 C3D3 D3D2 D2D1 D1D0 D0right0" />
    </vehicle>
    <person id="ped265" depart="265.00">
        <walk edges="D2D1 D2C2 C2B2 B2A2 A2left2" />
    </person>
    <vehicle id="car190" type="car" depart="266.00" departLane="best" departSpeed="max">
        <route edges="top2C3 C3C2 C2B2 B2A2 A2left2" />
    </vehicle>
    <person id="ped266" depart="266.00">
        <walk edges="right3D3 C3D3 B3C3 B2B3" />
    </person>
    <person id="ped267" depart="267.00">
        <walk edges="D1C1 B1C1 B1B0 B0A0" />
    </person>
    <vehicle id="car191" type="car" depart="267.40" departLane="best" departSpeed="max">
        <route edges="B1C1 C1C2 C2C3 C3top2" />
    </vehicle>
    <person id="ped268" depart="268.00">
        <walk edges="top1B3 C3B3 C2C3 C1C2 C1D1 D1D0" />
    </person>
    <vehicle id="car192" type="car" depart="268.80" departLane="best" departSpeed="max">
        <route edges="left0A0 A0A1 A1A2 A2left2" />
    </vehicle>
    <vehicle id="bike48" type="bike_bicycle" depart="268.80" departLane="best" departSpeed="max">
        <route edges="right3D3 D3D2 D2C2 C2C3" />
    </vehicle>
    <person id="ped269" depart="269.00">
        <walk edges="A3left3 A3A2 left2A2" />
    </person>
    <person id="ped270" depart="270.00">
        <walk edges="right1D1 D1D0" />
    </person>
    <vehicle id="car193" type="car" depart="270.20" departLane="best" departSpeed="max">
        <route edges="B3A3 A3A2 A2B2 B2C2 C2C1" />
    </vehicle>
    <person id="ped271" depart="271.00">
        <walk edges="B0bottom1 C0B0 D0C0 D0D1 D1right1" />
    </person>
    <vehicle id="car194" type="car" depart="271.60" departLane="best" departSpeed="max">
        <route edges="right1D1 D1C1 C1C0 C0B0 B0A0 A0A1 A1B1" />
    </vehicle>
    <person id="ped272" depart="272.00">
        <walk edges="C2C3 D2C2 D1D2 right1D1" />
    </person>
    <vehicle id="car195" type="car" depart="273.00" departLane="best" departSpeed="max">
        <route edges="B1A1 A1A0 A0bottom0" />
    </vehicle>
    <vehicle id="truck13" type="truck_truck" depart="273.00" departLane="best" departSpeed="max">
        <route edges="C2B2 B2A2 A2A1 A1A0 A0bottom0" />
    </vehicle>
    <vehicle id="moto13" type="moto_motorcycle" depart="273.00" departLane="best" departSpeed="max">
        <route edges="A1A0 A0B0 B0B1 B1B2 B2B3 B3top1" />
    </vehicle>
    <person id="ped273" depart="273.00">
        <walk edges="right3D3 D3C3 C3B3 B3A3" />
    </person>
    <person id="ped274" depart="274.00">
        <walk edges="left3A3 A3B3 B3C3 C3D3 D2D3 D1D2 right1D1" />
    </person>
    <vehicle id="car196" type="car" depart="274.40" departLane="best" departSpeed="max">
        <route edges="D0D1 D1D2 D2D3 D3C3 C3top2" />
    </vehicle>
    <vehicle id="bike49" type="bike_bicycle" depart="274.40" departLane="best" departSpeed="max">
        <route edges="B2A2 A2A1 A1A0 A0left0" />
    </vehicle>
    <person id="ped275" depart="275.00">
        <walk edges="C3C2 C2C1 C1C0 B0C0" />
    </person>
    <vehicle id="car197" type="car" depart="275.80" departLane="best" departSpeed="max">
        <route edges="top2C3 C3C2 C2C1 C1B1 B1B2" />
    </vehicle>
    <person id="ped276" depart="276.00">
        <walk edges="bottom3D0 D0D1 D1D2 D2D3 D3right3" />
    </person>
    <person id="ped277" depart="277.00">
        <walk edges="bottom2C0 C0C1 C1B1 B2B1" />
    </person>
    <vehicle id="car198" type="car" depart="277.20" departLane="best" departSpeed="max">
        <route edges="right0D0 D0C0 C0B0 B0A0 A0left0" />
    </vehicle>
    <person id="ped278" depart="278.00">
        <walk edges="D3top3 D3D2 C2D2" />
    </person>
    <vehicle id="car199" type="car" depart="278.60" departLane="best" departSpeed="max">
        <route edges="right0D0 D0D1 D1D2 D2D3 D3C3 C3B3" />
    </vehicle>
    <person id="ped279" depart="279.00">
        <walk edges="D3top3 D2D3 D1D2 D0D1 C0D0 B0C0 B0bottom1" />
    </person>
    <vehicle id="car200" type="car" depart="280.00" departLane="best" departSpeed="max">
        <route edges="B1A1 A1A0 A0B0 B0C0 C0D0 D0right0" />
    </vehicle>
    <vehicle id="bus8" type="bus_bus" depart="280.00" departLane="best" departSpeed="max">
        <route edges="bottom3D0 D0D1 D1D2 D2D3 D3C3 C3B3 B3top1" />
    </vehicle>
    <vehicle id="bike50" type="bike_bicycle" depart="280.00" departLane="best" departSpeed="max">
        <route edges="top3D3 D3D2 D2right2" />
    </vehicle>
    <person id="ped280" depart="280.00">
        <walk edges="A0left0 A1A0 A2A1 A3A2 B3A3 C3B3 D3C3 right3D3" />
    </person>
    <person id="ped281" depart="281.00">
        <walk edges="left3A3 A3B3" />
    </person>
    <vehicle id="car201" type="car" depart="281.40" departLane="best" departSpeed="max">
        <route edges="top0A3 A3B3 B3C3 C3C2 C2B2" />
    </vehicle>
    <person id="ped282" depart="282.00">
        <walk edges="D0C0 D1D0 D2D1 D2D3" />
    </person>
    <vehicle id="car202" type="car" depart="282.80" departLane="best" departSpeed="max">
        <route edges="B1B2 B2C2 C2D2 D2D3 D3top3" />
    </vehicle>
    <person id="ped283" depart="283.00">
        <walk edges="D2D3 right2D2" />
    </person>
    <person id="ped284" depart="284.00">
        <walk edges="A3top0 A2A3 A1A2 A0A1 bottom0A0" />
    </person>
    <vehicle id="car203" type="car" depart="284.20" departLane="best" departSpeed="max">
        <route edges="right2D2 D2C2 C2B2 B2B1 B1B0 B0bottom1" />
    </vehicle>
    <person id="ped285" depart="285.00">
        <walk edges="D1D0 C1D1 C1C0" />
    </person>
    <vehicle id="car204" type="car" depart="285.60" departLane="best" departSpeed="max">
        <route edges="bottom3D0 D0C0 C0B0 B0bottom1" />
    </vehicle>
    <vehicle id="bike51" type="bike_bicycle" depart="285.60" departLane="best" departSpeed="max">
        <route edges="C2B2 B2A2 A2A1 A1A0 A0left0" />
    </vehicle>
    <person id="ped286" depart="286.00">
        <walk edges="B1A1 A1A2 A2left2" />
    </person>
    <vehicle id="car205" type="car" depart="287.00" departLane="best" departSpeed="max">
        <route edges="top0A3 A3A2 A2A1 A1B1 B1C1 C1D1 D1right1" />
    </vehicle>
    <person id="ped287" depart="287.00">
        <walk edges="D1D0 D1C1 C2C1" />
    </person>
    <person id="ped288" depart="288.00">
        <walk edges="D2right2 D1D2 D1D0" />
    </person>
    <vehicle id="car206" type="car" depart="288.40" departLane="best" departSpeed="max">
        <route edges="B1A1 A1A2 A2A3 A3B3 B3C3 C3D3 D3right3" />
    </vehicle>
    <person id="ped289" depart="289.00">
        <walk edges="B0A0 B1B0 B2B1 B3B2 C3B3 C3top2" />
    </person>
    <vehicle id="car207" type="car" depart="289.80" departLane="best" departSpeed="max">
        <route edges="left2A2 A2B2 B2C2 C2D2 D2D1 D1right1" />
    </vehicle>
    <person id="ped290" depart="290.00">
        <walk edges="left1A1 B1A1" />
    </person>
    <person id="ped291" depart="291.00">
        <walk edges="D0right0 D0C0 C0B0 B0B1" />
    </person>
    <vehicle id="car208" type="car" depart="291.20" departLane="best" departSpeed="max">
        <route edges="right0D0 D0C0 C0B0 B0B1 B1B2 B2C2" />
    </vehicle>
    <vehicle id="bike52" type="bike_bicycle" depart="291.20" departLane="best" departSpeed="max">
        <route edges="bottom0A0 A0B0 B0C0" />
    </vehicle>
    <person id="ped292" depart="292.00">
        <walk edges="B1A1 B1C1 C0C1 D0C0" />
    </person>
    <vehicle id="car209" type="car" depart="292.60" departLane="best" departSpeed="max">
        <route edges="right1D1 D1D2 D2D3 D3top3" />
    </vehicle>
    <person id="ped293" depart="293.00">
        <walk edges="D1right1 D1C1 C1B1 B2B1" />
    </person>
    <vehicle id="car210" type="car" depart="294.00" departLane="best" departSpeed="max">
        <route edges="C2D2 D2D1 D1right1" />
    </vehicle>
    <vehicle id="truck14" type="truck_truck" depart="294.00" departLane="best" departSpeed="max">
        <route edges="left3A3 A3B3 B3C3 C3D3 D3D2 D2D1 D1right1" />
    </vehicle>
    <vehicle id="moto14" type="moto_motorcycle" depart="294.00" departLane="best" departSpeed="max">
        <route edges="bottom1B0 B0B1 B1C1 C1D1 D1right1" />
    </vehicle>
    <person id="ped294" depart="294.00">
        <walk edges="A0left0 A1A0 A2A1 A3A2 B3A3 top1B3" />
    </person>
    <person id="ped295" depart="295.00">
        <walk edges="B0A0 B0C0 C0bottom2" />
    </person>
    <vehicle id="car211" type="car" depart="295.40" departLane="best" departSpeed="max">
        <route edges="left0A0 A0B0 B0B1 B1B2 B2B3 B3top1" />
    </vehicle>
    <person id="ped296" depart="296.00">
        <walk edges="right1D1 D1D2 D2C2 C2B2 B2B3" />
    </person>
    <vehicle id="car212" type="car" depart="296.80" departLane="best" departSpeed="max">
        <route edges="bottom1B0 B0C0 C0D0 D0bottom3" />
    </vehicle>
    <vehicle id="bike53" type="bike_bicycle" depart="296.80" departLane="best" departSpeed="max">
        <route edges="C1B1 B1B2 B2B3 B3C3 C3D3 D3right3" />
    </vehicle>
    <person id="ped297" depart="297.00">
        <walk edges="A2A3 B3A3 C3B3 C3top2" />
    </person>
    <person id="ped298" depart="298.00">
        <walk edges="left2A2 A2B2 B2C2 C2D2 D1D2 D0D1 right0D0" />
    </person>
    <vehicle id="car213" type="car" depart="298.20" departLane="best" departSpeed="max">
        <route edges="right3D3 D3C3 C3B3 B3A3 A3A2 A2A1 A1A0 A0left0" />
    </vehicle>
    <person id="ped299" depart="299.00">
        <walk edges="B2C2 A2B2 A2A1 A1left1" />
    </person>
    <vehicle id="car214" type="car" depart="299.60" departLane="best" departSpeed="max">
        <route edges="bottom2C0 C0C1 C1C2 C2C3" />
    </vehicle>
    <person id="ped300" depart="300.00">
        <walk edges="B0A0 B1B0 B2B1 C2B2 D2C2 D3D2" />
    </person>
    <vehicle id="car215" type="car" depart="301.00" departLane="best" departSpeed="max">
        <route edges="right0D0 D0C0 C0B0 B0A0 A0A1 A1A2 A2A3 A3top0" />
    </vehicle>
    <person id="ped301" depart="301.00">
        <walk edges="B1B0 B1B2 B2B3 C3B3 D3C3 top3D3" />
    </person>
    <person id="ped302" depart="302.00">
        <walk edges="B0B1 C1B1 D1C1 D1D2" />
    </person>
    <vehicle id="car216" type="car" depart="302.40" departLane="best" departSpeed="max">
        <route edges="A0B0 B0B1 B1B2 B2B3 B3C3 C3D3 D3right3" />
    </vehicle>
    <vehicle id="bike54" type="bike_bicycle" depart="302.40" departLane="best" departSpeed="max">
        <route edges="A1B1 B1B2 B2C2 C2C1" />
    </vehicle>
    <person id="ped303" depart="303.00">
        <walk edges="C1D1 C2C1 C3C2 B3C3" />
    </person>
    <vehicle id="car217" type="car" depart="303.80" departLane="best" departSpeed="max">
        <route edges="B0A0 A0A1 A1B1 B1C1 C1D1 D1D0 D0bottom3" />
    </vehicle>
    <person id="ped304" depart="304.00">
        <walk edges="A0B0 B1B0 B2B1 C2B2 D2C2 D3D2" />
    </person>
    <person id="ped305" depart="305.00">
        <walk edges="C3top2 C3C2 B2C2 A2B2 A2A1" />
    </person>
    <vehicle id="car218" type="car" depart="305.20" departLane="best" departSpeed="max">
        <route edges="right0D0 D0C0 C0C1 C1C2 C2C3 C3D3" />
    </vehicle>
    <person id="ped306" depart="306.00">
        <walk edges="C0C1 D1C1 right1D1" />
    </person>
    <vehicle id="car219" type="car" depart="306.60" departLane="best" departSpeed="max">
        <route edges="B0B1 B1B2 B2B3 B3A3 A3A2" />
    </vehicle>
    <person id="ped307" depart="307.00">
        <walk edges="left0A0 A1A0 A2A1 A3A2 B3A3 C3B3 D3C3" />
    </person>
    <vehicle id="car220" type="car" depart="308.00" departLane="best" departSpeed="max">
        <route edges="right0D0 D0C0 C0B0 B0A0 A0A1 A1A2 A2A3 A3top0" />
    </vehicle>
    <vehicle id="bike55" type="bike_bicycle" depart="308.00" departLane="best" departSpeed="max">
        <route edges="D0C0 C0B0 B0B1 B1B2 B2B3 B3C3 C3C2" />
    </vehicle>
    <person id="ped308" depart="308.00">
        <walk edges="A1B1 B1C1 C1D1 D0D1 D0right0" />
    </person>
    <person id="ped309" depart="309.00">
        <walk edges="left2A2 A2B2 B1B2 B0B1" />
    </person>
    <vehicle id="car221" type="car" depart="309.40" departLane="best" departSpeed="max">
        <route edges="left1A1 A1B1 B1B2 B2B3 B3top1" />
    </vehicle>
    <person id="ped310" depart="310.00">
        <walk edges="A1left1 A2A1 A3A2 B3A3 C3B3 D3C3 top3D3" />
    </person>
    <vehicle id="car222" type="car" depart="310.80" departLane="best" departSpeed="max">
        <route edges="bottom3D0 D0C0 C0B0 B0B1 B1B2 B2B3" />
    </vehicle>
    <person id="ped311" depart="311.00">
        <walk edges="B2A2 B3B2" />
    </person>
    <person id="ped312" depart="312.00">
        <walk edges="A2A3 B2A2 C2B2 D2C2 D1D2 D1right1" />
    </person>
    <vehicle id="car223" type="car" depart="312.20" departLane="best" departSpeed="max">
        <route edges="right1D1 D1C1 C1B1 B1B0 B0C0" />
    </vehicle>
    <person id="ped313" depart="313.00">
        <walk edges="C1B1 C2C1 D2C2 D3D2" />
    </person>
    <vehicle id="car224" type="car" depart="313.60" departLane="best" departSpeed="max">
        <route edges="right0D0 D0C0 C0B0 B0A0 A0A1 A1A2 A2A3 A3left3" />
    </vehicle>
    <vehicle id="bike56" type="bike_bicycle" depart="313.60" departLane="best" departSpeed="max">
        <route edges="A0B0 B0C0 C0D0 D0D1 D1D2 D2D3" />
    </vehicle>
    <person id="ped314" depart="314.00">
        <walk edges="D1C1 C1C2 C2C3" />
    </person>
    <vehicle id="car225" type="car" depart="315.00" departLane="best" departSpeed="max">
        <route edges="C2C1 C1B1 B1A1 A1left1" />
    </vehicle>
    <vehicle id="bus9" type="bus_bus" depart="315.00" departLane="best" departSpeed="max">
        <route edges="right2D2 D2C2 C2B2" />
    </vehicle>
    <vehicle id="truck15" type="truck_truck" depart="315.00" departLane="best" departSpeed="max">
        <route edges="left3A3 A3A2 A2A1 A1A0 A0B0 B0C0" />
    </vehicle>
    <vehicle id="moto15" type="moto_motorcycle" depart="315.00" departLane="best" departSpeed="max">
        <route edges="top0A3 A3A2 A2B2 B2C2 C2C3" />
    </vehicle>
    <person id="ped315" depart="315.00">
        <walk edges="B2C2 C3C2" />
    </person>
    <person id="ped316" depart="316.00">
        <walk edges="top3D3 D3top3" />
    </person>
    <vehicle id="car226" type="car" depart="316.40" departLane="best" departSpeed="max">
        <route edges="C0B0 B0A0 A0A1 A1left1" />
    </vehicle>
    <person id="ped317" depart="317.00">
        <walk edges="top2C3 C3C2 B2C2 B2B1" />
    </person>
    <vehicle id="car227" type="car" depart="317.80" departLane="best" departSpeed="max">
        <route edges="left0A0 A0B0 B0C0 C0D0 D0right0" />
    </vehicle>
    <person id="ped318" depart="318.00">
        <walk edges="D3top3 D2D3" />
    </person>
    <person id="ped319" depart="319.00">
        <walk edges="D3top3 D3D2 D2D1 C1D1 B1C1 B1B0" />
    </person>
    <vehicle id="car228" type="car" depart="319.20" departLane="best" departSpeed="max">
        <route edges="B3C3 C3C2 C2B2 B2A2 A2left2" />
    </vehicle>
    <vehicle id="bike57" type="bike_bicycle" depart="319.20" departLane="best" departSpeed="max">
        <route edges="B0A0 A0A1" />
    </vehicle>
    <person id="ped320" depart="320.00">
        <walk edges="C3top2 C3C2 C2C1 B1C1 A1B1" />
    </person>
    <vehicle id="car229" type="car" depart="320.60" departLane="best" departSpeed="max">
        <route edges="top3D3 D3D2 D2D1 D1D0 D0C0 C0bottom2" />
    </vehicle>
    <person id="ped321" depart="321.00">
        <walk edges="C1B1 B0B1" />
    </person>
    <vehicle id="car230" type="car" depart="322.00" departLane="best" departSpeed="max">
        <route edges="C3C2 C2B2 B2A2 A2A1 A1A0" />
    </vehicle>
    <person id="ped322" depart="322.00">
        <walk edges="C2B2 B1B2" />
    </person>
    <person id="ped323" depart="323.00">
        <walk edges="C0D0 D1D0 D2D1 D3D2 top3D3" />
    </person>
    <vehicle id="car231" type="car" depart="323.40" departLane="best" departSpeed="max">
        <route edges="C0B0 B0A0 A0A1 A1A2 A2A3 A3B3" />
    </vehicle>
    <person id="ped324" depart="324.00">
        <walk edges="D0C0 B0C0 A0B0 left0A0" />
    </person>
    <vehicle id="car232" type="car" depart="324.80" departLane="best" departSpeed="max">
        <route edges="B3B2 B2B1 B1A1 A1A0 A0B0" />
    </vehicle>
    <vehicle id="bike58" type="bike_bicycle" depart="324.80" departLane="best" departSpeed="max">
        <route edges="D1D2 D2D3 D3C3 C3top2" />
    </vehicle>
    <person id="ped325" depart="325.00">
        <walk edges="D0right0 D1D0 D2D1 D2C2 C2B2 B2B3" />
    </person>
    <person id="ped326" depart="326.00">
        <walk edges="D0bottom3 D0C0 C0B0 B0A0 A1A0 left1A1" />
    </person>
    <vehicle id="car233" type="car" depart="326.20" departLane="best" departSpeed="max">
        <route edges="left0A0 A0A1 A1A2 A2A3 A3top0" />
    </vehicle>
    <person id="ped327" depart="327.00">
        <walk edges="bottom2C0 C0C1 C1C2 C2C3 C3B3 B3A3 A3top0" />
    </person>
    <vehicle id="car234" type="car" depart="327.60" departLane="best" departSpeed="max">
        <route edges="top3D3 D3D2 D2D1 D1D0 D0C0 C0bottom2" />
    </vehicle>
    <person id="ped328" depart="328.00">
        <walk edges="D3C3 C2C3 C1C2 C0C1 B0C0 A0B0 A0bottom0" />
    </person>
    <vehicle id="car235" type="car" depart="329.00" departLane="best" departSpeed="max">
        <route edges="right0D0 D0C0 C0B0 B0A0 A0A1 A1left1" />
    </vehicle>
    <person id="ped329" depart="329.00">
        <walk edges="D0C0 C0C1 C1C2 C2B2" />
    </person>
    <person id="ped330" depart="330.00">
        <walk edges="left3A3 A3B3 B3C3 C2C3 C1C2 C0C1 D0C0" />
    </person>
    <vehicle id="car236" type="car" depart="330.40" departLane="best" departSpeed="max">
        <route edges="top0A3 A3B3 B3C3 C3C2 C2C1 C1C0" />
    </vehicle>
    <vehicle id="bike59" type="bike_bicycle" depart="330.40" departLane="best" departSpeed="max">
        <route edges="D2D3 D3C3 C3B3 B3B2 B2B1 B1A1 A1A2" />
    </vehicle>
    <person id="ped331" depart="331.00">
        <walk edges="D2D3 D2D1 C1D1 B1C1" />
    </person>
    <vehicle id="car237" type="car" depart="331.80" departLane="best" departSpeed="max">
        <route edges="bottom2C0 C0C1 C1C2 C2C3 C3B3 B3A3" />
    </vehicle>
    <person id="ped332" depart="332.00">
        <walk edges="A3top0 B3A3 B2B3 B2C2" />
    </person>
    <person id="ped333" depart="333.00">
        <walk edges="left1A1 A1B1 B1C1 C0C1 C0D0 D0bottom3" />
    </person>
    <vehicle id="car238" type="car" depart="333.20" departLane="best" departSpeed="max">
        <route edges="B3C3 C3C2 C2C1 C1C0 C0B0 B0A0 A0bottom0" />
    </vehicle>
    <person id="ped334" depart="334.00">
        <walk edges="C3B3 C3C2 C2B2" />
    </person>
    <vehicle id="car239" type="car" depart="334.60" departLane="best" departSpeed="max">
        <route edges="right3D3 D3C3 C3B3 B3B2 B2B1 B1C1" />
    </vehicle>
    <person id="ped335" depart="335.00">
        <walk edges="D2right2 D1D2 D0D1 bottom3D0" />
    </person>
    <vehicle id="car240" type="car" depart="336.00" departLane="best" departSpeed="max">
        <route edges="left0A0 A0A1 A1A2 A2A3 A3top0" />
    </vehicle>
    <vehicle id="truck16" type="truck_truck" depart="336.00" departLane="best" departSpeed="max">
        <route edges="right3D3 D3C3 C3B3" />
    </vehicle>
    <vehicle id="moto16" type="moto_motorcycle" depart="336.00" departLane="best" departSpeed="max">
        <route edges="A1A2 A2B2 B2C2 C2D2 D2D1" />
    </vehicle>
    <vehicle id="bike60" type="bike_bicycle" depart="336.00" departLane="best" departSpeed="max">
        <route edges="B1B0 B0C0 C0D0" />
    </vehicle>
    <person id="ped336" depart="336.00">
        <walk edges="B3B2 A3B3 A3A2" />
    </person>
    <person id="ped337" depart="337.00">
        <walk edges="D2D3 D2D1 C1D1 B1C1 A1B1" />
    </person>
    <vehicle id="car241" type="car" depart="337.40" departLane="best" departSpeed="max">
        <route edges="top3D3 D3D2 D2D1 D1C1 C1B1 B1A1 A1left1" />
    </vehicle>
    <person id="ped338" depart="338.00">
        <walk edges="B3top1 B2B3 B1B2 B1C1 C1C0" />
    </person>
    <vehicle id="car242" type="car" depart="338.80" departLane="best" departSpeed="max">
        <route edges="right2D2 D2C2 C2B2 B2B3 B3A3 A3A2" />
    </vehicle>
    <person id="ped339" depart="339.00">
        <walk edges="D1right1 C1D1 B1C1" />
    </person>
    <person id="ped340" depart="340.00">
        <walk edges="A1left1 B1A1 C1B1 D1C1 D0D1 D0right0" />
    </person>
    <vehicle id="car243" type="car" depart="340.20" departLane="best" departSpeed="max">
        <route edges="bottom3D0 D0D1 D1D2 D2D3 D3C3 C3B3 B3B2" />
    </vehicle>
    <person id="ped341" depart="341.00">
        <walk edges="C1D1 D1D0 D0bottom3" />
    </person>
    <vehicle id="car244" type="car" depart="341.60" departLane="best" departSpeed="max">
        <route edges="bottom1B0 B0B1 B1C1 C1D1 D1D2 D2D3" />
    </vehicle>
    <vehicle id="bike61" type="bike_bicycle" depart="341.60" departLane="best" departSpeed="max">
        <route edges="D0C0 C0C1 C1C2 C2C3 C3top2" />
    </vehicle>
    <person id="ped342" depart="342.00">
        <walk edges="top1B3 B2B3" />
    </person>
    <vehicle id="car245" type="car" depart="343.00" departLane="best" departSpeed="max">
        <route edges="top3D3 D3C3 C3B3 B3A3 A3top0" />
    </vehicle>
    <person id="ped343" depart="343.00">
        <walk edges="D1right1 D0D1 C0D0 B0C0 bottom1B0" />
    </person>
    <person id="ped344" depart="344.00">
        <walk edges="right0D0 C0D0 B0C0 A0B0 left0A0" />
    </person>
    <vehicle id="car246" type="car" depart="344.40" departLane="best" departSpeed="max">
        <route edges="left2A2 A2B2 B2C2 C2C3" />
    </vehicle>
    <person id="ped345" depart="345.00">
        <walk edges="C0D0 C1C0 C1B1 B1A1" />
    </person>
    <vehicle id="car247" type="car" depart="345.80" departLane="best" departSpeed="max">
        <route edges="right1D1 D1D2 D2D3 D3right3" />
    </vehicle>
    <person id="ped346" depart="346.00">
        <walk edges="B3C3 B2B3 B1B2 C1B1" />
    </person>
    <person id="ped347" depart="347.00">
        <walk edges="B0C0 B1B0 B2B1 B2A2" />
    </person>
    <vehicle id="car248" type="car" depart="347.20" departLane="best" departSpeed="max">
        <route edges="C0D0 D0D1 D1D2 D2C2 C2B2 B2A2 A2left2" />
    </vehicle>
    <vehicle id="bike62" type="bike_bicycle" depart="347.20" departLane="best" departSpeed="max">
        <route edges="A0A1 A1A2 A2B2 B2C2 C2C1" />
    </vehicle>
    <person id="ped348" depart="348.00">
        <walk edges="B0B1 B1B2 C2B2 C3C2" />
    </person>
    <vehicle id="car249" type="car" depart="348.60" departLane="best" departSpeed="max">
        <route edges="left3A3 A3A2 A2A1" />
    </vehicle>
    <person id="ped349" depart="349.00">
        <walk edges="B1B2 B2B3 C3B3" />
    </person>
    <vehicle id="car250" type="car" depart="350.00" departLane="best" departSpeed="max">
        <route edges="B3B2 B2B1 B1B0 B0A0 A0left0" />
    </vehicle>
    <vehicle id="bus10" type="bus_bus" depart="350.00" departLane="best" departSpeed="max">
        <route edges="A2B2 B2C2 C2D2 D2D3 D3right3" />
    </vehicle>
    <person id="ped350" depart="350.00">
        <walk edges="D3C3 D2D3 D1D2 right1D1" />
    </person>
    <person id="ped351" depart="351.00">
        <walk edges="C1B1 A1B1 A1A0" />
    </person>
    <vehicle id="car251" type="car" depart="351.40" departLane="best" departSpeed="max">
        <route edges="A0A1 A1A2 A2A3 A3B3 B3B2" />
    </vehicle>
    <person id="ped352" depart="352.00">
        <walk edges="right0D0 D0D1 D2D1" />
    </person>
    <vehicle id="car252" type="car" depart="352.80" departLane="best" departSpeed="max">
        <route edges="left1A1 A1A2 A2A3 A3top0" />
    </vehicle>
    <vehicle id="bike63" type="bike_bicycle" depart="352.80" departLane="best" departSpeed="max">
        <route edges="B1A1 A1A2 A2B2 B2B1 B1B0" />
    </vehicle>
    <person id="ped353" depart="353.00">
        <walk edges="D2D3 D2D1 C1D1 C1C0 C0B0" />
    </person>
    <person id="ped354" depart="354.00">
        <walk edges="A3left3 A3A2 A2A1 A1A0 A0left0" />
    </person>
    <vehicle id="car253" type="car" depart="354.20" departLane="best" departSpeed="max">
        <route edges="C1C2 C2D2 D2D1 D1D0 D0bottom3" />
    </vehicle>
    <person id="ped355" depart="355.00">
        <walk edges="D1D0 D2D1 D2C2 C2C3" />
    </person>
    <vehicle id="car254" type="car" depart="355.60" departLane="best" departSpeed="max">
        <route edges="right0D0 D0C0 C0B0 B0B1 B1B2 B2B3 B3C3" />
    </vehicle>
    <person id="ped356" depart="356.00">
        <walk edges="A1left1 A1A0 A0bottom0" />
    </person>
    <vehicle id="car255" type="car" depart="357.00" departLane="best" departSpeed="max">
        <route edges="left3A3 A3B3 B3C3 C3D3 D3right3" />
    </vehicle>
    <vehicle id="truck17" type="truck_truck" depart="357.00" departLane="best" departSpeed="max">
        <route edges="left1A1 A1B1 B1C1 C1C0 C0bottom2" />
    </vehicle>
    <vehicle id="moto17" type="moto_motorcycle" depart="357.00" departLane="best" departSpeed="max">
        <route edges="left3A3 A3A2 A2A1 A1A0 A0B0 B0C0 C0D0" />
    </vehicle>
    <person id="ped357" depart="357.00">
        <walk edges="bottom3D0 D0D1 D1D2 D2C2 C2B2 B2A2 A3A2" />
    </person>
    <person id="ped358" depart="358.00">
        <walk edges="A3A2 B3A3 C3B3 D3C3 D3top3" />
    </person>
    <vehicle id="car256" type="car" depart="358.40" departLane="best" departSpeed="max">
        <route edges="right2D2 D2C2 C2C3 C3B3" />
    </vehicle>
    <vehicle id="bike64" type="bike_bicycle" depart="358.40" departLane="best" departSpeed="max">
        <route edges="A3B3 B3top1" />
    </vehicle>
    <person id="ped359" depart="359.00">
        <walk edges="right3D3 D2D3 C2D2 B2C2 B1B2" />
    </person>
    <vehicle id="car257" type="car" depart="359.80" departLane="best" departSpeed="max">
        <route edges="left3A3 A3B3 B3C3 C3D3 D3right3" />
    </vehicle>
    <person id="ped360" depart="360.00">
        <walk edges="B2B1 B2B3 C3B3" />
    </person>
    <person id="ped361" depart="361.00">
        <walk edges="D1D2 C1D1" />
    </person>
    <vehicle id="car258" type="car" depart="361.20" departLane="best" departSpeed="max">
        <route edges="left2A2 A2B2 B2C2 C2D2 D2D3 D3C3" />
    </vehicle>
    <person id="ped362" depart="362.00">
        <walk edges="bottom0A0 B0A0 B1B0" />
    </person>
    <vehicle id="car259" type="car" depart="362.60" departLane="best" departSpeed="max">
        <route edges="right3D3 D3C3 C3B3 B3A3 A3A2 A2A1 A1A0 A0left0" />
    </vehicle>
    <person id="ped363" depart="363.00">
        <walk edges="B1A1 B2B1 C2B2 C2C3" />
    </person>
    <vehicle id="car260" type="car" depart="364.00" departLane="best" departSpeed="max">
        <route edges="right1D1 D1C1 C1B1" />
    </vehicle>
    <vehicle id="bike65" type="bike_bicycle" depart="364.00" departLane="best" departSpeed="max">
        <route edges="B1C1 C1C2 C2B2" />
    </vehicle>
    <person id="ped364" depart="364.00">
        <walk edges="top0A3 B3A3 C3B3 D3C3" />
    </person>
    <person id="ped365" depart="365.00">
        <walk edges="B1A1 B2B1 B3B2 C3B3 D3C3 right3D3" />
    </person>
    <vehicle id="car261" type="car" depart="365.40" departLane="best" departSpeed="max">
        <route edges="C3C2 C2C1 C1B1 B1A1 A1left1" />
    </vehicle>
    <person id="ped366" depart="366.00">
        <walk edges="A0bottom0 A1A0 A2A1 A2left2" />
    </person>
    <vehicle id="car262" type="car" depart="366.80" departLane="best" departSpeed="max">
        <route edges="top2C3 C3C2 C2C1 C1C0 C0B0" />
    </vehicle>
    <person id="ped367" depart="367.00">
        <walk edges="D1right1 D1C1 C1B1 B1A1 A2A1 left2A2" />
    </person>
    <person id="ped368" depart="368.00">
        <walk edges="D2D1 D1D0 C0D0 C0bottom2" />
    </person>
    <vehicle id="car263" type="car" depart="368.20" departLane="best" departSpeed="max">
        <route edges="bottom3D0 D0C0 C0B0 B0A0 A0left0" />
    </vehicle>
    <person id="ped369" depart="369.00">
        <walk edges="D2D1 D2D3 D3right3" />
    </person>
    <vehicle id="car264" type="car" depart="369.60" departLane="best" departSpeed="max">
        <route edges="A2A1 A1B1 B1B2 B2C2" />
    </vehicle>
    <vehicle id="bike66" type="bike_bicycle" depart="369.60" departLane="best" departSpeed="max">
        <route edges="B2B1 B1A1 A1left1" />
    </vehicle>
    <person id="ped370" depart="370.00">
        <walk edges="B2B1 B2C2 C2D2" />
    </person>
    <vehicle id="car265" type="car" depart="371.00" departLane="best" departSpeed="max">
        <route edges="D1D0 D0C0 C0B0 B0A0 A0A1 A1A2 A2A3 A3left3" />
    </vehicle>
    <person id="ped371" depart="371.00">
        <walk edges="D0right0 D0D1 D1D2 D2D3 D3C3 C3B3 top1B3" />
    </person>
    <person id="ped372" depart="372.00">
        <walk edges="B0B1 B2B1" />
    </person>
    <vehicle id="car266" type="car" depart="372.40" departLane="best" departSpeed="max">
        <route edges="B0B1 B1B2 B2B3 B3C3 C3D3 D3top3" />
    </vehicle>
    <person id="ped373" depart="373.00">
        <walk edges="D0bottom3 D1D0 D2D1 D3D2 D3top3" />
    </person>
    <vehicle id="car267" type="car" depart="373.80" departLane="best" departSpeed="max">
        <route edges="right3D3 D3C3 C3C2 C2C1 C1C0" />
    </vehicle>
    <person id="ped374" depart="374.00">
        <walk edges="C2C1 B2C2 B1B2" />
    </person>
    <person id="ped375" depart="375.00">
        <walk edges="top3D3 D2D3 D2right2" />
    </person>
    <vehicle id="car268" type="car" depart="375.20" departLane="best" departSpeed="max">
        <route edges="A2A1 A1A0 A0B0 B0C0 C0D0 D0right0" />
    </vehicle>
    <vehicle id="bike67" type="bike_bicycle" depart="375.20" departLane="best" departSpeed="max">
        <route edges="B3A3 A3A2 A2A1 A1A0 A0B0 B0bottom1" />
    </vehicle>
    <person id="ped376" depart="376.00">
        <walk edges="A1B1 A2A1 A3A2 A3left3" />
    </person>
    <vehicle id="car269" type="car" depart="376.60" departLane="best" departSpeed="max">
        <route edges="bottom2C0 C0C1 C1C2 C2C3 C3top2" />
    </vehicle>
    <person id="ped377" depart="377.00">
        <walk edges="A1A0 A1A2 B2A2 C2B2 D2C2 D3D2" />
    </person>
    <vehicle id="car270" type="car" depart="378.00" departLane="best" departSpeed="max">
        <route edges="top1B3 B3B2 B2A2 A2left2" />
    </vehicle>
    <vehicle id="truck18" type="truck_truck" depart="378.00" departLane="best" departSpeed="max">
        <route edges="C1C2 C2B2 B2B3 B3C3" />
    </vehicle>
    <vehicle id="moto18" type="moto_motorcycle" depart="378.00" departLane="best" departSpeed="max">
        <route edges="C3C2 C2B2 B2A2 A2A3 A3top0" />
    </vehicle>
    <person id="ped378" depart="378.00">
        <walk edges="A3left3 B3A3 C3B3 D3C3 D2D3 D1D2 right1D1" />
    </person>
    <person id="ped379" depart="379.00">
        <walk edges="D0right0 D0D1 D1D2 D2D3 D3C3 C3B3" />
    </person>
    <vehicle id="car271" type="car" depart="379.40" departLane="best" departSpeed="max">
        <route edges="left1A1 A1A2 A2A3 A3B3 B3C3 C3C2" />
    </vehicle>
    <person id="ped380" depart="380.00">
        <walk edges="D0D1 D1C1 C1B1 B1B2" />
    </person>
    <vehicle id="car272" type="car" depart="380.80" departLane="best" departSpeed="max">
        <route edges="bottom2C0 C0B0 B0A0 A0left0" />
    </vehicle>
    <vehicle id="bike68" type="bike_bicycle" depart="380.80" departLane="best" departSpeed="max">
        <route edges="B2B1 B1C1 C1D1 D1D2 D2D3 D3top3" />
    </vehicle>
    <person id="ped381" depart="381.00">
        <walk edges="bottom0A0 A0A1 A1A2 A2A3 A3left3" />
    </person>
    <person id="ped382" depart="382.00">
        <walk edges="C0bottom2 C1C0 C1B1 B1A1 A1left1" />
    </person>
    <vehicle id="car273" type="car" depart="382.20" departLane="best" departSpeed="max">
        <route edges="D2D1 D1C1 C1B1 B1B0 B0C0" />
    </vehicle>
    <person id="ped383" depart="383.00">
        <walk edges="A3top0 B3A3 C3B3 D3C3" />
    </person>
    <vehicle id="car274" type="car" depart="383.60" departLane="best" departSpeed="max">
        <route edges="left3A3 A3B3 B3C3 C3D3 D3D2 D2D1" />
    </vehicle>
    <person id="ped384" depart="384.00">
        <walk edges="C1D1 D2D1 right2D2" />
    </person>
    <vehicle id="car275" type="car" depart="385.00" departLane="best" departSpeed="max">
        <route edges="right3D3 D3C3 C3C2 C2C1 C1C0 C0bottom2" />
    </vehicle>
    <vehicle id="bus11" type="bus_bus" depart="385.00" departLane="best" departSpeed="max">
        <route edges="right3D3 D3C3 C3B3 B3A3 A3top0" />
    </vehicle>
    <person id="ped385" depart="385.00">
        <walk edges="A2left2 A3A2 top0A3" />
    </person>
    <person id="ped386" depart="386.00">
        <walk edges="A2B2 C2B2 D2C2" />
    </person>
    <vehicle id="car276" type="car" depart="386.40" departLane="best" departSpeed="max">
        <route edges="bottom2C0 C0B0 B0A0" />
    </vehicle>
    <vehicle id="bike69" type="bike_bicycle" depart="386.40" departLane="best" departSpeed="max">
        <route edges="C3D3 D3D2 D2D1 D1right1" />
    </vehicle>
    <person id="ped387" depart="387.00">
        <walk edges="bottom3D0 D0C0" />
    </person>
    <vehicle id="car277" type="car" depart="387.80" departLane="best" departSpeed="max">
        <route edges="D1D0 D0C0 C0C1 C1D1 D1D2 D2D3 D3top3" />
    </vehicle>
    <person id="ped388" depart="388.00">
        <walk edges="B1A1 C1B1 D1C1 D1D2 D2right2" />
    </person>
    <person id="ped389" depart="389.00">
        <walk edges="top1B3 B3B2 B2B1 B1B0 A0B0 bottom0A0" />
    </person>
    <vehicle id="car278" type="car" depart="389.20" departLane="best" departSpeed="max">
        <route edges="bottom0A0 A0B0 B0C0 C0C1" />
    </vehicle>
    <person id="ped390" depart="390.00">
        <walk edges="B2A2 A2A3 A3top0" />
    </person>
    <vehicle id="car279" type="car" depart="390.60" departLane="best" departSpeed="max">
        <route edges="left0A0 A0B0 B0B1 B1B2 B2A2" />
    </vehicle>
    <person id="ped391" depart="391.00">
        <walk edges="right1D1 D0D1 C0D0" />
    </person>
    <vehicle id="car280" type="car" depart="392.00" departLane="best" departSpeed="max">
        <route edges="right1D1 D1C1 C1C2 C2C3 C3B3" />
    </vehicle>
    <vehicle id="bike70" type="bike_bicycle" depart="392.00" departLane="best" departSpeed="max">
        <route edges="D1D0 D0C0 C0C1 C1C2 C2C3 C3D3 D3right3" />
    </vehicle>
    <person id="ped392" depart="392.00">
        <walk edges="B1B0 B1C1 C1D1 D1right1" />
    </person>
    <person id="ped393" depart="393.00">
        <walk edges="A3top0 A2A3 A1A2 A0A1 A0B0" />
    </person>
    <vehicle id="car281" type="car" depart="393.40" departLane="best" departSpeed="max">
        <route edges="right1D1 D1C1 C1B1 B1A1 A1A2 A2left2" />
    </vehicle>
    <person id="ped394" depart="394.00">
        <walk edges="D0bottom3 D0C0 C0B0" />
    </person>
    <vehicle id="car282" type="car" depart="394.80" departLane="best" departSpeed="max">
        <route edges="left0A0 A0B0 B0C0 C0D0 D0D1 D1D2 D2D3 D3right3" />
    </vehicle>
    <person id="ped395" depart="395.00">
        <walk edges="A3left3 B3A3 C3B3 D3C3 D3right3" />
    </person>
    <person id="ped396" depart="396.00">
        <walk edges="A3left3 A3B3 B3C3 C2C3 C1C2 C0C1 D0C0" />
    </person>
    <vehicle id="car283" type="car" depart="396.20" departLane="best" departSpeed="max">
        <route edges="bottom1B0 B0C0 C0D0 D0D1" />
    </vehicle>
    <person id="ped397" depart="397.00">
        <walk edges="B0B1 C0B0 D0C0" />
    </person>
    <vehicle id="car284" type="car" depart="397.60" departLane="best" departSpeed="max">
        <route edges="B1B2 B2C2 C2D2 D2D3 D3top3" />
    </vehicle>
    <vehicle id="bike71" type="bike_bicycle" depart="397.60" departLane="best" departSpeed="max">
        <route edges="C2B2 B2B3 B3C3" />
    </vehicle>
    <person id="ped398" depart="398.00">
        <walk edges="D1C1 D2D1 D2D3" />
    </person>
    <vehicle id="car285" type="car" depart="399.00" departLane="best" departSpeed="max">
        <route edges="left1A1 A1A2 A2A3 A3left3" />
    </vehicle>
    <vehicle id="truck19" type="truck_truck" depart="399.00" departLane="best" departSpeed="max">
        <route edges="right2D2 D2C2 C2C3 C3top2" />
    </vehicle>
    <vehicle id="moto19" type="moto_motorcycle" depart="399.00" departLane="best" departSpeed="max">
        <route edges="B3C3 C3C2 C2D2" />
    </vehicle>
    <person id="ped399" depart="399.00">
        <walk edges="D0bottom3 D1D0 D2D1 D2C2 C2B2 B2A2" />
    </person>
    <person id="ped400" depart="400.00">
        <walk edges="top2C3 C3B3" />
    </person>
    <vehicle id="car286" type="car" depart="400.40" departLane="best" departSpeed="max">
        <route edges="B2C2 C2C1 C1C0 C0bottom2" />
    </vehicle>
    <person id="ped401" depart="401.00">
        <walk edges="right2D2 D1D2 D0D1 C0D0 B0C0 bottom1B0" />
    </person>
    <vehicle id="car287" type="car" depart="401.80" departLane="best" departSpeed="max">
        <route edges="bottom2C0 C0C1 C1B1 B1A1 A1left1" />
    </vehicle>
    <person id="ped402" depart="402.00">
        <walk edges="B0C0 bottom2C0" />
    </person>
    <person id="ped403" depart="403.00">
        <walk edges="A3left3 B3A3 C3B3" />
    </person>
    <vehicle id="car288" type="car" depart="403.20" departLane="best" departSpeed="max">
        <route edges="right3D3 D3C3 C3B3 B3top1" />
    </vehicle>
    <vehicle id="bike72" type="bike_bicycle" depart="403.20" departLane="best" departSpeed="max">
        <route edges="B2A2 A2A3 A3top0" />
    </vehicle>
    <person id="ped404" depart="404.00">
        <walk edges="D3top3 D3D2 D2D1 C1D1 B1C1" />
    </person>
    <vehicle id="car289" type="car" depart="404.60" departLane="best" departSpeed="max">
        <route edges="right0D0 D0C0 C0C1" />
    </vehicle>
    <person id="ped405" depart="405.00">
        <walk edges="D0C0 C0B0 B0A0 A1A0" />
    </person>
    <vehicle id="car290" type="car" depart="406.00" departLane="best" departSpeed="max">
        <route edges="C2D2 D2D1 D1right1" />
    </vehicle>
    <person id="ped406" depart="406.00">
        <walk edges="B2A2 A1A2 A1A0 A0left0" />
    </person>
    <person id="ped407" depart="407.00">
        <walk edges="left1A1 A1B1 B1C1 C0C1 D0C0" />
    </person>
    <vehicle id="car291" type="car" depart="407.40" departLane="best" departSpeed="max">
        <route edges="top3D3 D3C3 C3B3 B3A3 A3left3" />
    </vehicle>
    <person id="ped408" depart="408.00">
        <walk edges="B3top1 B2B3 C2B2" />
    </person>
    <vehicle id="car292" type="car" depart="408.80" departLane="best" departSpeed="max">
        <route edges="top1B3 B3B2 B2B1 B1B0 B0C0 C0C1" />
    </vehicle>
    <vehicle id="bike73" type="bike_bicycle" depart="408.80" departLane="best" departSpeed="max">
        <route edges="right2D2 D2C2 C2B2 B2B3 B3C3" />
    </vehicle>
    <person id="ped409" depart="409.00">
        <walk edges="A2left2 B2A2 B2B3 B3C3" />
    </person>
    <person id="ped410" depart="410.00">
        <walk edges="bottom1B0 B0B1 B1B2 B2B3 B3A3 A3left3" />
    </person>
    <vehicle id="car293" type="car" depart="410.20" departLane="best" departSpeed="max">
        <route edges="top0A3 A3A2 A2B2 B2C2 C2D2 D2D3" />
    </vehicle>
    <person id="ped411" depart="411.00">
        <walk edges="C0B0 C1C0 D1C1 right1D1" />
    </person>
    <vehicle id="car294" type="car" depart="411.60" departLane="best" departSpeed="max">
        <route edges="C3B3 B3B2 B2C2 C2D2 D2D1 D1D0" />
    </vehicle>
    <person id="ped412" depart="412.00">
        <walk edges="left3A3 A3B3 B3C3" />
    </person>
    <vehicle id="car295" type="car" depart="413.00" departLane="best" departSpeed="max">
        <route edges="bottom1B0 B0B1 B1B2 B2B3 B3C3 C3D3 D3right3" />
    </vehicle>
    <person id="ped413" depart="413.00">
        <walk edges="A2left2 B2A2 C2B2 D2C2 D2D3" />
    </person>
    <person id="ped414" depart="414.00">
        <walk edges="B0bottom1 B0A0 A0A1" />
    </person>
    <vehicle id="car296" type="car" depart="414.40" departLane="best" departSpeed="max">
        <route edges="C3C2 C2B2 B2A2 A2A3 A3top0" />
    </vehicle>
    <vehicle id="bike74" type="bike_bicycle" depart="414.40" departLane="best" departSpeed="max">
        <route edges="D1D0 D0C0 C0C1 C1C2 C2D2 D2right2" />
    </vehicle>
    <person id="ped415" depart="415.00">
        <walk edges="C2D2 C1C2 C0C1 B0C0 A0B0 A0bottom0" />
    </person>
    <vehicle id="car297" type="car" depart="415.80" departLane="best" departSpeed="max">
        <route edges="left1A1 A1B1 B1C1 C1D1 D1D2 D2D3 D3top3" />
    </vehicle>
    <person id="ped416" depart="416.00">
        <walk edges="B2B3 B2B1 B1B0 A0B0 left0A0" />
    </person>
    <person id="ped417" depart="417.00">
        <walk edges="B2A2 B2C2 C2D2 D2D1" />
    </person>
    <vehicle id="car298" type="car" depart="417.20" departLane="best" departSpeed="max">
        <route edges="bottom2C0 C0C1 C1B1 B1A1 A1left1" />
    </vehicle>
    <person id="ped418" depart="418.00">
        <walk edges="B1A1 A1A2" />
    </person>
    <vehicle id="car299" type="car" depart="418.60" departLane="best" departSpeed="max">
        <route edges="left0A0 A0B0 B0C0 C0bottom2" />
    </vehicle>
    <person id="ped419" depart="419.00">
        <walk edges="A1A0 A1A2 A2A3 A3B3" />
    </person>
    <vehicle id="car300" type="car" depart="420.00" departLane="best" departSpeed="max">
        <route edges="bottom2C0 C0B0 B0B1" />
    </vehicle>
    <vehicle id="bus12" type="bus_bus" depart="420.00" departLane="best" departSpeed="max">
        <route edges="top1B3 B3B2 B2B1 B1B0 B0C0 C0D0" />
    </vehicle>
    <vehicle id="truck20" type="truck_truck" depart="420.00" departLane="best" departSpeed="max">
        <route edges="right3D3 D3C3 C3B3 B3A3 A3A2 A2A1 A1A0 A0bottom0" />
    </vehicle>
    <vehicle id="moto20" type="moto_motorcycle" depart="420.00" departLane="best" departSpeed="max">
        <route edges="A2A3 A3B3 B3C3 C3D3 D3right3" />
    </vehicle>
    <vehicle id="bike75" type="bike_bicycle" depart="420.00" departLane="best" departSpeed="max">
        <route edges="C2C3 C3B3 B3B2 B2A2 A2left2" />
    </vehicle>
    <person id="ped420" depart="420.00">
        <walk edges="B3A3 B3B2 B2B1 A1B1" />
    </person>
    <person id="ped421" depart="421.00">
        <walk edges="C1D1 C1B1 B1B2" />
    </person>
    <vehicle id="car301" type="car" depart="421.40" departLane="best" departSpeed="max">
        <route edges="left1A1 A1A2 A2A3 A3B3" />
    </vehicle>
    <person id="ped422" depart="422.00">
        <walk edges="C3top2 C3C2 C2C1 B1C1 B1B0 B0A0" />
    </person>
    <vehicle id="car302" type="car" depart="422.80" departLane="best" departSpeed="max">
        <route edges="right2D2 D2C2 C2B2 B2A2 A2A1 A1A0 A0bottom0" />
    </vehicle>
    <person id="ped423" depart="423.00">
        <walk edges="A0left0 A0B0 bottom1B0" />
    </person>
    <person id="ped424" depart="424.00">
        <walk edges="C1C2 C1D1 D1D0" />
    </person>
    <vehicle id="car303" type="car" depart="424.20" departLane="best" departSpeed="max">
        <route edges="right3D3 D3C3 C3B3 B3B2 B2B1 B1B0" />
    </vehicle>
    <person id="ped425" depart="425.00">
        <walk edges="C2C3 C2B2 B2A2" />
    </person>
    <vehicle id="car304" type="car" depart="425.60" departLane="best" departSpeed="max">
        <route edges="left3A3 A3B3 B3C3 C3D3 D3D2 D2D1 D1right1" />
    </vehicle>
    <vehicle id="bike76" type="bike_bicycle" depart="425.60" departLane="best" departSpeed="max">
        <route edges="D2D3 D3C3 C3C2 C2C1 C1C0 C0D0 D0bottom3" />
    </vehicle>
    <person id="ped426" depart="426.00">
        <walk edges="B3top1 C3B3 D3C3 D2D3 D2right2" />
    </person>
    <vehicle id="car305" type="car" depart="427.00" departLane="best" departSpeed="max">
        <route edges="top3D3 D3C3 C3B3 B3top1" />
    </vehicle>
    <person id="ped427" depart="427.00">
        <walk edges="right1D1 C1D1 B1C1 B1B0 B0A0" />
    </person>
    <person id="ped428" depart="428.00">
        <walk edges="B1B2 B2A2 A3A2" />
    </person>
    <vehicle id="car306" type="car" depart="428.40" departLane="best" departSpeed="max">
        <route edges="left1A1 A1B1 B1C1 C1D1 D1D2 D2right2" />
    </vehicle>
    <person id="ped429" depart="429.00">
        <walk edges="B2B1 B1B2" />
    </person>
    <vehicle id="car307" type="car" depart="429.80" departLane="best" departSpeed="max">
        <route edges="bottom3D0 D0C0 C0B0 B0B1 B1B2 B2B3 B3C3" />
    </vehicle>
    <person id="ped430" depart="430.00">
        <walk edges="A1left1 B1A1 C1B1 D1C1 D1right1" />
    </person>
    <person id="ped431" depart="431.00">
        <walk edges="A3A2 B2A2 C2B2 C1C2 C1D1 D1D0" />
    </person>
    <vehicle id="car308" type="car" depart="431.20" departLane="best" departSpeed="max">
        <route edges="right0D0 D0C0 C0C1 C1C2 C2B2 B2A2" />
    </vehicle>
    <vehicle id="bike77" type="bike_bicycle" depart="431.20" departLane="best" departSpeed="max">
        <route edges="right3D3 D3C3 C3B3 B3B2 B2C2" />
    </vehicle>
    <person id="ped432" depart="432.00">
        <walk edges="B0B1 B1B2 B2B3 C3B3 D3C3" />
    </person>
    <vehicle id="car309" type="car" depart="432.60" departLane="best" departSpeed="max">
        <route edges="left3A3 A3A2 A2A1 A1left1" />
    </vehicle>
    <person id="ped433" depart="433.00">
        <walk edges="A3left3 B3A3 C3B3 D3C3 D2D3 D1D2 right1D1" />
    </person>
    <vehicle id="car310" type="car" depart="434.00" departLane="best" departSpeed="max">
        <route edges="bottom2C0 C0C1 C1C2 C2C3 C3D3 D3top3" />
    </vehicle>
    <person id="ped434" depart="434.00">
        <walk edges="C2C1 C3C2 C3B3 top1B3" />
    </person>
    <person id="ped435" depart="435.00">
        <walk edges="C1C0 B1C1" />
    </person>
    <vehicle id="car311" type="car" depart="435.40" departLane="best" departSpeed="max">
        <route edges="D2C2 C2C1 C1D1 D1D0 D0C0" />
    </vehicle>
    <person id="ped436" depart="436.00">
        <walk edges="right3D3 D2D3 C2D2 B2C2 A2B2 left2A2" />
    </person>
    <vehicle id="car312" type="car" depart="436.80" departLane="best" departSpeed="max">
        <route edges="left3A3 A3B3 B3C3 C3D3 D3D2 D2D1" />
    </vehicle>
    <vehicle id="bike78" type="bike_bicycle" depart="436.80" departLane="best" departSpeed="max">
        <route edges="A3A2 A2B2 B2C2 C2D2" />
    </vehicle>
    <person id="ped437" depart="437.00">
        <walk edges="C3B3 B2B3 B1B2 B0B1" />
    </person>
    <person id="ped438" depart="438.00">
        <walk edges="A2A1 B1A1 C1B1 C1D1" />
    </person>
    <vehicle id="car313" type="car" depart="438.20" departLane="best" departSpeed="max">
        <route edges="top0A3 A3B3 B3C3 C3D3 D3D2 D2D1" />
    </vehicle>
    <person id="ped439" depart="439.00">
        <walk edges="B2A2 B2B1 B1A1" />
    </person>
    <vehicle id="car314" type="car" depart="439.60" departLane="best" departSpeed="max">
        <route edges="top0A3 A3A2 A2A1 A1A0 A0bottom0" />
    </vehicle>
    <person id="ped440" depart="440.00">
        <walk edges="left0A0 A1A0 A2A1 A3A2 B3A3" />
    </person>
    <vehicle id="car315" type="car" depart="441.00" departLane="best" departSpeed="max">
        <route edges="top1B3 B3C3 C3D3 D3top3" />
    </vehicle>
    <vehicle id="truck21" type="truck_truck" depart="441.00" departLane="best" departSpeed="max">
        <route edges="A0B0 B0C0 C0D0 D0right0" />
    </vehicle>
    <vehicle id="moto21" type="moto_motorcycle" depart="441.00" departLane="best" departSpeed="max">
        <route edges="B1A1 A1A2 A2B2 B2C2 C2D2" />
    </vehicle>
    <person id="ped441" depart="441.00">
        <walk edges="C0C1 C1B1 B1A1 A1left1" />
    </person>
    <person id="ped442" depart="442.00">
        <walk edges="B2B3 B2B1 B1A1" />
    </person>
    <vehicle id="car316" type="car" depart="442.40" departLane="best" departSpeed="max">
        <route edges="right1D1 D1C1 C1B1 B1B2 B2C2" />
    </vehicle>
    <vehicle id="bike79" type="bike_bicycle" depart="442.40" departLane="best" departSpeed="max">
        <route edges="bottom2C0 C0B0 B0A0 A0bottom0" />
    </vehicle>
    <person id="ped443" depart="443.00">
        <walk edges="C2C3 C2C1 C1C0 B0C0" />
    </person>
    <vehicle id="car317" type="car" depart="443.80" departLane="best" departSpeed="max">
        <route edges="B0C0 C0D0 D0D1 D1D2 D2D3 D3C3 C3C2" />
    </vehicle>
    <person id="ped444" depart="444.00">
        <walk edges="right3D3 D2D3 D1D2 D1right1" />
    </person>
    <person id="ped445" depart="445.00">
        <walk edges="A2left2 A3A2 B3A3 C3B3 top2C3" />
    </person>
    <vehicle id="car318" type="car" depart="445.20" departLane="best" departSpeed="max">
        <route edges="right0D0 D0D1 D1D2 D2right2" />
    </vehicle>
    <person id="ped446" depart="446.00">
        <walk edges="D1D0 C0D0 B0C0 A0B0 bottom0A0" />
    </person>
    <vehicle id="car319" type="car" depart="446.60" departLane="best" departSpeed="max">
        <route edges="A2A1 A1B1 B1C1 C1D1 D1D0" />
    </vehicle>
    <person id="ped447" depart="447.00">
        <walk edges="C3B3 C2C3 C1C2 C0C1 C0D0 D0bottom3" />
    </person>
    <vehicle id="car320" type="car" depart="448.00" departLane="best" departSpeed="max">
        <route edges="C3D3 D3D2 D2D1 D1D0 D0C0 C0B0 B0bottom1" />
    </vehicle>
    <vehicle id="bike80" type="bike_bicycle" depart="448.00" departLane="best" departSpeed="max">
        <route edges="A1B1 B1C1 C1D1" />
    </vehicle>
    <person id="ped448" depart="448.00">
        <walk edges="D3D2 D2right2" />
    </person>
    <person id="ped449" depart="449.00">
        <walk edges="A0B0 A1A0 left1A1" />
    </person>
    <vehicle id="car321" type="car" depart="449.40" departLane="best" departSpeed="max">
        <route edges="B2B1 B1B0 B0C0 C0bottom2" />
    </vehicle>
    <person id="ped450" depart="450.00">
        <walk edges="B2B1 B2C2 C2D2 D1D2" />
    </person>
    <vehicle id="car322" type="car" depart="450.80" departLane="best" departSpeed="max">
        <route edges="left0A0 A0B0 B0B1 B1C1 C1D1 D1D0" />
    </vehicle>
    <person id="ped451" depart="451.00">
        <walk edges="bottom3D0 C0D0 B0C0 B0bottom1" />
    </person>
    <person id="ped452" depart="452.00">
        <walk edges="B3B2 B1B2 B0B1 bottom1B0" />
    </person>
    <vehicle id="car323" type="car" depart="452.20" departLane="best" departSpeed="max">
        <route edges="B3A3 A3A2 A2A1 A1A0 A0left0" />
    </vehicle>
    <person id="ped453" depart="453.00">
        <walk edges="top3D3 D3C3 C3B3 B3A3 A3left3" />
    </person>
    <vehicle id="car324" type="car" depart="453.60" departLane="best" departSpeed="max">
        <route edges="top0A3 A3A2 A2B2 B2C2 C2D2" />
    </vehicle>
    <vehicle id="bike81" type="bike_bicycle" depart="453.60" departLane="best" departSpeed="max">
        <route edges="A2A3 A3B3 B3B2 B2B1 B1B0 B0C0 C0C1" />
    </vehicle>
    <person id="ped454" depart="454.00">
        <walk edges="C3top2 top2C3" />
    </person>
    <vehicle id="car325" type="car" depart="455.00" departLane="best" departSpeed="max">
        <route edges="C1D1 D1D2 D2D3 D3C3" />
    </vehicle>
    <vehicle id="bus13" type="bus_bus" depart="455.00" departLane="best" departSpeed="max">
        <route edges="B1A1 A1A2 A2B2 B2C2 C2D2 D2D1" />
    </vehicle>
    <person id="ped455" depart="455.00">
        <walk edges="A0bottom0 B0A0 C0B0" />
    </person>
    <person id="ped456" depart="456.00">
        <walk edges="right2D2 D1D2 C1D1 C0C1" />
    </person>
    <vehicle id="car326" type="car" depart="456.40" departLane="best" departSpeed="max">
        <route edges="C2C1 C1B1 B1A1 A1A2 A2A3 A3left3" />
    </vehicle>
    <person id="ped457" depart="457.00">
        <walk edges="D3D2 D2D1 C1D1 C0C1" />
    </person>
    <vehicle id="car327" type="car" depart="457.80" departLane="best" departSpeed="max">
        <route edges="A0B0 B0C0 C0D0 D0D1 D1D2" />
    </vehicle>
    <person id="ped458" depart="458.00">
        <walk edges="C2C1 B2C2 A2B2 A1A2" />
    </person>
    <person id="ped459" depart="459.00">
        <walk edges="A0A1 A1B1 B1C1 C1D1" />
    </person>
    <vehicle id="car328" type="car" depart="459.20" departLane="best" departSpeed="max">
        <route edges="left2A2 A2B2 B2B3" />
    </vehicle>
    <vehicle id="bike82" type="bike_bicycle" depart="459.20" departLane="best" departSpeed="max">
        <route edges="A3A2 A2B2 B2C2 C2C1 C1B1" />
    </vehicle>
    <person id="ped460" depart="460.00">
        <walk edges="A0A1 A1A2 A2A3 B3A3 C3B3" />
    </person>
    <vehicle id="car329" type="car" depart="460.60" departLane="best" departSpeed="max">
        <route edges="bottom2C0 C0C1 C1C2 C2C3 C3B3 B3A3 A3left3" />
    </vehicle>
    <person id="ped461" depart="461.00">
        <walk edges="B1C1 B2B1" />
    </person>
    <vehicle id="car330" type="car" depart="462.00" departLane="best" departSpeed="max">
        <route edges="left1A1 A1B1 B1C1 C1C0" />
    </vehicle>
    <vehicle id="truck22" type="truck_truck" depart="462.00" departLane="best" departSpeed="max">
        <route edges="left2A2 A2B2 B2C2 C2C1 C1C0 C0bottom2" />
    </vehicle>
    <vehicle id="moto22" type="moto_motorcycle" depart="462.00" departLane="best" departSpeed="max">
        <route edges="left1A1 A1B1 B1B0 B0bottom1" />
    </vehicle>
    <person id="ped462" depart="462.00">
        <walk edges="D0C0 D1D0" />
    </person>
    <person id="ped463" depart="463.00">
        <walk edges="C2B2 C2D2 D1D2 D0D1" />
    </person>
    <vehicle id="car331" type="car" depart="463.40" departLane="best" departSpeed="max">
        <route edges="top3D3 D3C3 C3B3 B3A3 A3top0" />
    </vehicle>
    <person id="ped464" depart="464.00">
        <walk edges="D1D0 C1D1 B1C1 B0B1" />
    </person>
    <vehicle id="car332" type="car" depart="464.80" departLane="best" departSpeed="max">
        <route edges="C3B3 B3B2 B2C2 C2C1 C1B1" />
    </vehicle>
    <vehicle id="bike83" type="bike_bicycle" depart="464.80" departLane="best" departSpeed="max">
        <route edges="B2A2 A2A3 A3B3 B3top1" />
    </vehicle>
    <person id="ped465" depart="465.00">
        <walk edges="D3C3 C3top2" />
    </person>
    <person id="ped466" depart="466.00">
        <walk edges="C1D1 C2C1 C3C2 C3B3 B3top1" />
    </person>
    <vehicle id="car333" type="car" depart="466.20" departLane="best" departSpeed="max">
        <route edges="left3A3 A3B3 B3C3 C3D3 D3D2 D2D1 D1D0 D0right0" />
    </vehicle>
    <person id="ped467" depart="467.00">
        <walk edges="A0B0 B1B0 C1B1 C2C1" />
    </person>
    <vehicle id="car334" type="car" depart="467.60" departLane="best" departSpeed="max">
        <route edges="A2A3 A3B3 B3C3 C3C2 C2C1" />
    </vehicle>
    <person id="ped468" depart="468.00">
        <walk edges="C2D2 B2C2 A2B2 A2A1" />
    </person>
    <vehicle id="car335" type="car" depart="469.00" departLane="best" departSpeed="max">
        <route edges="bottom3D0 D0D1 D1D2 D2right2" />
    </vehicle>
    <person id="ped469" depart="469.00">
        <walk edges="D0C0 bottom3D0" />
    </person>
    <person id="ped470" depart="470.00">
        <walk edges="left1A1 B1A1" />
    </person>
    <vehicle id="car336" type="car" depart="470.40" departLane="best" departSpeed="max">
        <route edges="left1A1 A1B1 B1B0 B0bottom1" />
    </vehicle>
    <vehicle id="bike84" type="bike_bicycle" depart="470.40" departLane="best" departSpeed="max">
        <route edges="C1C2 C2B2 B2A2 A2A3" />
    </vehicle>
    <person id="ped471" depart="471.00">
        <walk edges="A3A2 left2A2" />
    </person>
    <vehicle id="car337" type="car" depart="471.80" departLane="best" departSpeed="max">
        <route edges="left2A2 A2B2 B2C2 C2D2" />
    </vehicle>
    <person id="ped472" depart="472.00">
        <walk edges="B0B1 B1B2 C2B2 C3C2" />
    </person>
    <person id="ped473" depart="473.00">
        <walk edges="D1right1 D2D1 D3D2 D3C3 C3B3 B3A3 A3left3" />
    </person>
    <vehicle id="car338" type="car" depart="473.20" departLane="best" departSpeed="max">
        <route edges="left3A3 A3B3 B3C3 C3D3 D3D2 D2D1 D1D0 D0bottom3" />
    </vehicle>
    <person id="ped474" depart="474.00">
        <walk edges="left2A2 B2A2 B3B2" />
    </person>
    <vehicle id="car339" type="car" depart="474.60" departLane="best" departSpeed="max">
        <route edges="left3A3 A3B3 B3C3 C3D3 D3D2 D2D1 D1right1" />
    </vehicle>
    <person id="ped475" depart="475.00">
        <walk edges="C3C2 C3B3 B3A3 top0A3" />
    </person>
    <vehicle id="car340" type="car" depart="476.00" departLane="best" departSpeed="max">
        <route edges="left2A2 A2B2 B2C2 C2D2 D2right2" />
    </vehicle>
    <vehicle id="bike85" type="bike_bicycle" depart="476.00" departLane="best" departSpeed="max">
        <route edges="top2C3 C3C2 C2C1 C1B1 B1B2" />
    </vehicle>
    <person id="ped476" depart="476.00">
        <walk edges="bottom0A0 A0A1 A1A2 B2A2 C2B2 D2C2 right2D2" />
    </person>
    <person id="ped477" depart="477.00">
        <walk edges="B0C0 B1B0 B1A1 A2A1 left2A2" />
    </person>
    <vehicle id="car341" type="car" depart="477.40" departLane="best" departSpeed="max">
        <route edges="bottom1B0 B0B1 B1C1 C1C2" />
    </vehicle>
    <person id="ped478" depart="478.00">
        <walk edges="B3A3 A2A3 A1A2 A1A0" />
    </person>
    <vehicle id="car342" type="car" depart="478.80" departLane="best" departSpeed="max">
        <route edges="right1D1 D1C1 C1B1 B1A1 A1A0 A0left0" />
    </vehicle>
    <person id="ped479" depart="479.00">
        <walk edges="D2D3 C3D3 B3C3 A3B3" />
    </person>
    <person id="ped480" depart="480.00">
        <walk edges="D1D0 C1D1 B1C1 B1B0" />
    </person>
    <vehicle id="car343" type="car" depart="480.20" departLane="best" departSpeed="max">
        <route edges="C3D3 D3D2 D2D1 D1D0 D0right0" />
    </vehicle>
    <person id="ped481" depart="481.00">
        <walk edges="A1A2 B2A2 C2B2 D2C2 D2D3" />
    </person>
    <vehicle id="car344" type="car" depart="481.60" departLane="best" departSpeed="max">
        <route edges="B3B2 B2B1 B1A1 A1left1" />
    </vehicle>
    <vehicle id="bike86" type="bike_bicycle" depart="481.60" departLane="best" departSpeed="max">
        <route edges="A0A1 A1A2 A2A3 A3top0" />
    </vehicle>
    <person id="ped482" depart="482.00">
        <walk edges="top1B3 C3B3 D3C3 right3D3" />
    </person>
    <vehicle id="car345" type="car" depart="483.00" departLane="best" departSpeed="max">
        <route edges="left0A0 A0B0 B0C0 C0D0 D0D1 D1D2 D2D3 D3top3" />
    </vehicle>
    <vehicle id="truck23" type="truck_truck" depart="483.00" departLane="best" departSpeed="max">
        <route edges="top3D3 D3D2 D2D1 D1D0 D0C0 C0B0 B0bottom1" />
    </vehicle>
    <vehicle id="moto23" type="moto_motorcycle" depart="483.00" departLane="best" departSpeed="max">
        <route edges="C3B3 B3A3" />
    </vehicle>
    <person id="ped483" depart="483.00">
        <walk edges="B0bottom1 B1B0 B2B1" />
    </person>
    <person id="ped484" depart="484.00">
        <walk edges="left0A0 A1A0 B1A1 C1B1 D1C1 D1D2 D2right2" />
    </person>
    <vehicle id="car346" type="car" depart="484.40" departLane="best" departSpeed="max">
        <route edges="bottom3D0 D0D1 D1D2 D2D3 D3C3" />
    </vehicle>
    <person id="ped485" depart="485.00">
        <walk edges="B1B0 B2B1 B3B2 B3A3" />
    </person>
    <vehicle id="car347" type="car" depart="485.80" departLane="best" departSpeed="max">
        <route edges="right3D3 D3C3 C3B3 B3A3 A3left3" />
    </vehicle>
    <person id="ped486" depart="486.00">
        <walk edges="B1A1 B1C1 C0C1 C0D0 D0bottom3" />
    </person>
    <person id="ped487" depart="487.00">
        <walk edges="C2C1 C1C0" />
    </person>
    <vehicle id="car348" type="car" depart="487.20" departLane="best" departSpeed="max">
        <route edges="right3D3 D3C3 C3B3 B3top1" />
    </vehicle>
    <vehicle id="bike87" type="bike_bicycle" depart="487.20" departLane="best" departSpeed="max">
        <route edges="bottom1B0 B0B1 B1B2 B2B3 B3C3 C3D3" />
    </vehicle>
    <person id="ped488" depart="488.00">
        <walk edges="A3A2 A2B2" />
    </person>
    <vehicle id="car349" type="car" depart="488.60" departLane="best" departSpeed="max">
        <route edges="right3D3 D3D2 D2D1 D1D0 D0right0" />
    </vehicle>
    <person id="ped489" depart="489.00">
        <walk edges="left0A0 A0B0" />
    </person>
    <vehicle id="car350" type="car" depart="490.00" departLane="best" departSpeed="max">
        <route edges="D2C2 C2B2 B2A2 A2A1 A1B1" />
    </vehicle>
    <vehicle id="bus14" type="bus_bus" depart="490.00" departLane="best" departSpeed="max">
        <route edges="left1A1 A1B1 B1C1 C1D1 D1D2 D2D3 D3right3" />
    </vehicle>
    <person id="ped490" depart="490.00">
        <walk edges="A1A0 A1B1 B1C1 C1D1" />
    </person>
    <person id="ped491" depart="491.00">
        <walk edges="D1C1 C1C2 C2C3" />
    </person>
    <vehicle id="car351" type="car" depart="491.40" departLane="best" departSpeed="max">
        <route edges="top3D3 D3D2 D2D1 D1C1 C1B1 B1A1 A1left1" />
    </vehicle>
    <person id="ped492" depart="492.00">
        <walk edges="C3D3 D3D2 D2D1 D1D0 D0bottom3" />
    </person>
    <vehicle id="car352" type="car" depart="492.80" departLane="best" departSpeed="max">
        <route edges="right0D0 D0D1 D1D2 D2D3 D3top3" />
    </vehicle>
    <vehicle id="bike88" type="bike_bicycle" depart="492.80" departLane="best" departSpeed="max">
        <route edges="C1D1 D1D0 D0C0 C0B0 B0A0 A0left0" />
    </vehicle>
    <person id="ped493" depart="493.00">
        <walk edges="B3B2 C3B3" />
    </person>
    <person id="ped494" depart="494.00">
        <walk edges="A3left3 A3B3 B3C3 C2C3 C2D2" />
    </person>
    <vehicle id="car353" type="car" depart="494.20" departLane="best" departSpeed="max">
        <route edges="D3C3 C3C2 C2D2 D2D1 D1D0" />
    </vehicle>
    <person id="ped495" depart="495.00">
        <walk edges="C1C2 D2C2 D3D2" />
    </person>
    <vehicle id="car354" type="car" depart="495.60" departLane="best" departSpeed="max">
        <route edges="A0B0 B0C0 C0bottom2" />
    </vehicle>
    <person id="ped496" depart="496.00">
        <walk edges="C0D0 C0C1 C1C2 D2C2" />
    </person>
    <vehicle id="car355" type="car" depart="497.00" departLane="best" departSpeed="max">
        <route edges="bottom2C0 C0C1 C1C2 C2C3 C3top2" />
    </vehicle>
    <person id="ped497" depart="497.00">
        <walk edges="D1right1 C1D1 B1C1 A1B1 left1A1" />
    </person>
    <person id="ped498" depart="498.00">
        <walk edges="D3D2 D2D1 D1D0 C0D0 B0C0" />
    </person>
    <vehicle id="car356" type="car" depart="498.40" departLane="best" departSpeed="max">
        <route edges="left3A3 A3B3 B3B2 B2B1 B1C1 C1C2" />
    </vehicle>
    <vehicle id="bike89" type="bike_bicycle" depart="498.40" departLane="best" departSpeed="max">
        <route edges="B3A3 A3A2 A2B2 B2C2 C2D2 D2D3" />
    </vehicle>
    <person id="ped499" depart="499.00">
        <walk edges="C3D3 C3C2 C2B2" />
    </person>
    <vehicle id="car357" type="car" depart="499.80" departLane="best" departSpeed="max">
        <route edges="B1A1 A1A2 A2A3 A3B3" />
    </vehicle>
    <person id="ped500" depart="500.00">
        <walk edges="B3top1 B2B3 B1B2 C1B1" />
    </person>
    <person id="ped501" depart="501.00">
        <walk edges="D0right0 D1D0 D2D1 D2C2 C2B2 B3B2 A3B3" />
    </person>
    <vehicle id="car358" type="car" depart="501.20" departLane="best" departSpeed="max">
        <route edges="A1A2 A2B2 B2C2 C2D2 D2right2" />
    </vehicle>
    <person id="ped502" depart="502.00">
        <walk edges="A3top0 B3A3 B2B3" />
    </person>
    <vehicle id="car359" type="car" depart="502.60" departLane="best" departSpeed="max">
        <route edges="left0A0 A0A1 A1A2 A2A3 A3B3 B3C3 C3D3 D3D2" />
    </vehicle>
    <person id="ped503" depart="503.00">
        <walk edges="C3top2 D3C3 D2D3" />
    </person>
    <vehicle id="car360" type="car" depart="504.00" departLane="best" departSpeed="max">
        <route edges="C1C0 C0B0 B0A0 A0left0" />
    </vehicle>
    <vehicle id="truck24" type="truck_truck" depart="504.00" departLane="best" departSpeed="max">
        <route edges="B3B2 B2C2 C2C3 C3D3" />
    </vehicle>
    <vehicle id="moto24" type="moto_motorcycle" depart="504.00" departLane="best" departSpeed="max">
        <route edges="D1D2 D2D3 D3top3" />
    </vehicle>
    <vehicle id="bike90" type="bike_bicycle" depart="504.00" departLane="best" departSpeed="max">
        <route edges="A3A2 A2B2 B2B1 B1A1 A1A2" />
    </vehicle>
    <person id="ped504" depart="504.00">
        <walk edges="C2D2 C1C2 C0C1 C0bottom2" />
    </person>
    <person id="ped505" depart="505.00">
        <walk edges="B1C1 C1D1 D0D1 D0right0" />
    </person>
    <vehicle id="car361" type="car" depart="505.40" departLane="best" departSpeed="max">
        <route edges="D0C0 C0C1 C1C2 C2B2 B2A2" />
    </vehicle>
    <person id="ped506" depart="506.00">
        <walk edges="D1C1 C1C2 C2C3 C3B3" />
    </person>
    <vehicle id="car362" type="car" depart="506.80" departLane="best" departSpeed="max">
        <route edges="B2A2 A2A3 A3B3 B3C3 C3D3 D3right3" />
    </vehicle>
    <person id="ped507" depart="507.00">
        <walk edges="left1A1 A0A1 A0B0" />
    </person>
    <person id="ped508" depart="508.00">
        <walk edges="C3D3 C3B3 B3top1" />
    </person>
    <vehicle id="car363" type="car" depart="508.20" departLane="best" departSpeed="max">
        <route edges="D0C0 C0B0 B0B1 B1B2 B2B3 B3top1" />
    </vehicle>
    <person id="ped509" depart="509.00">
        <walk edges="top1B3 C3B3" />
    </person>
    <vehicle id="car364" type="car" depart="509.60" departLane="best" departSpeed="max">
        <route edges="B0C0 C0D0 D0D1 D1D2 D2right2" />
    </vehicle>
    <vehicle id="bike91" type="bike_bicycle" depart="509.60" departLane="best" departSpeed="max">
        <route edges="C1C0 C0B0 B0B1 B1A1 A1A0 A0B0" />
    </vehicle>
    <person id="ped510" depart="510.00">
        <walk edges="A1A0 A1B1 B1C1 C1D1 D1right1" />
    </person>
    <vehicle id="car365" type="car" depart="511.00" departLane="best" departSpeed="max">
        <route edges="left3A3 A3B3 B3C3 C3D3 D3D2 D2D1 D1D0 D0right0" />
    </vehicle>
    <person id="ped511" depart="511.00">
        <walk edges="B0A0 A0A1 A1A2 A2A3 A3top0" />
    </person>
    <person id="ped512" depart="512.00">
        <walk edges="C3B3 B2B3 B1B2 B0B1 A0B0 A0bottom0" />
    </person>
    <vehicle id="car366" type="car" depart="512.40" departLane="best" departSpeed="max">
        <route edges="top2C3 C3C2 C2B2 B2B1" />
    </vehicle>
    <person id="ped513" depart="513.00">
        <walk edges="top2C3 B3C3 A3B3 left3A3" />
    </person>
    <vehicle id="car367" type="car" depart="513.80" departLane="best" departSpeed="max">
        <route edges="right1D1 D1C1 C1B1 B1A1 A1left1" />
    </vehicle>
    <person id="ped514" depart="514.00">
        <walk edges="A2A3 B2A2 B2B3" />
    </person>
    <person id="ped515" depart="515.00">
        <walk edges="C1C2 C1B1 B1A1 A1left1" />
    </person>
    <vehicle id="car368" type="car" depart="515.20" departLane="best" departSpeed="max">
        <route edges="bottom2C0 C0C1 C1C2 C2B2 B2A2" />
    </vehicle>
    <vehicle id="bike92" type="bike_bicycle" depart="515.20" departLane="best" departSpeed="max">
        <route edges="right2D2 D2D1 D1C1" />
    </vehicle>
    <person id="ped516" depart="516.00">
        <walk edges="D3C3 D3D2 D2D1 D1C1" />
    </person>
    <vehicle id="car369" type="car" depart="516.60" departLane="best" departSpeed="max">
        <route edges="top2C3 C3C2 C2C1 C1C0 C0B0 B0A0 A0bottom0" />
    </vehicle>
    <person id="ped517" depart="517.00">
        <walk edges="B3A3 A2A3 A1A2 A0A1" />
    </person>
    <vehicle id="car370" type="car" depart="518.00" departLane="best" departSpeed="max">
        <route edges="D3D2 D2C2 C2B2 B2B3 B3A3" />
    </vehicle>
    <person id="ped518" depart="518.00">
        <walk edges="C3C2 B2C2 A2B2 left2A2" />
    </person>
    <person id="ped519" depart="519.00">
        <walk edges="C0bottom2 C1C0 C2C1 C2B2 B2A2 A2A3" />
    </person>
    <vehicle id="car371" type="car" depart="519.40" departLane="best" departSpeed="max">
        <route edges="top2C3 C3C2 C2D2 D2D1" />
    </vehicle>
    <person id="ped520" depart="520.00">
        <walk edges="right2D2 D2C2 C2B2 B3B2" />
    </person>
    <vehicle id="car372" type="car" depart="520.80" departLane="best" departSpeed="max">
        <route edges="B0C0 C0C1 C1C2 C2C3 C3top2" />
    </vehicle>
    <vehicle id="bike93" type="bike_bicycle" depart="520.80" departLane="best" departSpeed="max">
        <route edges="B0A0 A0A1 A1B1 B1C1 C1D1 D1right1" />
    </vehicle>
    <person id="ped521" depart="521.00">
        <walk edges="A1A0 A1B1 B1C1 C1D1" />
    </person>
    <person id="ped522" depart="522.00">
        <walk edges="A0bottom0 A0B0 B0C0 C0D0 D0right0" />
    </person>
    <vehicle id="car373" type="car" depart="522.20" departLane="best" departSpeed="max">
        <route edges="left0A0 A0B0 B0C0 C0D0 D0D1 D1D2 D2D3 D3top3" />
    </vehicle>
    <person id="ped523" depart="523.00">
        <walk edges="D1right1 D2D1 D3D2 D3C3" />
    </person>
    <vehicle id="car374" type="car" depart="523.60" departLane="best" departSpeed="max">
        <route edges="D2D3 D3C3 C3C2 C2C1 C1B1 B1B2" />
    </vehicle>
    <person id="ped524" depart="524.00">
        <walk edges="B0A0 A0A1 A1A2 A2A3 A3top0" />
    </person>
    <vehicle id="car375" type="car" depart="525.00" departLane="best" departSpeed="max">
        <route edges="C0B0 B0A0 A0A1 A1left1" />
    </vehicle>
    <vehicle id="bus15" type="bus_bus" depart="525.00" departLane="best" departSpeed="max">
        <route edges="left3A3 A3A2 A2A1 A1A0" />
    </vehicle>
    <vehicle id="truck25" type="truck_truck" depart="525.00" departLane="best" departSpeed="max">
        <route edges="C2D2 D2D1 D1D0 D0C0 C0B0 B0A0 A0A1" />
    </vehicle>
    <vehicle id="moto25" type="moto_motorcycle" depart="525.00" departLane="best" departSpeed="max">
        <route edges="left2A2 A2B2 B2B1 B1B0 B0C0 C0D0" />
    </vehicle>
    <person id="ped525" depart="525.00">
        <walk edges="D2D1 D3D2 D3C3 top2C3" />
    </person>
    <person id="ped526" depart="526.00">
        <walk edges="B0A0 B1B0 C1B1 C2C1" />
    </person>
    <vehicle id="car376" type="car" depart="526.40" departLane="best" departSpeed="max">
        <route edges="top0A3 A3B3 B3C3" />
    </vehicle>
    <vehicle id="bike94" type="bike_bicycle" depart="526.40" departLane="best" departSpeed="max">
        <route edges="top2C3 C3C2 C2C1 C1C0 C0D0 D0D1" />
    </vehicle>
    <person id="ped527" depart="527.00">
        <walk edges="A2A1 B2A2 C2B2 D2C2 D3D2" />
    </person>
    <vehicle id="car377" type="car" depart="527.80" departLane="best" departSpeed="max">
        <route edges="left3A3 A3B3 B3C3 C3D3" />
    </vehicle>
    <person id="ped528" depart="528.00">
        <walk edges="D0right0 D0D1 D1D2" />
    </person>
    <person id="ped529" depart="529.00">
        <walk edges="D3C3 C2C3 B2C2 A2B2 A2A1 A1left1" />
    </person>
    <vehicle id="car378" type="car" depart="529.20" departLane="best" departSpeed="max">
        <route edges="right2D2 D2C2 C2B2 B2A2 A2A3 A3left3" />
    </vehicle>
    <person id="ped530" depart="530.00">
        <walk edges="bottom3D0 D0D1 D1D2 D2D3 D3C3 C3B3 B3A3 A3top0" />
    </person>
    <vehicle id="car379" type="car" depart="530.60" departLane="best" departSpeed="max">
        <route edges="A3A2 A2A1 A1A0 A0B0 B0C0 C0D0 D0right0" />
    </vehicle>
    <person id="ped531" depart="531.00">
        <walk edges="A3A2 B2A2 C2B2" />
    </person>
    <vehicle id="car380" type="car" depart="532.00" departLane="best" departSpeed="max">
        <route edges="C0D0 D0D1 D1D2 D2C2 C2B2 B2A2 A2left2" />
    </vehicle>
    <vehicle id="bike95" type="bike_bicycle" depart="532.00" departLane="best" departSpeed="max">
        <route edges="bottom1B0 B0B1 B1A1 A1left1" />
    </vehicle>
    <person id="ped532" depart="532.00">
        <walk edges="A2left2 B2A2 B2B3" />
    </person>
    <person id="ped533" depart="533.00">
        <walk edges="left0A0 B0A0 C0B0 D0C0 D1D0" />
    </person>
    <vehicle id="car381" type="car" depart="533.40" departLane="best" departSpeed="max">
        <route edges="top0A3 A3A2 A2A1 A1A0 A0B0 B0C0" />
    </vehicle>
    <person id="ped534" depart="534.00">
        <walk edges="right0D0 D0D1 D1D2 D2C2 C2B2 B3B2" />
    </person>
    <vehicle id="car382" type="car" depart="534.80" departLane="best" departSpeed="max">
        <route edges="B2B1 B1C1 C1C2 C2D2 D2right2" />
    </vehicle>
    <person id="ped535" depart="535.00">
        <walk edges="C0D0 C1C0 C2C1 C3C2" />
    </person>
    <person id="ped536" depart="536.00">
        <walk edges="B2B1 B3B2 B3A3 A3left3" />
    </person>
    <vehicle id="car383" type="car" depart="536.20" departLane="best" departSpeed="max">
        <route edges="A0A1 A1A2 A2B2 B2C2 C2D2 D2D1" />
    </vehicle>
    <person id="ped537" depart="537.00">
        <walk edges="bottom1B0 B0B1 B1B2 B2B3 B3C3" />
    </person>
    <vehicle id="car384" type="car" depart="537.60" departLane="best" departSpeed="max">
        <route edges="B2B1 B1A1 A1left1" />
    </vehicle>
    <vehicle id="bike96" type="bike_bicycle" depart="537.60" departLane="best" departSpeed="max">
        <route edges="B1B2 B2B3 B3C3" />
    </vehicle>
    <person id="ped538" depart="538.00">
        <walk edges="right0D0 D0C0 C0C1" />
    </person>
    <vehicle id="car385" type="car" depart="539.00" departLane="best" departSpeed="max">
        <route edges="left3A3 A3A2 A2A1 A1A0 A0bottom0" />
    </vehicle>
    <person id="ped539" depart="539.00">
        <walk edges="A3B3 B3C3 C3D3 D2D3 D1D2 right1D1" />
    </person>
    <person id="ped540" depart="540.00">
        <walk edges="A1A2 A2B2" />
    </person>
    <vehicle id="car386" type="car" depart="540.40" departLane="best" departSpeed="max">
        <route edges="A0B0 B0C0 C0C1 C1D1 D1D0" />
    </vehicle>
    <person id="ped541" depart="541.00">
        <walk edges="D3top3 D2D3 D1D2 D0D1 C0D0 B0C0 A0B0 bottom0A0" />
    </person>
    <vehicle id="car387" type="car" depart="541.80" departLane="best" departSpeed="max">
        <route edges="B3B2 B2B1 B1B0 B0A0 A0bottom0" />
    </vehicle>
    <person id="ped542" depart="542.00">
        <walk edges="B0B1 B1B2 B2B3 C3B3 top2C3" />
    </person>
    <person id="ped543" depart="543.00">
        <walk edges="bottom1B0 B0B1 B1A1 A1left1" />
    </person>
    <vehicle id="car388" type="car" depart="543.20" departLane="best" departSpeed="max">
        <route edges="right1D1 D1C1 C1C0 C0bottom2" />
    </vehicle>
    <vehicle id="bike97" type="bike_bicycle" depart="543.20" departLane="best" departSpeed="max">
        <route edges="B0C0 C0C1 C1D1 D1D0" />
    </vehicle>
    <person id="ped544" depart="544.00">
        <walk edges="bottom1B0 B0B1 B1B2 B2B3 C3B3 D3C3 top3D3" />
    </person>
    <vehicle id="car389" type="car" depart="544.60" departLane="best" departSpeed="max">
        <route edges="right1D1 D1C1 C1B1 B1B2 B2B3 B3top1" />
    </vehicle>
    <person id="ped545" depart="545.00">
        <walk edges="D2right2 D1D2 D0D1 C0D0 B0C0 A0B0" />
    </person>
    <vehicle id="car390" type="car" depart="546.00" departLane="best" departSpeed="max">
        <route edges="right2D2 D2D1 D1D0 D0C0 C0C1" />
    </vehicle>
    <vehicle id="truck26" type="truck_truck" depart="546.00" departLane="best" departSpeed="max">
        <route edges="C3B3 B3B2 B2C2 C2D2 D2D1 D1D0 D0C0" />
    </vehicle>
    <vehicle id="moto26" type="moto_motorcycle" depart="546.00" departLane="best" departSpeed="max">
        <route edges="B2B3 B3A3 A3A2 A2A1 A1A0 A0bottom0" />
    </vehicle>
    <person id="ped546" depart="546.00">
        <walk edges="A3B3 B3C3 C2C3 C1C2 C1D1 D1D0" />
    </person>
    <person id="ped547" depart="547.00">
        <walk edges="B0B1 B0A0 A1A0" />
    </person>
    <vehicle id="car391" type="car" depart="547.40" departLane="best" departSpeed="max">
        <route edges="top2C3 C3C2 C2C1 C1C0 C0B0 B0A0 A0bottom0" />
    </vehicle>
    <person id="ped548" depart="548.00">
        <walk edges="A3A2 A1A2 A0A1 bottom0A0" />
    </person>
    <vehicle id="car392" type="car" depart="548.80" departLane="best" departSpeed="max">
        <route edges="bottom3D0 D0C0 C0B0 B0B1 B1B2 B2B3 B3C3" />
    </vehicle>
    <vehicle id="bike98" type="bike_bicycle" depart="548.80" departLane="best" departSpeed="max">
        <route edges="C0B0 B0B1 B1B2 B2C2 C2C1" />
    </vehicle>
    <person id="ped549" depart="549.00">
        <walk edges="A0bottom0 A1A0 A2A1 A3A2 B3A3 C3B3 D3C3 top3D3" />
    </person>
    <person id="ped550" depart="550.00">
        <walk edges="B0bottom1 C0B0 D0C0 D0D1 D1right1" />
    </person>
    <vehicle id="car393" type="car" depart="550.20" departLane="best" departSpeed="max">
        <route edges="top3D3 D3D2 D2D1 D1D0 D0C0 C0B0 B0A0 A0left0" />
    </vehicle>
    <person id="ped551" depart="551.00">
        <walk edges="C0D0 D0bottom3" />
    </person>
    <vehicle id="car394" type="car" depart="551.60" departLane="best" departSpeed="max">
        <route edges="top1B3 B3B2 B2B1 B1B0 B0A0 A0left0" />
    </vehicle>
    <person id="ped552" depart="552.00">
        <walk edges="A1A2 B2A2 C2B2 D2C2 right2D2" />
    </person>
    <vehicle id="car395" type="car" depart="553.00" departLane="best" departSpeed="max">
        <route edges="left2A2 A2B2 B2C2 C2C1 C1C0 C0bottom2" />
    </vehicle>
    <person id="ped553" depart="553.00">
        <walk edges="B0bottom1 B1B0" />
    </person>
    <person id="ped554" depart="554.00">
        <walk edges="top0A3 A3A2 A2A1 A1A0 A0left0" />
    </person>
    <vehicle id="car396" type="car" depart="554.40" departLane="best" departSpeed="max">
        <route edges="D1D0 D0C0 C0C1 C1D1 D1D2 D2D3 D3top3" />
    </vehicle>
    <vehicle id="bike99" type="bike_bicycle" depart="554.40" departLane="best" departSpeed="max">
        <route edges="C0C1 C1C2 C2C3 C3D3 D3right3" />
    </vehicle>
    <person id="ped555" depart="555.00">
        <walk edges="right0D0 D0D1 D1D2 D2C2 C2B2 B2A2 A2A3 A3left3" />
    </person>
    <vehicle id="car397" type="car" depart="555.80" departLane="best" departSpeed="max">
        <route edges="bottom3D0 D0C0 C0B0 B0B1 B1B2 B2B3 B3C3" />
    </vehicle>
    <person id="ped556" depart="556.00">
        <walk edges="A1A0 A1A2 B2A2" />
    </person>
    <person id="ped557" depart="557.00">
        <walk edges="C0D0 D1D0 right1D1" />
    </person>
    <vehicle id="car398" type="car" depart="557.20" departLane="best" departSpeed="max">
        <route edges="left3A3 A3B3 B3C3 C3D3 D3D2 D2D1 D1D0 D0right0" />
    </vehicle>
    <person id="ped558" depart="558.00">
        <walk edges="left2A2 A2A1 A1A0 A0left0" />
    </person>
    <vehicle id="car399" type="car" depart="558.60" departLane="best" departSpeed="max">
        <route edges="right0D0 D0C0 C0B0 B0A0 A0A1 A1A2 A2left2" />
    </vehicle>
    <person id="ped559" depart="559.00">
        <walk edges="D2right2 D1D2 D0D1 D0right0" />
    </person>
    <vehicle id="car400" type="car" depart="560.00" departLane="best" departSpeed="max">
        <route edges="bottom1B0 B0B1 B1A1 A1A2 A2A3 A3B3" />
    </vehicle>
    <vehicle id="bus16" type="bus_bus" depart="560.00" departLane="best" departSpeed="max">
        <route edges="left2A2 A2B2 B2C2 C2D2 D2D1 D1C1" />
    </vehicle>
    <vehicle id="bike100" type="bike_bicycle" depart="560.00" departLane="best" departSpeed="max">
        <route edges="B2C2 C2C1 C1D1 D1right1" />
    </vehicle>
    <person id="ped560" depart="560.00">
        <walk edges="B1A1 B2B1 B3B2 C3B3 D3C3 right3D3" />
    </person>
    <person id="ped561" depart="561.00">
        <walk edges="C2C1 C2C3 D3C3 D3top3" />
    </person>
    <vehicle id="car401" type="car" depart="561.40" departLane="best" departSpeed="max">
        <route edges="bottom1B0 B0B1 B1B2 B2B3 B3C3 C3top2" />
    </vehicle>
    <person id="ped562" depart="562.00">
        <walk edges="A3B3 B3C3 C3D3 D2D3 D1D2 D0D1" />
    </person>
    <vehicle id="car402" type="car" depart="562.80" departLane="best" departSpeed="max">
        <route edges="D3D2 D2D1 D1C1 C1B1 B1A1 A1left1" />
    </vehicle>
    <person id="ped563" depart="563.00">
        <walk edges="C2C3 D3C3 D3top3" />
    </person>
    <person id="ped564" depart="564.00">
        <walk edges="B0C0 B1B0 B1A1" />
    </person>
    <vehicle id="car403" type="car" depart="564.20" departLane="best" departSpeed="max">
        <route edges="top2C3 C3C2 C2C1 C1C0 C0B0 B0A0 A0left0" />
    </vehicle>
    <person id="ped565" depart="565.00">
        <walk edges="C1C2 C2C3 D3C3" />
    </person>
    <vehicle id="car404" type="car" depart="565.60" departLane="best" departSpeed="max">
        <route edges="right3D3 D3C3 C3B3 B3A3 A3A2 A2A1 A1A0 A0left0" />
    </vehicle>
    <vehicle id="bike101" type="bike_bicycle" depart="565.60" departLane="best" departSpeed="max">
        <route edges="left3A3 A3B3 B3C3 C3C2 C2B2" />
    </vehicle>
    <person id="ped566" depart="566.00">
        <walk edges="A1A0 B1A1 B1B2 B2C2" />
    </person>
    <vehicle id="car405" type="car" depart="567.00" departLane="best" departSpeed="max">
        <route edges="B0C0 C0D0 D0bottom3" />
    </vehicle>
    <vehicle id="truck27" type="truck_truck" depart="567.00" departLane="best" departSpeed="max">
        <route edges="right3D3 D3D2 D2D1 D1right1" />
    </vehicle>
    <vehicle id="moto27" type="moto_motorcycle" depart="567.00" departLane="best" departSpeed="max">
        <route edges="top3D3 D3D2 D2C2" />
    </vehicle>
    <person id="ped567" depart="567.00">
        <walk edges="C0B0 B1B0 A1B1" />
    </person>
    <person id="ped568" depart="568.00">
        <walk edges="B2C2 B2B1 B1A1" />
    </person>
    <vehicle id="car406" type="car" depart="568.40" departLane="best" departSpeed="max">
        <route edges="right3D3 D3C3 C3C2 C2C1 C1C0 C0bottom2" />
    </vehicle>
    <person id="ped569" depart="569.00">
        <walk edges="D1right1 D0D1" />
    </person>
    <vehicle id="car407" type="car" depart="569.80" departLane="best" departSpeed="max">
        <route edges="left1A1 A1B1 B1C1 C1C0 C0bottom2" />
    </vehicle>
    <person id="ped570" depart="570.00">
        <walk edges="C3top2 B3C3 A3B3 left3A3" />
    </person>
    <person id="ped571" depart="571.00">
        <walk edges="B3C3 B2B3" />
    </person>
    <vehicle id="car408" type="car" depart="571.20" departLane="best" departSpeed="max">
        <route edges="D1D2 D2C2 C2B2 B2A2 A2A1 A1left1" />
    </vehicle>
    <vehicle id="bike102" type="bike_bicycle" depart="571.20" departLane="best" departSpeed="max">
        <route edges="A1B1 B1C1 C1C2 C2D2 D2right2" />
    </vehicle>
    <person id="ped572" depart="572.00">
        <walk edges="C3C2 C3B3 B3top1" />
    </person>
    <vehicle id="car409" type="car" depart="572.60" departLane="best" departSpeed="max">
        <route edges="D2D3 D3C3 C3top2" />
    </vehicle>
    <person id="ped573" depart="573.00">
        <walk edges="A0bottom0 A1A0 A2A1 A3A2 top0A3" />
    </person>
    <vehicle id="car410" type="car" depart="574.00" departLane="best" departSpeed="max">
        <route edges="right0D0 D0D1 D1D2 D2D3 D3top3" />
    </vehicle>
    <person id="ped574" depart="574.00">
        <walk edges="A0left0 A1A0 A2A1 A3A2 B3A3 C3B3 D3C3 top3D3" />
    </person>
    <person id="ped575" depart="575.00">
        <walk edges="A1A2 A1B1 B1B0" />
    </person>
    <vehicle id="car411" type="car" depart="575.40" departLane="best" departSpeed="max">
        <route edges="left1A1 A1B1 B1B0 B0bottom1" />
    </vehicle>
    <person id="ped576" depart="576.00">
        <walk edges="top0A3 B3A3 B2B3 B1B2 B0B1 B0C0 C0bottom2" />
    </person>
    <vehicle id="car412" type="car" depart="576.80" departLane="best" departSpeed="max">
        <route edges="D3D2 D2D1 D1D0 D0right0" />
    </vehicle>
    <vehicle id="bike103" type="bike_bicycle" depart="576.80" departLane="best" departSpeed="max">
        <route edges="B0A0 A0A1 A1A2" />
    </vehicle>
    <person id="ped577" depart="577.00">
        <walk edges="top0A3 B3A3 C3B3 D3C3 D2D3 D1D2 D0D1" />
    </person>
    <person id="ped578" depart="578.00">
        <walk edges="D2C2 D3D2 C3D3" />
    </person>
    <vehicle id="car413" type="car" depart="578.20" departLane="best" departSpeed="max">
        <route edges="left1A1 A1B1 B1C1 C1D1 D1right1" />
    </vehicle>
    <person id="ped579" depart="579.00">
        <walk edges="B1B2 B2B3 B3A3 top0A3" />
    </person>
    <vehicle id="car414" type="car" depart="579.60" departLane="best" departSpeed="max">
        <route edges="top0A3 A3B3 B3C3 C3D3 D3top3" />
    </vehicle>
    <person id="ped580" depart="580.00">
        <walk edges="A0left0 B0A0 B1B0" />
    </person>
    <vehicle id="car415" type="car" depart="581.00" departLane="best" departSpeed="max">
        <route edges="left2A2 A2A1 A1A0 A0bottom0" />
    </vehicle>
    <person id="ped581" depart="581.00">
        <walk edges="bottom1B0 B0B1 B1B2 B3B2" />
    </person>
    <person id="ped582" depart="582.00">
        <walk edges="right0D0 D0D1 D1D2 D2D3 right3D3" />
    </person>
    <vehicle id="car416" type="car" depart="582.40" departLane="best" departSpeed="max">
        <route edges="top2C3 C3C2 C2C1 C1D1 D1right1" />
    </vehicle>
    <vehicle id="bike104" type="bike_bicycle" depart="582.40" departLane="best" departSpeed="max">
        <route edges="A1A0 A0B0 B0C0 C0D0 D0D1 D1right1" />
    </vehicle>
    <person id="ped583" depart="583.00">
        <walk edges="D2right2 C2D2 B2C2 A2B2 A2A1 A1left1" />
    </person>
    <vehicle id="car417" type="car" depart="583.80" departLane="best" departSpeed="max">
        <route edges="C2D2 D2D1 D1C1 C1C2 C2B2 B2A2 A2left2" />
    </vehicle>
    <person id="ped584" depart="584.00">
        <walk edges="C1C2 C2B2" />
    </person>
    <person id="ped585" depart="585.00">
        <walk edges="D1D0 D0C0" />
    </person>
    <vehicle id="car418" type="car" depart="585.20" departLane="best" departSpeed="max">
        <route edges="right0D0 D0C0 C0B0 B0A0 A0A1 A1A2 A2A3 A3top0" />
    </vehicle>
    <person id="ped586" depart="586.00">
        <walk edges="A3B3 B2B3 B1B2 B1C1" />
    </person>
    <vehicle id="car419" type="car" depart="586.60" departLane="best" departSpeed="max">
        <route edges="D2C2 C2B2 B2B1 B1B0 B0A0 A0A1" />
    </vehicle>
    <person id="ped587" depart="587.00">
        <walk edges="C0bottom2 C0C1 C1C2 C2C3 C3D3" />
    </person>
    <vehicle id="car420" type="car" depart="588.00" departLane="best" departSpeed="max">
        <route edges="top0A3 A3B3 B3C3 C3C2 C2C1 C1B1" />
    </vehicle>
    <vehicle id="truck28" type="truck_truck" depart="588.00" departLane="best" departSpeed="max">
        <route edges="C2C3 C3B3 B3A3 A3A2 A2A1 A1A0 A0left0" />
    </vehicle>
    <vehicle id="moto28" type="moto_motorcycle" depart="588.00" departLane="best" departSpeed="max">
        <route edges="B0C0 C0C1 C1C2 C2C3" />
    </vehicle>
    <vehicle id="bike105" type="bike_bicycle" depart="588.00" departLane="best" departSpeed="max">
        <route edges="right3D3 D3C3 C3C2 C2C1 C1B1 B1B2" />
    </vehicle>
    <person id="ped588" depart="588.00">
        <walk edges="B1B0 C1B1 D1C1 D2D1" />
    </person>
    <person id="ped589" depart="589.00">
        <walk edges="top0A3 B3A3 C3B3 D3C3" />
    </person>
    <vehicle id="car421" type="car" depart="589.40" departLane="best" departSpeed="max">
        <route edges="left2A2 A2A1 A1A0 A0bottom0" />
    </vehicle>
    <person id="ped590" depart="590.00">
        <walk edges="A3A2 A3B3 B3C3 C3D3 D3D2" />
    </person>
    <vehicle id="car422" type="car" depart="590.80" departLane="best" departSpeed="max">
        <route edges="right1D1 D1C1 C1B1 B1A1 A1A2 A2left2" />
    </vehicle>
    <person id="ped591" depart="591.00">
        <walk edges="B2A2 B1B2 B0B1 bottom1B0" />
    </person>
    <person id="ped592" depart="592.00">
        <walk edges="C1D1 C1B1 B1A1 A2A1 left2A2" />
    </person>
    <vehicle id="car423" type="car" depart="592.20" departLane="best" departSpeed="max">
        <route edges="D3D2 D2D1 D1D0 D0bottom3" />
    </vehicle>
    <person id="ped593" depart="593.00">
        <walk edges="right2D2 D1D2 D1right1" />
    </person>
    <vehicle id="car424" type="car" depart="593.60" departLane="best" departSpeed="max">
        <route edges="right2D2 D2C2 C2C1 C1B1" />
    </vehicle>
    <vehicle id="bike106" type="bike_bicycle" depart="593.60" departLane="best" departSpeed="max">
        <route edges="B3B2 B2C2 C2C3 C3D3" />
    </vehicle>
    <person id="ped594" depart="594.00">
        <walk edges="D3top3 D2D3 D1D2 D0D1 C0D0 bottom2C0" />
    </person>
    <vehicle id="car425" type="car" depart="595.00" departLane="best" departSpeed="max">
        <route edges="B2C2 C2D2" />
    </vehicle>
    <vehicle id="bus17" type="bus_bus" depart="595.00" departLane="best" departSpeed="max">
        <route edges="top1B3 B3B2 B2B1 B1B0 B0C0" />
    </vehicle>
    <person id="ped595" depart="595.00">
        <walk edges="B0B1 B0A0 A0left0" />
    </person>
    <person id="ped596" depart="596.00">
        <walk edges="B1B0 B1C1 C0C1" />
    </person>
    <vehicle id="car426" type="car" depart="596.40" departLane="best" departSpeed="max">
        <route edges="bottom1B0 B0B1 B1B2 B2B3 B3A3 A3left3" />
    </vehicle>
    <person id="ped597" depart="597.00">
        <walk edges="A2A3 B2A2 C2B2 C2C3" />
    </person>
    <vehicle id="car427" type="car" depart="597.80" departLane="best" departSpeed="max">
        <route edges="right1D1 D1C1 C1C0 C0B0 B0A0 A0A1 A1B1" />
    </vehicle>
    <person id="ped598" depart="598.00">
        <walk edges="A3left3 B3A3 C3B3 D3C3 D2D3" />
    </person>
    <person id="ped599" depart="599.00">
        <walk edges="D3C3 D3D2 D2D1 D1D0 D0C0" />
    </person>
    <vehicle id="car428" type="car" depart="599.20" departLane="best" departSpeed="max">
        <route edges="bottom1B0 B0B1 B1B2 B2B3 B3A3 A3top0" />
    </vehicle>
    <vehicle id="bike107" type="bike_bicycle" depart="599.20" departLane="best" departSpeed="max">
        <route edges="D3C3 C3B3 B3B2 B2B1 B1B0 B0C0" />
    </vehicle>
    <person id="ped600" depart="600.00">
        <walk edges="B3top1 B3B2 B2B1 B1B0" />
    </person>
    <vehicle id="car429" type="car" depart="600.60" departLane="best" departSpeed="max">
        <route edges="left3A3 A3A2 A2A1 A1A0 A0bottom0" />
    </vehicle>
    <person id="ped601" depart="601.00">
        <walk edges="right3D3 D2D3 D1D2 D1right1" />
    </person>
    <vehicle id="car430" type="car" depart="602.00" departLane="best" departSpeed="max">
        <route edges="bottom0A0 A0A1 A1B1 B1C1 C1C2 C2B2" />
    </vehicle>
    <person id="ped602" depart="602.00">
        <walk edges="left2A2 A2B2 B2C2 C2D2 D1D2 D1right1" />
    </person>
    <person id="ped603" depart="603.00">
        <walk edges="C2C3 C2D2 D2D1" />
    </person>
    <vehicle id="car431" type="car" depart="603.40" departLane="best" departSpeed="max">
        <route edges="A0A1 A1A2 A2A3 A3top0" />
    </vehicle>
    <person id="ped604" depart="604.00">
        <walk edges="A3left3 A3A2 A2A1 A1A0 left0A0" />
    </person>
    <vehicle id="car432" type="car" depart="604.80" departLane="best" departSpeed="max">
        <route edges="C1B1 B1A1 A1left1" />
    </vehicle>
    <vehicle id="bike108" type="bike_bicycle" depart="604.80" departLane="best" departSpeed="max">
        <route edges="B2A2 A2A1 A1A0 A0B0" />
    </vehicle>
    <person id="ped605" depart="605.00">
        <walk edges="D0bottom3 D1D0 D2D1 D3D2 D3C3 C3top2" />
    </person>
    <person id="ped606" depart="606.00">
        <walk edges="left1A1 A1B1 B1C1" />
    </person>
    <vehicle id="car433" type="car" depart="606.20" departLane="best" departSpeed="max">
        <route edges="A0A1 A1B1 B1C1 C1C0 C0D0 D0right0" />
    </vehicle>
    <person id="ped607" depart="607.00">
        <walk edges="C0B0 C1C0 C2C1 C2C3 C3D3" />
    </person>
    <vehicle id="car434" type="car" depart="607.60" departLane="best" departSpeed="max">
        <route edges="B3B2 B2B1 B1A1" />
    </vehicle>
    <person id="ped608" depart="608.00">
        <walk edges="B2B3 B1B2" />
    </person>
    <vehicle id="car435" type="car" depart="609.00" departLane="best" departSpeed="max">
        <route edges="right0D0 D0C0 C0B0" />
    </vehicle>
    <vehicle id="truck29" type="truck_truck" depart="609.00" departLane="best" departSpeed="max">
        <route edges="bottom3D0 D0D1 D1D2 D2D3" />
    </vehicle>
    <vehicle id="moto29" type="moto_motorcycle" depart="609.00" departLane="best" departSpeed="max">
        <route edges="A3A2 A2A1 A1left1" />
    </vehicle>
    <person id="ped609" depart="609.00">
        <walk edges="C0B0 C1C0 C2C1 C3C2 D3C3 D3top3" />
    </person>
    <person id="ped610" depart="610.00">
        <walk edges="bottom2C0 C0C1 C1B1 B2B1 A2B2" />
    </person>
    <vehicle id="car436" type="car" depart="610.40" departLane="best" departSpeed="max">
        <route edges="right3D3 D3D2 D2D1 D1right1" />
    </vehicle>
    <vehicle id="bike109" type="bike_bicycle" depart="610.40" departLane="best" departSpeed="max">
        <route edges="D3C3 C3B3 B3B2 B2A2" />
    </vehicle>
    <person id="ped611" depart="611.00">
        <walk edges="B3A3 C3B3 D3C3 top3D3" />
    </person>
    <vehicle id="car437" type="car" depart="611.80" departLane="best" departSpeed="max">
        <route edges="A3B3 B3C3 C3C2 C2D2 D2D3" />
    </vehicle>
    <person id="ped612" depart="612.00">
        <walk edges="C1C0 C1C2 C2D2" />
    </person>
    <person id="ped613" depart="613.00">
        <walk edges="left3A3 A3A2 A2A1 A1left1" />
    </person>
    <vehicle id="car438" type="car" depart="613.20" departLane="best" departSpeed="max">
        <route edges="A2A1 A1A0 A0bottom0" />
    </vehicle>
    <person id="ped614" depart="614.00">
        <walk edges="A1A2 B1A1 C1B1 C0C1" />
    </person>
    <vehicle id="car439" type="car" depart="614.60" departLane="best" departSpeed="max">
        <route edges="top1B3 B3B2 B2C2 C2D2 D2D3" />
    </vehicle>
    <person id="ped615" depart="615.00">
        <walk edges="D3right3 C3D3 C3C2 C2B2" />
    </person>
    <vehicle id="car440" type="car" depart="616.00" departLane="best" departSpeed="max">
        <route edges="left1A1 A1B1 B1C1 C1C0" />
    </vehicle>
    <vehicle id="bike110" type="bike_bicycle" depart="616.00" departLane="best" departSpeed="max">
        <route edges="C2D2 D2D1 D1D0 D0C0 C0B0 B0A0" />
    </vehicle>
    <person id="ped616" depart="616.00">
        <walk edges="A3A2 B2A2 C2B2 C1C2 C1D1 D1D0" />
    </person>
    <person id="ped617" depart="617.00">
        <walk edges="bottom1B0 B0B1 C1B1" />
    </person>
    <vehicle id="car441" type="car" depart="617.40" departLane="best" departSpeed="max">
        <route edges="right0D0 D0C0 C0C1 C1C2 C2B2 B2B1" />
    </vehicle>
    <person id="ped618" depart="618.00">
        <walk edges="B0B1 B1B2 B3B2" />
    </person>
    <vehicle id="car442" type="car" depart="618.80" departLane="best" departSpeed="max">
        <route edges="B1B0 B0A0 A0bottom0" />
    </vehicle>
    <person id="ped619" depart="619.00">
        <walk edges="B3C3 B3A3 A3top0" />
    </person>
    <person id="ped620" depart="620.00">
        <walk edges="D2C2 D2D1 D1D0 D0bottom3" />
    </person>
    <vehicle id="car443" type="car" depart="620.20" departLane="best" departSpeed="max">
        <route edges="left2A2 A2B2 B2C2 C2D2 D2D1 D1right1" />
    </vehicle>
    <person id="ped621" depart="621.00">
        <walk edges="C1D1 B1C1 A1B1 A1A0" />
    </person>
    <vehicle id="car444" type="car" depart="621.60" departLane="best" departSpeed="max">
        <route edges="top1B3 B3B2 B2B1 B1B0 B0A0 A0left0" />
    </vehicle>
    <vehicle id="bike111" type="bike_bicycle" depart="621.60" departLane="best" departSpeed="max">
        <route edges="C0B0 B0B1 B1B2 B2C2 C2C3 C3B3" />
    </vehicle>
    <person id="ped622" depart="622.00">
        <walk edges="B2B1 B3B2 B3A3 A3top0" />
    </person>
    <vehicle id="car445" type="car" depart="623.00" departLane="best" departSpeed="max">
        <route edges="left1A1 A1B1 B1C1 C1C0 C0bottom2" />
    </vehicle>
    <person id="ped623" depart="623.00">
        <walk edges="A0B0 B1B0 B2B1 B3B2 C3B3" />
    </person>
    <person id="ped624" depart="624.00">
        <walk edges="A2A1 A2A3 A3top0" />
    </person>
    <vehicle id="car446" type="car" depart="624.40" departLane="best" departSpeed="max">
        <route edges="bottom0A0 A0A1 A1A2 A2A3 A3top0" />
    </vehicle>
    <person id="ped625" depart="625.00">
        <walk edges="B1A1 C1B1" />
    </person>
    <vehicle id="car447" type="car" depart="625.80" departLane="best" departSpeed="max">
        <route edges="D2C2 C2B2 B2B1 B1B0 B0C0" />
    </vehicle>
    <person id="ped626" depart="626.00">
        <walk edges="bottom0A0 A0A1 A1A2 B2A2 C2B2 C2C3 C3D3 D3right3" />
    </person>
    <person id="ped627" depart="627.00">
        <walk edges="left0A0 A1A0 A2A1 A3A2 B3A3 B3top1" />
    </person>
    <vehicle id="car448" type="car" depart="627.20" departLane="best" departSpeed="max">
        <route edges="B3A3 A3A2 A2A1 A1A0 A0B0 B0C0 C0C1" />
    </vehicle>
    <vehicle id="bike112" type="bike_bicycle" depart="627.20" departLane="best" departSpeed="max">
        <route edges="C2C1 C1D1 D1D0" />
    </vehicle>
    <person id="ped628" depart="628.00">
        <walk edges="top1B3 B3B2 B2B1 B1B0 A0B0 A0bottom0" />
    </person>
    <vehicle id="car449" type="car" depart="628.60" departLane="best" departSpeed="max">
        <route edges="top1B3 B3B2 B2B1 B1B0 B0bottom1" />
    </vehicle>
    <person id="ped629" depart="629.00">
        <walk edges="A3A2 B3A3" />
    </person>
    <vehicle id="car450" type="car" depart="630.00" departLane="best" departSpeed="max">
        <route edges="right3D3 D3C3 C3B3 B3A3 A3left3" />
    </vehicle>
    <vehicle id="bus18" type="bus_bus" depart="630.00" departLane="best" departSpeed="max">
        <route edges="right2D2 D2C2 C2B2 B2A2 A2A1 A1A0 A0bottom0" />
    </vehicle>
    <vehicle id="truck30" type="truck_truck" depart="630.00" departLane="best" departSpeed="max">
        <route edges="left1A1 A1B1 B1C1 C1C0 C0bottom2" />
    </vehicle>
    <vehicle id="moto30" type="moto_motorcycle" depart="630.00" departLane="best" departSpeed="max">
        <route edges="bottom0A0 A0A1 A1A2 A2B2 B2C2 C2C1" />
    </vehicle>
    <person id="ped630" depart="630.00">
        <walk edges="right1D1 D1D2 D2D3 D3right3" />
    </person>
    <person id="ped631" depart="631.00">
        <walk edges="C2C3 C3B3 B3A3" />
    </person>
    <vehicle id="car451" type="car" depart="631.40" departLane="best" departSpeed="max">
        <route edges="left1A1 A1B1 B1C1 C1D1 D1D0 D0right0" />
    </vehicle>
    <person id="ped632" depart="632.00">
        <walk edges="A2left2 A2A1 A1A0 A0left0" />
    </person>
    <vehicle id="car452" type="car" depart="632.80" departLane="best" departSpeed="max">
        <route edges="left3A3 A3A2 A2B2" />
    </vehicle>
    <vehicle id="bike113" type="bike_bicycle" depart="632.80" departLane="best" departSpeed="max">
        <route edges="B2B3 B3C3 C3C2 C2C1 C1D1" />
    </vehicle>
    <person id="ped633" depart="633.00">
        <walk edges="D0right0 C0D0 B0C0 A0B0 A0bottom0" />
    </person>
    <person id="ped634" depart="634.00">
        <walk edges="A2B2 A3A2 A3left3" />
    </person>
    <vehicle id="car453" type="car" depart="634.20" departLane="best" departSpeed="max">
        <route edges="right2D2 D2C2 C2B2 B2B3 B3top1" />
    </vehicle>
    <person id="ped635" depart="635.00">
        <walk edges="A1A0 A1B1 B1C1 C1D1 D1right1" />
    </person>
    <vehicle id="car454" type="car" depart="635.60" departLane="best" departSpeed="max">
        <route edges="bottom1B0 B0B1 B1B2 B2B3 B3C3 C3D3 D3right3" />
    </vehicle>
    <person id="ped636" depart="636.00">
        <walk edges="right0D0 D0D1 D1C1 C1B1 B1A1 A2A1 left2A2" />
    </person>
    <vehicle id="car455" type="car" depart="637.00" departLane="best" departSpeed="max">
        <route edges="left0A0 A0A1 A1A2 A2A3 A3B3 B3C3 C3C2" />
    </vehicle>
    <person id="ped637" depart="637.00">
        <walk edges="C2B2 A2B2" />
    </person>
    <person id="ped638" depart="638.00">
        <walk edges="A0bottom0 A0A1 B1A1 B1B2 B2C2" />
    </person>
    <vehicle id="car456" type="car" depart="638.40" departLane="best" departSpeed="max">
        <route edges="left2A2 A2B2 B2C2 C2D2 D2D3" />
    </vehicle>
    <vehicle id="bike114" type="bike_bicycle" depart="638.40" departLane="best" departSpeed="max">
        <route edges="B2B1 B1C1 C1C2 C2D2 D2D1" />
    </vehicle>
    <person id="ped639" depart="639.00">
        <walk edges="B1A1 B1C1 C0C1" />
    </person>
    <vehicle id="car457" type="car" depart="639.80" departLane="best" departSpeed="max">
        <route edges="D0C0 C0B0 B0A0 A0A1 A1A2 A2A3 A3top0" />
    </vehicle>
    <person id="ped640" depart="640.00">
        <walk edges="bottom0A0 A0A1 B1A1 C1B1 D1C1 D1D2 D2right2" />
    </person>
    <person id="ped641" depart="641.00">
        <walk edges="A2left2 A3A2 B3A3 C3B3 D3C3 D3top3" />
    </person>
    <vehicle id="car458" type="car" depart="641.20" departLane="best" departSpeed="max">
        <route edges="A2B2 B2C2 C2C1 C1C0 C0B0" />
    </vehicle>
    <person id="ped642" depart="642.00">
        <walk edges="C0bottom2 C1C0 C2C1 C3C2 D3C3 top3D3" />
    </person>
    <vehicle id="car459" type="car" depart="642.60" departLane="best" departSpeed="max">
        <route edges="D0D1 D1D2 D2D3 D3C3 C3B3 B3B2" />
    </vehicle>
    <person id="ped643" depart="643.00">
        <walk edges="A3A2 A2A1 left1A1" />
    </person>
    <vehicle id="car460" type="car" depart="644.00" departLane="best" departSpeed="max">
        <route edges="A2B2 B2C2 C2D2 D2D1 D1right1" />
    </vehicle>
    <vehicle id="bike115" type="bike_bicycle" depart="644.00" departLane="best" departSpeed="max">
        <route edges="C0B0 B0A0 A0bottom0" />
    </vehicle>
    <person id="ped644" depart="644.00">
        <walk edges="C0D0 C1C0 C1B1 B2B1 A2B2" />
    </person>
    <person id="ped645" depart="645.00">
        <walk edges="A3left3 left3A3" />
    </person>
    <vehicle id="car461" type="car" depart="645.40" departLane="best" departSpeed="max">
        <route edges="A3B3 B3C3 C3C2 C2D2 D2D3" />
    </vehicle>
    <person id="ped646" depart="646.00">
        <walk edges="A2B2 B2C2 C1C2 C0C1" />
    </person>
    <vehicle id="car462" type="car" depart="646.80" departLane="best" departSpeed="max">
        <route edges="top0A3 A3A2 A2B2 B2C2 C2C3" />
    </vehicle>
    <person id="ped647" depart="647.00">
        <walk edges="A0bottom0 A0A1 A1A2 B2A2 C2B2 C2C3 C3D3" />
    </person>
    <person id="ped648" depart="648.00">
        <walk edges="B0A0 B0C0 bottom2C0" />
    </person>
    <vehicle id="car463" type="car" depart="648.20" departLane="best" departSpeed="max">
        <route edges="bottom3D0 D0D1 D1D2 D2D3 D3C3 C3B3 B3top1" />
    </vehicle>
    <person id="ped649" depart="649.00">
        <walk edges="B1B2 C1B1 D1C1 D2D1" />
    </person>
    <vehicle id="car464" type="car" depart="649.60" departLane="best" departSpeed="max">
        <route edges="left0A0 A0B0 B0B1 B1C1 C1D1 D1D0" />
    </vehicle>
    <vehicle id="bike116" type="bike_bicycle" depart="649.60" departLane="best" departSpeed="max">
        <route edges="bottom1B0 B0B1 B1A1 A1A2 A2A3" />
    </vehicle>
    <person id="ped650" depart="650.00">
        <walk edges="B2A2 B2C2 C1C2 C0C1 D0C0" />
    </person>
    <vehicle id="car465" type="car" depart="651.00" departLane="best" departSpeed="max">
        <route edges="D1D0 D0C0 C0B0 B0B1 B1B2 B2B3 B3top1" />
    </vehicle>
    <vehicle id="truck31" type="truck_truck" depart="651.00" departLane="best" departSpeed="max">
        <route edges="bottom2C0 C0C1 C1C2 C2C3 C3B3 B3A3 A3top0" />
    </vehicle>
    <vehicle id="moto31" type="moto_motorcycle" depart="651.00" departLane="best" departSpeed="max">
        <route edges="B0A0 A0A1 A1B1 B1B0 B0C0 C0D0 D0D1" />
    </vehicle>
    <person id="ped651" depart="651.00">
        <walk edges="A3left3 A2A3 A2B2 B2B1" />
    </person>
    <person id="ped652" depart="652.00">
        <walk edges="A2A1 B2A2 B3B2" />
    </person>
    <vehicle id="car466" type="car" depart="652.40" departLane="best" departSpeed="max">
        <route edges="B2B3 B3A3 A3A2 A2A1 A1A0 A0left0" />
    </vehicle>
    <person id="ped653" depart="653.00">
        <walk edges="bottom0A0 A0A1 B1A1 C1B1 D1C1" />
    </person>
    <vehicle id="car467" type="car" depart="653.80" departLane="best" departSpeed="max">
        <route edges="B1A1 A1A2 A2B2 B2C2 C2D2 D2right2" />
    </vehicle>
    <person id="ped654" depart="654.00">
        <walk edges="B0B1 C0B0 D0C0 right0D0" />
    </person>
    <person id="ped655" depart="655.00">
        <walk edges="D0D1 C0D0 C0bottom2" />
    </person>
    <vehicle id="car468" type="car" depart="655.20" departLane="best" departSpeed="max">
        <route edges="D2C2 C2C1 C1D1 D1D0 D0bottom3" />
    </vehicle>
    <vehicle id="bike117" type="bike_bicycle" depart="655.20" departLane="best" departSpeed="max">
        <route edges="left2A2 A2B2 B2C2 C2D2 D2D1 D1C1" />
    </vehicle>
    <person id="ped656" depart="656.00">
        <walk edges="A3left3 B3A3 C3B3 D3C3 D3top3" />
    </person>
    <vehicle id="car469" type="car" depart="656.60" departLane="best" departSpeed="max">
        <route edges="bottom3D0 D0C0 C0B0 B0A0 A0A1 A1A2 A2B2" />
    </vehicle>
    <person id="ped657" depart="657.00">
        <walk edges="B1B0 bottom1B0" />
    </person>
    <vehicle id="car470" type="car" depart="658.00" departLane="best" departSpeed="max">
        <route edges="C2B2 B2B3 B3A3" />
    </vehicle>
    <person id="ped658" depart="658.00">
        <walk edges="D0bottom3 D1D0 D2D1 D3D2 D3C3 C3B3 B3top1" />
    </person>
    <person id="ped659" depart="659.00">
        <walk edges="B3B2 C2B2 C1C2 C0C1 C0D0 D0bottom3" />
    </person>
    <vehicle id="car471" type="car" depart="659.40" departLane="best" departSpeed="max">
        <route edges="bottom1B0 B0C0 C0D0" />
    </vehicle>
    <person id="ped660" depart="660.00">
        <walk edges="C0bottom2 C1C0 C1B1 B1A1 A2A1" />
    </person>
    <vehicle id="car472" type="car" depart="660.80" departLane="best" departSpeed="max">
        <route edges="B2C2 C2C1 C1C0 C0B0 B0bottom1" />
    </vehicle>
    <vehicle id="bike118" type="bike_bicycle" depart="660.80" departLane="best" departSpeed="max">
        <route edges="right0D0 D0C0 C0B0 B0A0 A0left0" />
    </vehicle>
    <person id="ped661" depart="661.00">
        <walk edges="B1A1 C1B1 D1C1" />
    </person>
    <person id="ped662" depart="662.00">
        <walk edges="B3B2 B2B1 A1B1 A0A1" />
    </person>
    <vehicle id="car473" type="car" depart="662.20" departLane="best" departSpeed="max">
        <route edges="C3C2 C2B2 B2A2" />
    </vehicle>
    <person id="ped663" depart="663.00">
        <walk edges="B0B1 B1B2 B2B3 B3A3 A3top0" />
    </person>
    <vehicle id="car474" type="car" depart="663.60" departLane="best" departSpeed="max">
        <route edges="D2C2 C2B2" />
    </vehicle>
    <person id="ped664" depart="664.00">
        <walk edges="left3A3 A3B3 B2B3 B1B2 B0B1 B0C0" />
    </person>
    <vehicle id="car475" type="car" depart="665.00" departLane="best" departSpeed="max">
        <route edges="A3A2 A2A1 A1A0" />
    </vehicle>
    <vehicle id="bus19" type="bus_bus" depart="665.00" departLane="best" departSpeed="max">
        <route edges="left1A1 A1B1 B1B0 B0bottom1" />
    </vehicle>
    <person id="ped665" depart="665.00">
        <walk edges="left1A1 A1B1 B1C1 C1D1 D1D0" />
    </person>
    <person id="ped666" depart="666.00">
        <walk edges="A2B2 B3B2 C3B3 D3C3 D3top3" />
    </person>
    <vehicle id="car476" type="car" depart="666.40" departLane="best" departSpeed="max">
        <route edges="right0D0 D0C0 C0C1 C1C2 C2C3 C3top2" />
    </vehicle>
    <vehicle id="bike119" type="bike_bicycle" depart="666.40" departLane="best" departSpeed="max">
        <route edges="B2B3 B3A3 A3A2 A2A1 A1A0 A0bottom0" />
    </vehicle>
    <person id="ped667" depart="667.00">
        <walk edges="C2B2 C3C2 D3C3 right3D3" />
    </person>
    <vehicle id="car477" type="car" depart="667.80" departLane="best" departSpeed="max">
        <route edges="top1B3 B3B2 B2C2 C2D2 D2right2" />
    </vehicle>
    <person id="ped668" depart="668.00">
        <walk edges="B2B3 B1B2 B0B1 B0C0 C0bottom2" />
    </person>
    <person id="ped669" depart="669.00">
        <walk edges="A3B3 C3B3 D3C3" />
    </person>
    <vehicle id="car478" type="car" depart="669.20" departLane="best" departSpeed="max">
        <route edges="B2B1 B1B0 B0bottom1" />
    </vehicle>
    <person id="ped670" depart="670.00">
        <walk edges="C0C1 C1B1 B1A1 A2A1 left2A2" />
    </person>
    <vehicle id="car479" type="car" depart="670.60" departLane="best" departSpeed="max">
        <route edges="top3D3 D3D2 D2D1 D1C1 C1C0 C0D0 D0D1" />
    </vehicle>
    <person id="ped671" depart="671.00">
        <walk edges="bottom1B0 C0B0 C1C0" />
    </person>
    <vehicle id="car480" type="car" depart="672.00" departLane="best" departSpeed="max">
        <route edges="bottom0A0 A0A1 A1B1 B1C1 C1C2 C2B2" />
    </vehicle>
    <vehicle id="truck32" type="truck_truck" depart="672.00" departLane="best" departSpeed="max">
        <route edges="left0A0 A0B0 B0C0 C0D0 D0D1 D1D2 D2D3 D3right3" />
    </vehicle>
    <vehicle id="moto32" type="moto_motorcycle" depart="672.00" departLane="best" departSpeed="max">
        <route edges="right1D1 D1C1 C1C2 C2C3 C3B3 B3B2" />
    </vehicle>
    <vehicle id="bike120" type="bike_bicycle" depart="672.00" departLane="best" departSpeed="max">
        <route edges="A1A0 A0B0 B0B1 B1B2 B2C2" />
    </vehicle>
    <person id="ped672" depart="672.00">
        <walk edges="B3B2 A3B3" />
    </person>
    <person id="ped673" depart="673.00">
        <walk edges="D0right0 D0D1 D1D2 D2D3 D3C3 C3B3" />
    </person>
    <vehicle id="car481" type="car" depart="673.40" departLane="best" departSpeed="max">
        <route edges="top2C3 C3B3 B3A3 A3top0" />
    </vehicle>
    <person id="ped674" depart="674.00">
        <walk edges="B0C0 C0B0" />
    </person>
    <vehicle id="car482" type="car" depart="674.80" departLane="best" departSpeed="max">
        <route edges="bottom0A0 A0A1 A1B1 B1C1 C1D1 D1D0" />
    </vehicle>
    <person id="ped675" depart="675.00">
        <walk edges="D2right2 D3D2 D3C3 C3B3 B3A3" />
    </person>
    <person id="ped676" depart="676.00">
        <walk edges="B2A2 B2B1 B1B0 B0bottom1" />
    </person>
    <vehicle id="car483" type="car" depart="676.20" departLane="best" departSpeed="max">
        <route edges="right3D3 D3D2 D2D1 D1D0 D0bottom3" />
    </vehicle>
    <person id="ped677" depart="677.00">
        <walk edges="C1C0 B0C0 A0B0 bottom0A0" />
    </person>
    <vehicle id="car484" type="car" depart="677.60" departLane="best" departSpeed="max">
        <route edges="left3A3 A3B3 B3C3 C3C2 C2C1 C1C0 C0bottom2" />
    </vehicle>
    <vehicle id="bike121" type="bike_bicycle" depart="677.60" departLane="best" departSpeed="max">
        <route edges="D0C0 C0B0 B0A0 A0bottom0" />
    </vehicle>
    <person id="ped678" depart="678.00">
        <walk edges="A1left1 A2A1 A3A2 B3A3 C3B3 D3C3 top3D3" />
    </person>
    <vehicle id="car485" type="car" depart="679.00" departLane="best" departSpeed="max">
        <route edges="left2A2 A2B2 B2B3" />
    </vehicle>
    <person id="ped679" depart="679.00">
        <walk edges="D1D0 D2D1 D3D2 C3D3" />
    </person>
    <person id="ped680" depart="680.00">
        <walk edges="C1D1 C1B1 B2B1" />
    </person>
    <vehicle id="car486" type="car" depart="680.40" departLane="best" departSpeed="max">
        <route edges="D3C3 C3B3 B3B2 B2B1 B1B0 B0bottom1" />
    </vehicle>
    <person id="ped681" depart="681.00">
        <walk edges="B0bottom1 B0B1 B1B2 B2B3" />
    </person>
    <vehicle id="car487" type="car" depart="681.80" departLane="best" departSpeed="max">
        <route edges="B3C3 C3C2 C2B2 B2A2 A2left2" />
    </vehicle>
    <person id="ped682" depart="682.00">
        <walk edges="C3D3 C2C3 C1C2 C0C1 bottom2C0" />
    </person>
    <person id="ped683" depart="683.00">
        <walk edges="B0B1 B1B2 B2B3 B3top1" />
    </person>
    <vehicle id="car488" type="car" depart="683.20" departLane="best" departSpeed="max">
        <route edges="C1C0 C0B0 B0A0 A0A1 A1left1" />
    </vehicle>
    <vehicle id="bike122" type="bike_bicycle" depart="683.20" departLane="best" departSpeed="max">
        <route edges="D2C2 C2B2 B2B1 B1C1" />
    </vehicle>
    <person id="ped684" depart="684.00">
        <walk edges="left0A0 A1A0 A2A1 B2A2 C2B2" />
    </person>
    <vehicle id="car489" type="car" depart="684.60" departLane="best" departSpeed="max">
        <route edges="A3B3 B3C3 C3D3 D3D2 D2C2" />
    </vehicle>
    <person id="ped685" depart="685.00">
        <walk edges="B2B3 C2B2 C2D2" />
    </person>
    <vehicle id="car490" type="car" depart="686.00" departLane="best" departSpeed="max">
        <route edges="B0C0 C0D0 D0right0" />
    </vehicle>
    <person id="ped686" depart="686.00">
        <walk edges="top1B3 C3B3 C2C3 C1C2 C0C1 C0D0 D0bottom3" />
    </person>
    <person id="ped687" depart="687.00">
        <walk edges="C1B1 C1D1 D0D1" />
    </person>
    <vehicle id="car491" type="car" depart="687.40" departLane="best" departSpeed="max">
        <route edges="A1B1 B1B0 B0bottom1" />
    </vehicle>
    <person id="ped688" depart="688.00">
        <walk edges="C3D3 C3B3 B3A3 A3left3" />
    </person>
    <vehicle id="car492" type="car" depart="688.80" departLane="best" departSpeed="max">
        <route edges="right2D2 D2C2 C2B2 B2A2 A2A1 A1left1" />
    </vehicle>
    <vehicle id="bike123" type="bike_bicycle" depart="688.80" departLane="best" departSpeed="max">
        <route edges="A3A2 A2A1 A1B1 B1C1 C1C2 C2B2" />
    </vehicle>
    <person id="ped689" depart="689.00">
        <walk edges="C3D3 D3D2 D2D1 D1D0" />
    </person>
    <person id="ped690" depart="690.00">
        <walk edges="bottom0A0 A0A1 B1A1 C1B1 C2C1" />
    </person>
    <vehicle id="car493" type="car" depart="690.20" departLane="best" departSpeed="max">
        <route edges="right3D3 D3D2 D2D1 D1D0 D0right0" />
    </vehicle>
    <person id="ped691" depart="691.00">
        <walk edges="D3D2 C3D3 B3C3 B3B2" />
    </person>
    <vehicle id="car494" type="car" depart="691.60" departLane="best" departSpeed="max">
        <route edges="right3D3 D3C3 C3C2 C2B2 B2A2 A2A3" />
    </vehicle>
    <person id="ped692" depart="692.00">
        <walk edges="left2A2 A1A2 B1A1" />
    </person>
    <vehicle id="car495" type="car" depart="693.00" departLane="best" departSpeed="max">
        <route edges="bottom1B0 B0B1 B1B2 B2A2" />
    </vehicle>
    <vehicle id="truck33" type="truck_truck" depart="693.00" departLane="best" departSpeed="max">
        <route edges="left3A3 A3B3 B3C3 C3C2 C2D2 D2D3 D3C3" />
    </vehicle>
    <vehicle id="moto33" type="moto_motorcycle" depart="693.00" departLane="best" departSpeed="max">
        <route edges="top0A3 A3A2 A2B2 B2B1 B1B0" />
    </vehicle>
    <person id="ped693" depart="693.00">
        <walk edges="top1B3 C3B3 D3C3 D2D3 D1D2 right1D1" />
    </person>
    <person id="ped694" depart="694.00">
        <walk edges="D1right1 C1D1" />
    </person>
    <vehicle id="car496" type="car" depart="694.40" departLane="best" departSpeed="max">
        <route edges="bottom1B0 B0B1 B1B2 B2B3 B3A3 A3top0" />
    </vehicle>
    <vehicle id="bike124" type="bike_bicycle" depart="694.40" departLane="best" departSpeed="max">
        <route edges="top1B3 B3B2 B2C2 C2C1 C1B1" />
    </vehicle>
    <person id="ped695" depart="695.00">
        <walk edges="bottom2C0 D0C0 D1D0" />
    </person>
    <vehicle id="car497" type="car" depart="695.80" departLane="best" departSpeed="max">
        <route edges="right1D1 D1C1 C1C2 C2C3 C3B3 B3B2" />
    </vehicle>
    <person id="ped696" depart="696.00">
        <walk edges="A2B2 A1A2 A0A1 bottom0A0" />
    </person>
    <person id="ped697" depart="697.00">
        <walk edges="C2D2 D1D2 right1D1" />
    </person>
    <vehicle id="car498" type="car" depart="697.20" departLane="best" departSpeed="max">
        <route edges="left0A0 A0A1 A1A2 A2A3 A3top0" />
    </vehicle>
    <person id="ped698" depart="698.00">
        <walk edges="B1B2 A1B1 A1A0 A0left0" />
    </person>
    <vehicle id="car499" type="car" depart="698.60" departLane="best" departSpeed="max">
        <route edges="right3D3 D3C3 C3B3 B3top1" />
    </vehicle>
    <person id="ped699" depart="699.00">
        <walk edges="C0D0 D1D0 D2D1 D3D2 top3D3" />
    </person>
    <vehicle id="car500" type="car" depart="700.00" departLane="best" departSpeed="max">
        <route edges="right3D3 D3C3 C3B3 B3B2 B2B1 B1B0 B0bottom1" />
    </vehicle>
    <vehicle id="bus20" type="bus_bus" depart="700.00" departLane="best" departSpeed="max">
        <route edges="B3C3 C3C2 C2C1" />
    </vehicle>
    <vehicle id="bike125" type="bike_bicycle" depart="700.00" departLane="best" departSpeed="max">
        <route edges="B3C3 C3C2 C2C1 C1C0 C0D0" />
    </vehicle>
    <person id="ped700" depart="700.00">
        <walk edges="C2D2 C2C3 D3C3" />
    </person>
    <person id="ped701" depart="701.00">
        <walk edges="B3top1 C3B3 C2C3 D2C2" />
    </person>
    <vehicle id="car501" type="car" depart="701.40" departLane="best" departSpeed="max">
        <route edges="bottom2C0 C0C1 C1C2 C2C3 C3B3 B3A3 A3top0" />
    </vehicle>
    <person id="ped702" depart="702.00">
        <walk edges="D3D2 D2D1 D1D0 D0bottom3" />
    </person>
    <vehicle id="car502" type="car" depart="702.80" departLane="best" departSpeed="max">
        <route edges="bottom0A0 A0B0 B0C0 C0bottom2" />
    </vehicle>
    <person id="ped703" depart="703.00">
        <walk edges="D1D0 C0D0 C0bottom2" />
    </person>
    <person id="ped704" depart="704.00">
        <walk edges="C3B3 C3D3 D2D3 D1D2 D0D1" />
    </person>
    <vehicle id="car503" type="car" depart="704.20" departLane="best" departSpeed="max">
        <route edges="top3D3 D3D2 D2D1 D1right1" />
    </vehicle>
    <person id="ped705" depart="705.00">
        <walk edges="A0A1 B1A1 B1B2" />
    </person>
    <vehicle id="car504" type="car" depart="705.60" departLane="best" departSpeed="max">
        <route edges="right2D2 D2C2 C2B2 B2A2 A2A1 A1left1" />
    </vehicle>
    <vehicle id="bike126" type="bike_bicycle" depart="705.60" departLane="best" departSpeed="max">
        <route edges="right3D3 D3C3 C3B3 B3A3 A3A2 A2B2" />
    </vehicle>
    <person id="ped706" depart="706.00">
        <walk edges="B1A1 B2B1 B3B2 C3B3" />
    </person>
    <vehicle id="car505" type="car" depart="707.00" departLane="best" departSpeed="max">
        <route edges="top0A3 A3A2 A2A1 A1A0 A0B0 B0C0 C0bottom2" />
    </vehicle>
    <person id="ped707" depart="707.00">
        <walk edges="D1C1 C1C2 C3C2 B3C3" />
    </person>
    <person id="ped708" depart="708.00">
        <walk edges="A3top0 B3A3 B2B3 B1B2 B0B1 bottom1B0" />
    </person>
    <vehicle id="car506" type="car" depart="708.40" departLane="best" departSpeed="max">
        <route edges="right1D1 D1C1 C1B1 B1A1 A1A2 A2A3 A3left3" />
    </vehicle>
    <person id="ped709" depart="709.00">
        <walk edges="B3top1 C3B3 C2C3 C2D2 D2D1" />
    </person>
    <vehicle id="car507" type="car" depart="709.80" departLane="best" departSpeed="max">
        <route edges="top1B3 B3B2 B2B1 B1A1 A1left1" />
    </vehicle>
    <person id="ped710" depart="710.00">
        <walk edges="left1A1 A1A0" />
    </person>
    <person id="ped711" depart="711.00">
        <walk edges="B1C1 B1A1 A1left1" />
    </person>
    <vehicle id="car508" type="car" depart="711.20" departLane="best" departSpeed="max">
        <route edges="bottom1B0 B0B1 B1B2 B2B3 B3C3 C3D3 D3right3" />
    </vehicle>
    <vehicle id="bike127" type="bike_bicycle" depart="711.20" departLane="best" departSpeed="max">
        <route edges="D2C2 C2C1 C1D1 D1D2 D2D3 D3C3" />
    </vehicle>
    <person id="ped712" depart="712.00">
        <walk edges="right3D3 D2D3 D1D2 D0D1 C0D0 B0C0 A0B0 bottom0A0" />
    </person>
    <vehicle id="car509" type="car" depart="712.60" departLane="best" departSpeed="max">
        <route edges="D2D1 D1C1 C1B1 B1A1 A1A0 A0bottom0" />
    </vehicle>
    <person id="ped713" depart="713.00">
        <walk edges="D2C2 C1C2 C0C1 bottom2C0" />
    </person>
    <vehicle id="car510" type="car" depart="714.00" departLane="best" departSpeed="max">
        <route edges="A2A3 A3B3 B3C3 C3C2 C2C1 C1C0 C0B0" />
    </vehicle>
    <vehicle id="truck34" type="truck_truck" depart="714.00" departLane="best" departSpeed="max">
        <route edges="B0A0 A0A1 A1A2 A2B2 B2C2 C2D2 D2right2" />
    </vehicle>
    <vehicle id="moto34" type="moto_motorcycle" depart="714.00" departLane="best" departSpeed="max">
        <route edges="right3D3 D3D2 D2D1 D1C1 C1B1 B1A1" />
    </vehicle>
    <person id="ped714" depart="714.00">
        <walk edges="top3D3 D3C3 C3B3" />
    </person>
    <person id="ped715" depart="715.00">
        <walk edges="left0A0 A0A1 A1B1" />
    </person>
    <vehicle id="car511" type="car" depart="715.40" departLane="best" departSpeed="max">
        <route edges="C1D1 D1D2 D2D3 D3top3" />
    </vehicle>
    <person id="ped716" depart="716.00">
        <walk edges="A1A2 A2B2" />
    </person>
    <vehicle id="car512" type="car" depart="716.80" departLane="best" departSpeed="max">
        <route edges="D3D2 D2D1 D1D0 D0C0 C0B0 B0A0 A0bottom0" />
    </vehicle>
    <vehicle id="bike128" type="bike_bicycle" depart="716.80" departLane="best" departSpeed="max">
        <route edges="D1D2 D2C2 C2B2 B2A2 A2A1 A1B1" />
    </vehicle>
    <person id="ped717" depart="717.00">
        <walk edges="left2A2 A2B2 B2B1" />
    </person>
    <person id="ped718" depart="718.00">
        <walk edges="A1left1 A1B1 B0B1" />
    </person>
    <vehicle id="car513" type="car" depart="718.20" departLane="best" departSpeed="max">
        <route edges="top2C3 C3C2 C2C1 C1D1 D1right1" />
    </vehicle>
    <person id="ped719" depart="719.00">
        <walk edges="D0D1 D1C1 C1B1 B1B2" />
    </person>
    <vehicle id="car514" type="car" depart="719.60" departLane="best" departSpeed="max">
        <route edges="left3A3 A3B3 B3C3 C3D3 D3D2 D2D1 D1D0" />
    </vehicle>
    <person id="ped720" depart="720.00">
        <walk edges="B2C2 C2D2" />
    </person>
    <vehicle id="car515" type="car" depart="721.00" departLane="best" departSpeed="max">
        <route edges="B2A2 A2A3 A3top0" />
    </vehicle>
    <person id="ped721" depart="721.00">
        <walk edges="bottom0A0 A0A1 A1A2 B2A2 C2B2 D2C2 D3D2" />
    </person>
    <person id="ped722" depart="722.00">
        <walk edges="D3right3 D3C3 C3B3 B3A3 A3left3" />
    </person>
    <vehicle id="car516" type="car" depart="722.40" departLane="best" departSpeed="max">
        <route edges="right3D3 D3C3 C3C2 C2C1 C1C0 C0D0 D0D1" />
    </vehicle>
    <vehicle id="bike129" type="bike_bicycle" depart="722.40" departLane="best" departSpeed="max">
        <route edges="bottom2C0 C0C1" />
    </vehicle>
    <person id="ped723" depart="723.00">
        <walk edges="C1D1 B1C1 B1B0 B0A0" />
    </person>
    <vehicle id="car517" type="car" depart="723.80" departLane="best" departSpeed="max">
        <route edges="B2A2 A2A1 A1A0 A0B0 B0C0 C0D0 D0bottom3" />
    </vehicle>
    <person id="ped724" depart="724.00">
        <walk edges="A1A2 A1A0 A0bottom0" />
    </person>
    <person id="ped725" depart="725.00">
        <walk edges="C0bottom2 C0C1 C1C2 D2C2 D3D2" />
    </person>
    <vehicle id="car518" type="car" depart="725.20" departLane="best" departSpeed="max">
        <route edges="bottom1B0 B0A0 A0A1" />
    </vehicle>
    <person id="ped726" depart="726.00">
        <walk edges="D2D1 D3D2 D3C3 C3B3" />
    </person>
    <vehicle id="car519" type="car" depart="726.60" departLane="best" departSpeed="max">
        <route edges="B0A0 A0A1 A1A2 A2A3 A3left3" />
    </vehicle>
    <person id="ped727" depart="727.00">
        <walk edges="C1C2 C1C0 B0C0 A0B0 bottom0A0" />
    </person>
    <vehicle id="car520" type="car" depart="728.00" departLane="best" departSpeed="max">
        <route edges="right3D3 D3C3 C3C2 C2C1 C1C0 C0bottom2" />
    </vehicle>
    <vehicle id="bike130" type="bike_bicycle" depart="728.00" departLane="best" departSpeed="max">
        <route edges="B0B1 B1B2 B2B3 B3C3 C3C2" />
    </vehicle>
    <person id="ped728" depart="728.00">
        <walk edges="D3D2 D2D1 C1D1 B1C1 B1B0 B0A0" />
    </person>
    <person id="ped729" depart="729.00">
        <walk edges="left2A2 A2B2 B2C2 C2D2 D2right2" />
    </person>
    <vehicle id="car521" type="car" depart="729.40" departLane="best" departSpeed="max">
        <route edges="right1D1 D1C1 C1C0 C0bottom2" />
    </vehicle>
    <person id="ped730" depart="730.00">
        <walk edges="left2A2 A3A2 left3A3" />
    </person>
    <vehicle id="car522" type="car" depart="730.80" departLane="best" departSpeed="max">
        <route edges="B1B0 B0A0 A0A1 A1A2 A2A3 A3top0" />
    </vehicle>
    <person id="ped731" depart="731.00">
        <walk edges="D2right2 right2D2" />
    </person>
    <person id="ped732" depart="732.00">
        <walk edges="C0B0 C1C0 C2C1 C3C2 D3C3 D3top3" />
    </person>
    <vehicle id="car523" type="car" depart="732.20" departLane="best" departSpeed="max">
        <route edges="D0C0 C0B0 B0A0 A0bottom0" />
    </vehicle>
    <person id="ped733" depart="733.00">
        <walk edges="A3B3 B3C3 C3D3 D3D2" />
    </person>
    <vehicle id="car524" type="car" depart="733.60" departLane="best" departSpeed="max">
        <route edges="bottom1B0 B0B1 B1C1 C1D1 D1D0" />
    </vehicle>
    <vehicle id="bike131" type="bike_bicycle" depart="733.60" departLane="best" departSpeed="max">
        <route edges="right0D0 D0C0 C0C1 C1C2 C2C3 C3D3" />
    </vehicle>
    <person id="ped734" depart="734.00">
        <walk edges="D0C0 D1D0" />
    </person>
    <vehicle id="car525" type="car" depart="735.00" departLane="best" departSpeed="max">
        <route edges="bottom2C0 C0B0 B0A0 A0A1 A1B1" />
    </vehicle>
    <vehicle id="bus21" type="bus_bus" depart="735.00" departLane="best" departSpeed="max">
        <route edges="top3D3 D3D2 D2D1 D1D0 D0C0 C0bottom2" />
    </vehicle>
    <vehicle id="truck35" type="truck_truck" depart="735.00" departLane="best" departSpeed="max">
        <route edges="right2D2 D2C2 C2B2 B2A2 A2A3 A3top0" />
    </vehicle>
    <vehicle id="moto35" type="moto_motorcycle" depart="735.00" departLane="best" departSpeed="max">
        <route edges="right0D0 D0D1 D1D2 D2right2" />
    </vehicle>
    <person id="ped735" depart="735.00">
        <walk edges="A1left1 A2A1 B2A2 C2B2" />
    </person>
    <person id="ped736" depart="736.00">
        <walk edges="bottom0A0 left0A0" />
    </person>
    <vehicle id="car526" type="car" depart="736.40" departLane="best" departSpeed="max">
        <route edges="A1A0 A0B0 B0C0 C0C1" />
    </vehicle>
    <person id="ped737" depart="737.00">
        <walk edges="D0D1 D1D2 D2C2 C2B2 B3B2 A3B3" />
    </person>
    <vehicle id="car527" type="car" depart="737.80" departLane="best" departSpeed="max">
        <route edges="C1D1 D1D0 D0C0 C0C1 C1B1 B1A1 A1left1" />
    </vehicle>
    <person id="ped738" depart="738.00">
        <walk edges="D3right3 D2D3 D1D2 D0D1 C0D0 B0C0 A0B0 bottom0A0" />
    </person>
    <person id="ped739" depart="739.00">
        <walk edges="B2A2 A1A2 A0A1 bottom0A0" />
    </person>
    <vehicle id="car528" type="car" depart="739.20" departLane="best" departSpeed="max">
        <route edges="bottom1B0 B0B1 B1B2 B2C2 C2C3" />
    </vehicle>
    <vehicle id="bike132" type="bike_bicycle" depart="739.20" departLane="best" departSpeed="max">
        <route edges="top1B3 B3B2 B2A2 A2A3" />
    </vehicle>
    <person id="ped740" depart="740.00">
        <walk edges="A3B3 B3C3 C3D3" />
    </person>
    <vehicle id="car529" type="car" depart="740.60" departLane="best" departSpeed="max">
        <route edges="left3A3 A3A2 A2A1 A1A0 A0left0" />
    </vehicle>
    <person id="ped741" depart="741.00">
        <walk edges="A3A2 A2A1 A1A0 A0bottom0" />
    </person>
    <vehicle id="car530" type="car" depart="742.00" departLane="best" departSpeed="max">
        <route edges="top3D3 D3D2 D2D1 D1D0 D0C0 C0B0 B0A0 A0left0" />
    </vehicle>
    <person id="ped742" depart="742.00">
        <walk edges="D3C3 D3D2 C2D2" />
    </person>
    <person id="ped743" depart="743.00">
        <walk edges="left3A3 A3top0" />
    </person>
    <vehicle id="car531" type="car" depart="743.40" departLane="best" departSpeed="max">
        <route edges="bottom3D0 D0C0 C0B0" />
    </vehicle>
    <person id="ped744" depart="744.00">
        <walk edges="C3top2 D3C3 D2D3 D1D2 D0D1 D0right0" />
    </person>
    <vehicle id="car532" type="car" depart="744.80" departLane="best" departSpeed="max">
        <route edges="top3D3 D3D2 D2D1 D1D0 D0C0 C0bottom2" />
    </vehicle>
    <vehicle id="bike133" type="bike_bicycle" depart="744.80" departLane="best" departSpeed="max">
        <route edges="top3D3 D3D2 D2D1 D1right1" />
    </vehicle>
    <person id="ped745" depart="745.00">
        <walk edges="bottom3D0 D0C0 C0B0 B0B1" />
    </person>
    <person id="ped746" depart="746.00">
        <walk edges="A0A1 A2A1 left2A2" />
    </person>
    <vehicle id="car533" type="car" depart="746.20" departLane="best" departSpeed="max">
        <route edges="bottom0A0 A0A1 A1A2 A2A3 A3B3 B3top1" />
    </vehicle>
    <person id="ped747" depart="747.00">
        <walk edges="C2B2 B1B2 B0B1 B0bottom1" />
    </person>
    <vehicle id="car534" type="car" depart="747.60" departLane="best" departSpeed="max">
        <route edges="left2A2 A2B2 B2C2 C2D2 D2D3 D3top3" />
    </vehicle>
    <person id="ped748" depart="748.00">
        <walk edges="C1C0 C1B1 B1A1 A1left1" />
    </person>
    <vehicle id="car535" type="car" depart="749.00" departLane="best" departSpeed="max">
        <route edges="C2C1 C1B1 B1A1 A1A0 A0bottom0" />
    </vehicle>
    <person id="ped749" depart="749.00">
        <walk edges="D3C3 D2D3 D1D2 right1D1" />
    </person>
    <person id="ped750" depart="750.00">
        <walk edges="C2C3 C2C1 C1C0 B0C0 A0B0 bottom0A0" />
    </person>
    <vehicle id="car536" type="car" depart="750.40" departLane="best" departSpeed="max">
        <route edges="right2D2 D2C2 C2B2 B2B1 B1B0 B0bottom1" />
    </vehicle>
    <vehicle id="bike134" type="bike_bicycle" depart="750.40" departLane="best" departSpeed="max">
        <route edges="B3B2 B2B1 B1B0 B0C0 C0D0" />
    </vehicle>
    <person id="ped751" depart="751.00">
        <walk edges="D0C0 C0C1 C1C2 C2B2 B3B2 A3B3" />
    </person>
    <vehicle id="car537" type="car" depart="751.80" departLane="best" departSpeed="max">
        <route edges="right1D1 D1C1 C1C2 C2C3 C3B3" />
    </vehicle>
    <person id="ped752" depart="752.00">
        <walk edges="D2D3 D2D1 C1D1 B1C1" />
    </person>
    <person id="ped753" depart="753.00">
        <walk edges="B2A2 B3B2 B3top1" />
    </person>
    <vehicle id="car538" type="car" depart="753.20" departLane="best" departSpeed="max">
        <route edges="right2D2 D2D1 D1D0 D0bottom3" />
    </vehicle>
    <person id="ped754" depart="754.00">
        <walk edges="A1left1 A2A1 B2A2 C2B2 D2C2 right2D2" />
    </person>
    <vehicle id="car539" type="car" depart="754.60" departLane="best" departSpeed="max">
        <route edges="D1D2 D2C2 C2B2 B2A2 A2A1 A1A0 A0bottom0" />
    </vehicle>
    <person id="ped755" depart="755.00">
        <walk edges="B2A2 B3B2 C3B3 C3top2" />
    </person>
    <vehicle id="car540" type="car" depart="756.00" departLane="best" departSpeed="max">
        <route edges="left0A0 A0B0 B0C0 C0D0 D0D1 D1right1" />
    </vehicle>
    <vehicle id="truck36" type="truck_truck" depart="756.00" departLane="best" departSpeed="max">
        <route edges="left0A0 A0B0 B0C0 C0D0 D0D1 D1right1" />
    </vehicle>
    <vehicle id="moto36" type="moto_motorcycle" depart="756.00" departLane="best" departSpeed="max">
        <route edges="A3B3 B3B2 B2B1 B1C1 C1D1" />
    </vehicle>
    <vehicle id="bike135" type="bike_bicycle" depart="756.00" departLane="best" departSpeed="max">
        <route edges="left1A1 A1B1 B1C1 C1D1 D1D0 D0C0" />
    </vehicle>
    <person id="ped756" depart="756.00">
        <walk edges="C3C2 C2C1 C1C0 B0C0 bottom1B0" />
    </person>
    <person id="ped757" depart="757.00">
        <walk edges="B2B1 B3B2 B3A3 top0A3" />
    </person>
    <vehicle id="car541" type="car" depart="757.40" departLane="best" departSpeed="max">
        <route edges="B3B2 B2B1 B1B0 B0C0 C0D0 D0right0" />
    </vehicle>
    <person id="ped758" depart="758.00">
        <walk edges="B2B3 B1B2 B0B1 B0C0 C0bottom2" />
    </person>
    <vehicle id="car542" type="car" depart="758.80" departLane="best" departSpeed="max">
        <route edges="bottom2C0 C0D0 D0D1" />
    </vehicle>
    <person id="ped759" depart="759.00">
        <walk edges="D2D3 D2C2 C2B2" />
    </person>
    <person id="ped760" depart="760.00">
        <walk edges="D1C1 D0D1 right0D0" />
    </person>
    <vehicle id="car543" type="car" depart="760.20" departLane="best" departSpeed="max">
        <route edges="left2A2 A2B2 B2C2 C2D2 D2D1 D1right1" />
    </vehicle>
    <person id="ped761" depart="761.00">
        <walk edges="B1C1 B1B2 B2B3" />
    </person>
    <vehicle id="car544" type="car" depart="761.60" departLane="best" departSpeed="max">
        <route edges="A3A2 A2A1 A1A0 A0B0 B0C0 C0D0 D0right0" />
    </vehicle>
    <vehicle id="bike136" type="bike_bicycle" depart="761.60" departLane="best" departSpeed="max">
        <route edges="C2C1 C1B1 B1B2 B2B3 B3A3 A3A2" />
    </vehicle>
    <person id="ped762" depart="762.00">
        <walk edges="A2B2 B2C2 C2D2 D1D2 D0D1 D0right0" />
    </person>
    <vehicle id="car545" type="car" depart="763.00" departLane="best" departSpeed="max">
        <route edges="bottom2C0 C0C1 C1C2 C2C3 C3B3 B3A3 A3top0" />
    </vehicle>
    <person id="ped763" depart="763.00">
        <walk edges="A1A2 A0A1 bottom0A0" />
    </person>
    <person id="ped764" depart="764.00">
        <walk edges="B3B2 B1B2" />
    </person>
    <vehicle id="car546" type="car" depart="764.40" departLane="best" departSpeed="max">
        <route edges="A2A1 A1B1 B1C1 C1D1 D1D2 D2D3 D3right3" />
    </vehicle>
    <person id="ped765" depart="765.00">
        <walk edges="bottom3D0 right0D0" />
    </person>
    <vehicle id="car547" type="car" depart="765.80" departLane="best" departSpeed="max">
        <route edges="bottom3D0 D0D1 D1D2 D2D3 D3top3" />
    </vehicle>
    <person id="ped766" depart="766.00">
        <walk edges="B1C1 B2B1 B3B2" />
    </person>
    <person id="ped767" depart="767.00">
        <walk edges="bottom3D0 D0D1 D1C1 C1B1 B2B1" />
    </person>
    <vehicle id="car548" type="car" depart="767.20" departLane="best" departSpeed="max">
        <route edges="left0A0 A0A1 A1A2 A2A3 A3left3" />
    </vehicle>
    <vehicle id="bike137" type="bike_bicycle" depart="767.20" departLane="best" departSpeed="max">
        <route edges="C2C1 C1D1 D1D2 D2right2" />
    </vehicle>
    <person id="ped768" depart="768.00">
        <walk edges="A3top0 A2A3 A1A2 A0A1 left0A0" />
    </person>
    <vehicle id="car549" type="car" depart="768.60" departLane="best" departSpeed="max">
        <route edges="right1D1 D1C1 C1B1 B1A1 A1A2 A2left2" />
    </vehicle>
    <person id="ped769" depart="769.00">
        <walk edges="A3left3 A3A2 A2A1 A1A0 left0A0" />
    </person>
    <vehicle id="car550" type="car" depart="770.00" departLane="best" departSpeed="max">
        <route edges="D2D3 D3C3 C3C2 C2C1 C1C0 C0D0 D0right0" />
    </vehicle>
    <vehicle id="bus22" type="bus_bus" depart="770.00" departLane="best" departSpeed="max">
        <route edges="B1B0 B0A0 A0A1 A1B1 B1B2 B2B3 B3top1" />
    </vehicle>
    <person id="ped770" depart="770.00">
        <walk edges="A3B3 A2A3 A1A2 A0A1 B0A0" />
    </person>
    <person id="ped771" depart="771.00">
        <walk edges="B3B2 B2A2" />
    </person>
    <vehicle id="car551" type="car" depart="771.40" departLane="best" departSpeed="max">
        <route edges="top0A3 A3A2 A2A1 A1A0 A0B0 B0C0" />
    </vehicle>
    <person id="ped772" depart="772.00">
        <walk edges="bottom2C0 D0C0 D1D0" />
    </person>
    <vehicle id="car552" type="car" depart="772.80" departLane="best" departSpeed="max">
        <route edges="top1B3 B3B2 B2B1 B1B0 B0C0 C0D0 D0right0" />
    </vehicle>
    <vehicle id="bike138" type="bike_bicycle" depart="772.80" departLane="best" departSpeed="max">
        <route edges="A1A2 A2B2 B2C2" />
    </vehicle>
    <person id="ped773" depart="773.00">
        <walk edges="C3top2 B3C3" />
    </person>
    <person id="ped774" depart="774.00">
        <walk edges="bottom1B0 C0B0 C0C1" />
    </person>
    <vehicle id="car553" type="car" depart="774.20" departLane="best" departSpeed="max">
        <route edges="top1B3 B3B2 B2B1 B1B0" />
    </vehicle>
    <person id="ped775" depart="775.00">
        <walk edges="D2D1 D1D0 C0D0 B0C0 A0B0" />
    </person>
    <vehicle id="car554" type="car" depart="775.60" departLane="best" departSpeed="max">
        <route edges="top3D3 D3C3 C3B3 B3top1" />
    </vehicle>
    <person id="ped776" depart="776.00">
        <walk edges="B3top1 C3B3 C2C3 C1C2 C1D1 D1D0" />
    </person>
    <vehicle id="car555" type="car" depart="777.00" departLane="best" departSpeed="max">
        <route edges="bottom3D0 D0D1 D1D2 D2D3 D3right3" />
    </vehicle>
    <vehicle id="truck37" type="truck_truck" depart="777.00" departLane="best" departSpeed="max">
        <route edges="C2D2 D2D1 D1C1 C1C2 C2B2 B2A2" />
    </vehicle>
    <vehicle id="moto37" type="moto_motorcycle" depart="777.00" departLane="best" departSpeed="max">
        <route edges="right3D3 D3D2 D2D1 D1D0 D0C0" />
    </vehicle>
    <person id="ped777" depart="777.00">
        <walk edges="A2A3 B2A2 B1B2 B0B1 B0C0" />
    </person>
    <person id="ped778" depart="778.00">
        <walk edges="top2C3 C3C2 C2C1 B1C1 B1B0 B0A0" />
    </person>
    <vehicle id="car556" type="car" depart="778.40" departLane="best" departSpeed="max">
        <route edges="bottom3D0 D0D1 D1D2" />
    </vehicle>
    <vehicle id="bike139" type="bike_bicycle" depart="778.40" departLane="best" departSpeed="max">
        <route edges="D0C0 C0C1 C1C2 C2D2 D2right2" />
    </vehicle>
    <person id="ped779" depart="779.00">
        <walk edges="bottom3D0 D0C0 C0B0" />
    </person>
    <vehicle id="car557" type="car" depart="779.80" departLane="best" departSpeed="max">
        <route edges="right1D1 D1C1 C1B1 B1A1 A1A0 A0left0" />
    </vehicle>
    <person id="ped780" depart="780.00">
        <walk edges="left1A1 A1B1 B0B1" />
    </person>
    <person id="ped781" depart="781.00">
        <walk edges="bottom1B0 C0B0 C1C0" />
    </person>
    <vehicle id="car558" type="car" depart="781.20" departLane="best" departSpeed="max">
        <route edges="left1A1 A1B1 B1C1 C1D1 D1right1" />
    </vehicle>
    <person id="ped782" depart="782.00">
        <walk edges="C0bottom2 C0B0 B1B0 A1B1" />
    </person>
    <vehicle id="car559" type="car" depart="782.60" departLane="best" departSpeed="max">
        <route edges="left0A0 A0B0 B0B1" />
    </vehicle>
    <person id="ped783" depart="783.00">
        <walk edges="left3A3 B3A3 C3B3 D3C3 D3top3" />
    </person>
    <vehicle id="car560" type="car" depart="784.00" departLane="best" departSpeed="max">
        <route edges="B0A0 A0A1 A1A2 A2A3 A3B3 B3C3 C3top2" />
    </vehicle>
    <vehicle id="bike140" type="bike_bicycle" depart="784.00" departLane="best" departSpeed="max">
        <route edges="right2D2 D2C2 C2C1 C1C0 C0bottom2" />
    </vehicle>
    <person id="ped784" depart="784.00">
        <walk edges="A1B1 A2A1 left2A2" />
    </person>
    <person id="ped785" depart="785.00">
        <walk edges="D1D2 D2D3 D3right3" />
    </person>
    <vehicle id="car561" type="car" depart="785.40" departLane="best" departSpeed="max">
        <route edges="D2D1 D1C1 C1B1 B1A1 A1A0 A0bottom0" />
    </vehicle>
    <person id="ped786" depart="786.00">
        <walk edges="B1C1 C2C1" />
    </person>
    <vehicle id="car562" type="car" depart="786.80" departLane="best" departSpeed="max">
        <route edges="top0A3 A3A2 A2A1 A1A0 A0B0 B0bottom1" />
    </vehicle>
    <person id="ped787" depart="787.00">
        <walk edges="A2left2 A2B2 B1B2 B0B1" />
    </person>
    <person id="ped788" depart="788.00">
        <walk edges="C2C1 C1B1 B1A1" />
    </person>
    <vehicle id="car563" type="car" depart="788.20" departLane="best" departSpeed="max">
        <route edges="top3D3 D3C3 C3B3 B3A3 A3top0" />
    </vehicle>
    <person id="ped789" depart="789.00">
        <walk edges="right3D3 D2D3 C2D2" />
    </person>
    <vehicle id="car564" type="car" depart="789.60" departLane="best" departSpeed="max">
        <route edges="A3B3 B3C3 C3C2" />
    </vehicle>
    <vehicle id="bike141" type="bike_bicycle" depart="789.60" departLane="best" departSpeed="max">
        <route edges="B2A2 A2A1 A1B1 B1C1 C1D1 D1D0 D0bottom3" />
    </vehicle>
    <person id="ped790" depart="790.00">
        <walk edges="left1A1 A1B1" />
    </person>
    <vehicle id="car565" type="car" depart="791.00" departLane="best" departSpeed="max">
        <route edges="left3A3 A3B3 B3C3 C3D3 D3right3" />
    </vehicle>
    <person id="ped791" depart="791.00">
        <walk edges="D0C0 C0C1 C1C2 C2B2 B3B2" />
    </person>
    <person id="ped792" depart="792.00">
        <walk edges="D2D1 D3D2 D3C3 top2C3" />
    </person>
    <vehicle id="car566" type="car" depart="792.40" departLane="best" departSpeed="max">
        <route edges="right2D2 D2C2 C2B2 B2A2 A2A1 A1A0 A0bottom0" />
    </vehicle>
    <person id="ped793" depart="793.00">
        <walk edges="A3B3 B2B3 C2B2" />
    </person>
    <vehicle id="car567" type="car" depart="793.80" departLane="best" departSpeed="max">
        <route edges="A3A2 A2A1 A1A0 A0B0 B0C0 C0D0 D0right0" />
    </vehicle>
    <person id="ped794" depart="794.00">
        <walk edges="D0C0 C0C1 C1B1 B1A1 A1left1" />
    </person>
    <person id="ped795" depart="795.00">
        <walk edges="D2C2 C2C3 C3B3" />
    </person>
    <vehicle id="car568" type="car" depart="795.20" departLane="best" departSpeed="max">
        <route edges="D3C3 C3B3 B3B2 B2B1 B1B0" />
    </vehicle>
    <vehicle id="bike142" type="bike_bicycle" depart="795.20" departLane="best" departSpeed="max">
        <route edges="C3C2 C2C1 C1B1 B1A1 A1A2" />
    </vehicle>
    <person id="ped796" depart="796.00">
        <walk edges="A2left2 B2A2 C2B2 D2C2 D2D3 D3right3" />
    </person>
    <vehicle id="car569" type="car" depart="796.60" departLane="best" departSpeed="max">
        <route edges="left0A0 A0A1 A1A2 A2B2 B2C2 C2C1" />
    </vehicle>
    <person id="ped797" depart="797.00">
        <walk edges="C3top2 C2C3 C1C2 C0C1 B0C0 A0B0 bottom0A0" />
    </person>
    <vehicle id="car570" type="car" depart="798.00" departLane="best" departSpeed="max">
        <route edges="left3A3 A3B3 B3C3 C3D3 D3right3" />
    </vehicle>
    <vehicle id="truck38" type="truck_truck" depart="798.00" departLane="best" departSpeed="max">
        <route edges="B2A2 A2A3 A3B3 B3C3 C3D3 D3right3" />
    </vehicle>
    <vehicle id="moto38" type="moto_motorcycle" depart="798.00" departLane="best" departSpeed="max">
        <route edges="C1C2 C2B2 B2B1 B1B0 B0bottom1" />
    </vehicle>
    <person id="ped798" depart="798.00">
        <walk edges="D0C0 D1D0 D1D2" />
    </person>
    <person id="ped799" depart="799.00">
        <walk edges="C1C0 C0B0" />
    </person>
    <vehicle id="car571" type="car" depart="799.40" departLane="best" departSpeed="max">
        <route edges="D3D2 D2D1 D1D0 D0right0" />
    </vehicle>
    <person id="ped800" depart="800.00">
        <walk edges="C2C1 C0C1" />
    </person>
    <vehicle id="car572" type="car" depart="800.80" departLane="best" departSpeed="max">
        <route edges="left1A1 A1B1 B1C1 C1C0 C0bottom2" />
    </vehicle>
    <vehicle id="bike143" type="bike_bicycle" depart="800.80" departLane="best" departSpeed="max">
        <route edges="C1C0 C0B0 B0B1 B1C1 C1C2" />
    </vehicle>
    <person id="ped801" depart="801.00">
        <walk edges="right0D0 D0D1 right1D1" />
    </person>
    <person id="ped802" depart="802.00">
        <walk edges="C2B2 B1B2 B1B0" />
    </person>
    <vehicle id="car573" type="car" depart="802.20" departLane="best" departSpeed="max">
        <route edges="bottom0A0 A0A1 A1A2 A2A3 A3B3 B3C3 C3top2" />
    </vehicle>
    <person id="ped803" depart="803.00">
        <walk edges="C0D0 C0C1 C1C2 C2C3 top2C3" />
    </person>
    <vehicle id="car574" type="car" depart="803.60" departLane="best" departSpeed="max">
        <route edges="right1D1 D1C1 C1B1 B1B2 B2B3 B3top1" />
    </vehicle>
    <person id="ped804" depart="804.00">
        <walk edges="A2A1 B2A2 C2B2 D2C2 D2D3" />
    </person>
    <vehicle id="car575" type="car" depart="805.00" departLane="best" departSpeed="max">
        <route edges="bottom0A0 A0B0 B0C0 C0bottom2" />
    </vehicle>
    <vehicle id="bus23" type="bus_bus" depart="805.00" departLane="best" departSpeed="max">
        <route edges="right0D0 D0C0 C0B0 B0A0 A0bottom0" />
    </vehicle>
    <person id="ped805" depart="805.00">
        <walk edges="D3C3 B3C3" />
    </person>
    <person id="ped806" depart="806.00">
        <walk edges="top2C3 C3C2 C2C1 B1C1 B0B1" />
    </person>
    <vehicle id="car576" type="car" depart="806.40" departLane="best" departSpeed="max">
        <route edges="C2C3 C3B3 B3A3 A3left3" />
    </vehicle>
    <vehicle id="bike144" type="bike_bicycle" depart="806.40" departLane="best" departSpeed="max">
        <route edges="C0D0 D0D1 D1C1 C1B1" />
    </vehicle>
    <person id="ped807" depart="807.00">
        <walk edges="D1right1 D1D2 D2D3 D3top3" />
    </person>
    <vehicle id="car577" type="car" depart="807.80" departLane="best" departSpeed="max">
        <route edges="bottom1B0 B0B1 B1B2 B2B3 B3C3 C3D3 D3top3" />
    </vehicle>
    <person id="ped808" depart="808.00">
        <walk edges="A0left0 A1A0 A1A2" />
    </person>
    <person id="ped809" depart="809.00">
        <walk edges="D3D2 D3C3 C3B3 B3A3 A3left3" />
    </person>
    <vehicle id="car578" type="car" depart="809.20" departLane="best" departSpeed="max">
        <route edges="bottom2C0 C0C1 C1B1 B1A1 A1left1" />
    </vehicle>
    <person id="ped810" depart="810.00">
        <walk edges="right1D1 D0D1 C0D0 B0C0 A0B0 left0A0" />
    </person>
    <vehicle id="car579" type="car" depart="810.60" departLane="best" departSpeed="max">
        <route edges="top0A3 A3B3 B3B2" />
    </vehicle>
    <person id="ped811" depart="811.00">
        <walk edges="D1C1 C1B1 B1B2" />
    </person>
    <vehicle id="car580" type="car" depart="812.00" departLane="best" departSpeed="max">
        <route edges="B0B1 B1B2 B2B3 B3C3 C3top2" />
    </vehicle>
    <vehicle id="bike145" type="bike_bicycle" depart="812.00" departLane="best" departSpeed="max">
        <route edges="bottom1B0 B0B1 B1B2 B2C2 C2D2 D2D3" />
    </vehicle>
    <person id="ped812" depart="812.00">
        <walk edges="top3D3 D3D2 D2D1 D1D0 D0C0" />
    </person>
    <person id="ped813" depart="813.00">
        <walk edges="C1B1 A1B1 left1A1" />
    </person>
    <vehicle id="car581" type="car" depart="813.40" departLane="best" departSpeed="max">
        <route edges="top0A3 A3A2 A2B2 B2B1 B1B0 B0A0" />
    </vehicle>
    <person id="ped814" depart="814.00">
        <walk edges="A0B0 B1B0 C1B1 D1C1 D2D1" />
    </person>
    <vehicle id="car582" type="car" depart="814.80" departLane="best" departSpeed="max">
        <route edges="D2D1 D1D0 D0C0 C0B0 B0A0 A0left0" />
    </vehicle>
    <person id="ped815" depart="815.00">
        <walk edges="D3D2 D2D1 D1D0 C0D0 B0C0 A0B0 A0bottom0" />
    </person>
    <person id="ped816" depart="816.00">
        <walk edges="D1right1 D1D0 D0C0" />
    </person>
    <vehicle id="car583" type="car" depart="816.20" departLane="best" departSpeed="max">
        <route edges="left0A0 A0B0 B0C0 C0D0 D0D1 D1D2 D2right2" />
    </vehicle>
    <person id="ped817" depart="817.00">
        <walk edges="A0left0 A1A0 B1A1 C1B1 C1C2 C2D2" />
    </person>
    <vehicle id="car584" type="car" depart="817.60" departLane="best" departSpeed="max">
        <route edges="top0A3 A3A2 A2A1 A1A0 A0B0 B0C0 C0D0 D0bottom3" />
    </vehicle>
    <vehicle id="bike146" type="bike_bicycle" depart="817.60" departLane="best" departSpeed="max">
        <route edges="C3C2 C2B2 B2A2 A2A1" />
    </vehicle>
    <person id="ped818" depart="818.00">
        <walk edges="A2A1 left1A1" />
    </person>
    <vehicle id="car585" type="car" depart="819.00" departLane="best" departSpeed="max">
        <route edges="right2D2 D2D1 D1D0 D0C0 C0C1" />
    </vehicle>
    <vehicle id="truck39" type="truck_truck" depart="819.00" departLane="best" departSpeed="max">
        <route edges="left1A1 A1B1 B1C1 C1C0 C0bottom2" />
    </vehicle>
    <vehicle id="moto39" type="moto_motorcycle" depart="819.00" departLane="best" departSpeed="max">
        <route edges="top1B3 B3B2 B2A2 A2left2" />
    </vehicle>
    <person id="ped819" depart="819.00">
        <walk edges="left3A3 A2A3 A1A2 A0A1 A0B0" />
    </person>
    <person id="ped820" depart="820.00">
        <walk edges="top0A3 A2A3 B2A2" />
    </person>
    <vehicle id="car586" type="car" depart="820.40" departLane="best" departSpeed="max">
        <route edges="B1B2 B2A2 A2left2" />
    </vehicle>
    <person id="ped821" depart="821.00">
        <walk edges="top1B3 C3B3 C2C3 C1C2" />
    </person>
    <vehicle id="car587" type="car" depart="821.80" departLane="best" departSpeed="max">
        <route edges="B2A2 A2A1 A1B1 B1C1 C1D1 D1D0" />
    </vehicle>
    <person id="ped822" depart="822.00">
        <walk edges="A1B1 B2B1 C2B2" />
    </person>
    <person id="ped823" depart="823.00">
        <walk edges="C2D2 D3D2 D3top3" />
    </person>
    <vehicle id="car588" type="car" depart="823.20" departLane="best" departSpeed="max">
        <route edges="A1A2 A2B2 B2C2 C2C1 C1C0 C0bottom2" />
    </vehicle>
    <vehicle id="bike147" type="bike_bicycle" depart="823.20" departLane="best" departSpeed="max">
        <route edges="top2C3 C3C2 C2C1 C1C0 C0D0 D0right0" />
    </vehicle>
    <person id="ped824" depart="824.00">
        <walk edges="C3C2 D2C2 right2D2" />
    </person>
    <vehicle id="car589" type="car" depart="824.60" departLane="best" departSpeed="max">
        <route edges="left0A0 A0B0 B0C0 C0C1 C1C2 C2C3" />
    </vehicle>
    <person id="ped825" depart="825.00">
        <walk edges="right3D3 D2D3 D1D2 C1D1 C1C0" />
    </person>
    <vehicle id="car590" type="car" depart="826.00" departLane="best" departSpeed="max">
        <route edges="B0B1 B1B2 B2B3 B3A3 A3top0" />
    </vehicle>
    <person id="ped826" depart="826.00">
        <walk edges="top3D3 D3D2 D2D1 C1D1 B1C1 B0B1" />
    </person>
    <person id="ped827" depart="827.00">
        <walk edges="bottom0A0 A0A1 A1A2 B2A2 B2B3" />
    </person>
    <vehicle id="car591" type="car" depart="827.40" departLane="best" departSpeed="max">
        <route edges="top3D3 D3D2 D2D1 D1D0 D0bottom3" />
    </vehicle>
    <person id="ped828" depart="828.00">
        <walk edges="D1right1 C1D1 B1C1 A1B1" />
    </person>
    <vehicle id="car592" type="car" depart="828.80" departLane="best" departSpeed="max">
        <route edges="right3D3 D3C3 C3B3 B3A3 A3A2 A2A1 A1A0 A0left0" />
    </vehicle>
    <vehicle id="bike148" type="bike_bicycle" depart="828.80" departLane="best" departSpeed="max">
        <route edges="C1D1 D1D0 D0C0 C0B0" />
    </vehicle>
    <person id="ped829" depart="829.00">
        <walk edges="D1D0 D2D1 D3D2 D3C3 C3top2" />
    </person>
    <person id="ped830" depart="830.00">
        <walk edges="C1D1 C0C1 B0C0 A0B0" />
    </person>
    <vehicle id="car593" type="car" depart="830.20" departLane="best" departSpeed="max">
        <route edges="bottom1B0 B0B1 B1B2 B2B3 B3C3 C3top2" />
    </vehicle>
    <person id="ped831" depart="831.00">
        <walk edges="D1D2 D1D0 C0D0 B0C0 A0B0 A0bottom0" />
    </person>
    <vehicle id="car594" type="car" depart="831.60" departLane="best" departSpeed="max">
        <route edges="B3C3 C3D3 D3top3" />
    </vehicle>
    <person id="ped832" depart="832.00">
        <walk edges="C1D1 B1C1 B1B0 B0A0" />
    </person>
    <vehicle id="car595" type="car" depart="833.00" departLane="best" departSpeed="max">
        <route edges="bottom1B0 B0B1 B1C1 C1D1 D1D2 D2D3 D3C3" />
    </vehicle>
    <person id="ped833" depart="833.00">
        <walk edges="D3D2 C3D3" />
    </person>
    <person id="ped834" depart="834.00">
        <walk edges="B2B1 B3B2 B3A3" />
    </person>
    <vehicle id="car596" type="car" depart="834.40" departLane="best" departSpeed="max">
        <route edges="top1B3 B3C3 C3D3 D3D2 D2C2" />
    </vehicle>
    <vehicle id="bike149" type="bike_bicycle" depart="834.40" departLane="best" departSpeed="max">
        <route edges="top1B3 B3B2 B2B1 B1B0 B0A0 A0left0" />
    </vehicle>
    <person id="ped835" depart="835.00">
        <walk edges="right0D0 D0C0 C0B0 B0A0 A1A0 left1A1" />
    </person>
    <vehicle id="car597" type="car" depart="835.80" departLane="best" departSpeed="max">
        <route edges="bottom3D0 D0C0 C0B0 B0A0 A0A1 A1A2 A2A3" />
    </vehicle>
    <person id="ped836" depart="836.00">
        <walk edges="A3A2 B2A2 B1B2 B1C1" />
    </person>
    <person id="ped837" depart="837.00">
        <walk edges="D3D2 C2D2 C1C2" />
    </person>
    <vehicle id="car598" type="car" depart="837.20" departLane="best" departSpeed="max">
        <route edges="top2C3 C3C2 C2C1 C1B1 B1A1 A1left1" />
    </vehicle>
    <person id="ped838" depart="838.00">
        <walk edges="B0bottom1 B0B1 C1B1 D1C1 right1D1" />
    </person>
    <vehicle id="car599" type="car" depart="838.60" departLane="best" departSpeed="max">
        <route edges="left3A3 A3B3 B3C3 C3D3 D3D2 D2D1 D1D0 D0bottom3" />
    </vehicle>
    <person id="ped839" depart="839.00">
        <walk edges="B2B3 B3C3" />
    </person>
    <vehicle id="car600" type="car" depart="840.00" departLane="best" departSpeed="max">
        <route edges="left1A1 A1B1 B1C1 C1D1 D1right1" />
    </vehicle>
    <vehicle id="bus24" type="bus_bus" depart="840.00" departLane="best" departSpeed="max">
        <route edges="top3D3 D3D2 D2C2 C2C1" />
    </vehicle>
    <vehicle id="truck40" type="truck_truck" depart="840.00" departLane="best" departSpeed="max">
        <route edges="D1C1 C1C0 C0B0 B0B1" />
    </vehicle>
    <vehicle id="moto40" type="moto_motorcycle" depart="840.00" departLane="best" departSpeed="max">
        <route edges="top2C3 C3C2 C2C1 C1B1 B1B2" />
    </vehicle>
    <vehicle id="bike150" type="bike_bicycle" depart="840.00" departLane="best" departSpeed="max">
        <route edges="D1D0 D0C0 C0B0 B0B1 B1B2 B2B3 B3top1" />
    </vehicle>
    <person id="ped840" depart="840.00">
        <walk edges="right2D2 D1D2 D0D1 C0D0 B0C0 bottom1B0" />
    </person>
    <person id="ped841" depart="841.00">
        <walk edges="D0D1 D1D2 D2C2 C2B2 B2B3" />
    </person>
    <vehicle id="car601" type="car" depart="841.40" departLane="best" departSpeed="max">
        <route edges="left0A0 A0B0 B0C0 C0D0 D0D1 D1right1" />
    </vehicle>
    <person id="ped842" depart="842.00">
        <walk edges="C0bottom2 C1C0 C2C1 C2B2 B2A2 A2left2" />
    </person>
    <vehicle id="car602" type="car" depart="842.80" departLane="best" departSpeed="max">
        <route edges="left2A2 A2B2 B2C2 C2C1 C1C0" />
    </vehicle>
    <person id="ped843" depart="843.00">
        <walk edges="B0bottom1 C0B0 D0C0 D0D1" />
    </person>
    <person id="ped844" depart="844.00">
        <walk edges="B0B1 B1B2 B2A2 A2A3" />
    </person>
    <vehicle id="car603" type="car" depart="844.20" departLane="best" departSpeed="max">
        <route edges="left3A3 A3B3 B3C3 C3D3 D3D2 D2D1 D1D0 D0right0" />
    </vehicle>
    <person id="ped845" depart="845.00">
        <walk edges="C1C2 C1B1 B1A1 A1left1" />
    </person>
    <vehicle id="car604" type="car" depart="845.60" departLane="best" departSpeed="max">
        <route edges="bottom1B0 B0B1 B1B2 B2B3 B3C3 C3C2" />
    </vehicle>
    <vehicle id="bike151" type="bike_bicycle" depart="845.60" departLane="best" departSpeed="max">
        <route edges="top3D3 D3D2 D2C2 C2B2 B2A2 A2left2" />
    </vehicle>
    <person id="ped846" depart="846.00">
        <walk edges="B2B3 B3top1" />
    </person>
    <vehicle id="car605" type="car" depart="847.00" departLane="best" departSpeed="max">
        <route edges="bottom3D0 D0D1 D1D2 D2D3 D3C3 C3B3" />
    </vehicle>
    <person id="ped847" depart="847.00">
        <walk edges="D3D2 D2D1 C1D1 B1C1 B1B0" />
    </person>
    <person id="ped848" depart="848.00">
        <walk edges="B0bottom1 B0B1 B1B2 C2B2 D2C2 D2D3" />
    </person>
    <vehicle id="car606" type="car" depart="848.40" departLane="best" departSpeed="max">
        <route edges="bottom2C0 C0C1 C1D1 D1right1" />
    </vehicle>
    <person id="ped849" depart="849.00">
        <walk edges="D0right0 D0C0 C0B0 B0A0 A1A0" />
    </person>
    <vehicle id="car607" type="car" depart="849.80" departLane="best" departSpeed="max">
        <route edges="A3B3 B3B2 B2B1 B1B0 B0A0 A0left0" />
    </vehicle>
    <person id="ped850" depart="850.00">
        <walk edges="A2B2 B2C2 C1C2 C1D1" />
    </person>
    <person id="ped851" depart="851.00">
        <walk edges="top2C3 C3C2 C2C1 B1C1" />
    </person>
    <vehicle id="car608" type="car" depart="851.20" departLane="best" departSpeed="max">
        <route edges="bottom1B0 B0B1 B1B2 B2B3 B3top1" />
    </vehicle>
    <vehicle id="bike152" type="bike_bicycle" depart="851.20" departLane="best" departSpeed="max">
        <route edges="right3D3 D3C3 C3B3 B3A3 A3A2 A2left2" />
    </vehicle>
    <person id="ped852" depart="852.00">
        <walk edges="C1D1 C2C1 C3C2 C3B3 B3A3 A3top0" />
    </person>
    <vehicle id="car609" type="car" depart="852.60" departLane="best" departSpeed="max">
        <route edges="right1D1 D1D2 D2D3" />
    </vehicle>
    <person id="ped853" depart="853.00">
        <walk edges="C0C1 C1C2 C2B2 B3B2" />
    </person>
    <vehicle id="car610" type="car" depart="854.00" departLane="best" departSpeed="max">
        <route edges="top3D3 D3D2 D2D1 D1C1 C1B1 B1A1 A1left1" />
    </vehicle>
    <person id="ped854" depart="854.00">
        <walk edges="B3top1 C3B3 D3C3 D3top3" />
    </person>
    <person id="ped855" depart="855.00">
        <walk edges="B1B2 B2B3 C3B3 D3C3 top3D3" />
    </person>
    <vehicle id="car611" type="car" depart="855.40" departLane="best" departSpeed="max">
        <route edges="D3D2 D2D1 D1D0 D0C0 C0bottom2" />
    </vehicle>
    <person id="ped856" depart="856.00">
        <walk edges="A0bottom0 A0A1 A1A2 B2A2 C2B2 C2C3 C3D3" />
    </person>
    <vehicle id="car612" type="car" depart="856.80" departLane="best" departSpeed="max">
        <route edges="D1C1 C1B1 B1B2 B2B3 B3top1" />
    </vehicle>
    <vehicle id="bike153" type="bike_bicycle" depart="856.80" departLane="best" departSpeed="max">
        <route edges="B3C3 C3C2 C2C1 C1D1 D1D2" />
    </vehicle>
    <person id="ped857" depart="857.00">
        <walk edges="B1B2 B1B0 A0B0 A0bottom0" />
    </person>
    <person id="ped858" depart="858.00">
        <walk edges="B1C1 B0B1 A0B0" />
    </person>
    <vehicle id="car613" type="car" depart="858.20" departLane="best" departSpeed="max">
        <route edges="C2D2 D2D3 D3C3 C3B3 B3A3 A3left3" />
    </vehicle>
    <person id="ped859" depart="859.00">
        <walk edges="C3C2 D2C2 D1D2 D1right1" />
    </person>
    <vehicle id="car614" type="car" depart="859.60" departLane="best" departSpeed="max">
        <route edges="B0C0 C0C1 C1C2 C2C3 C3B3 B3A3 A3top0" />
    </vehicle>
    <person id="ped860" depart="860.00">
        <walk edges="D1D0 D0right0" />
    </person>
    <vehicle id="car615" type="car" depart="861.00" departLane="best" departSpeed="max">
        <route edges="bottom0A0 A0A1 A1B1 B1C1 C1C2 C2C3" />
    </vehicle>
    <vehicle id="truck41" type="truck_truck" depart="861.00" departLane="best" departSpeed="max">
        <route edges="bottom3D0 D0D1 D1D2 D2D3 D3C3" />
    </vehicle>
    <vehicle id="moto41" type="moto_motorcycle" depart="861.00" departLane="best" departSpeed="max">
        <route edges="left3A3 A3B3 B3B2 B2B1 B1C1 C1D1" />
    </vehicle>
    <person id="ped861" depart="861.00">
        <walk edges="D0C0 D1D0" />
    </person>
    <person id="ped862" depart="862.00">
        <walk edges="C3top2 B3C3" />
    </person>
    <vehicle id="car616" type="car" depart="862.40" departLane="best" departSpeed="max">
        <route edges="right1D1 D1C1 C1B1 B1B2 B2B3 B3top1" />
    </vehicle>
    <vehicle id="bike154" type="bike_bicycle" depart="862.40" departLane="best" departSpeed="max">
        <route edges="C0C1 C1C2 C2C3 C3B3 B3A3 A3A2" />
    </vehicle>
    <person id="ped863" depart="863.00">
        <walk edges="left3A3 A3B3 B3C3 C2C3" />
    </person>
    <vehicle id="car617" type="car" depart="863.80" departLane="best" departSpeed="max">
        <route edges="bottom3D0 D0D1 D1D2 D2D3 D3C3 C3B3 B3top1" />
    </vehicle>
    <person id="ped864" depart="864.00">
        <walk edges="C3B3 C3D3 D2D3" />
    </person>
    <person id="ped865" depart="865.00">
        <walk edges="C3B3 C3D3 D2D3 D1D2 D1right1" />
    </person>
    <vehicle id="car618" type="car" depart="865.20" departLane="best" departSpeed="max">
        <route edges="D0D1 D1C1 C1B1 B1A1 A1A0 A0bottom0" />
    </vehicle>
    <person id="ped866" depart="866.00">
        <walk edges="C3C2 C2B2" />
    </person>
    <vehicle id="car619" type="car" depart="866.60" departLane="best" departSpeed="max">
        <route edges="top2C3 C3C2 C2C1 C1C0 C0B0" />
    </vehicle>
    <person id="ped867" depart="867.00">
        <walk edges="D3D2 D1D2 D0D1 bottom3D0" />
    </person>
    <vehicle id="car620" type="car" depart="868.00" departLane="best" departSpeed="max">
        <route edges="top3D3 D3D2 D2C2 C2B2 B2A2 A2left2" />
    </vehicle>
    <vehicle id="bike155" type="bike_bicycle" depart="868.00" departLane="best" departSpeed="max">
        <route edges="B2B1 B1C1 C1C2 C2C3 C3B3 B3A3" />
    </vehicle>
    <person id="ped868" depart="868.00">
        <walk edges="D2right2 D2C2 C2B2 B2A2 A3A2" />
    </person>
    <person id="ped869" depart="869.00">
        <walk edges="right3D3 D3C3 C3B3 B3A3" />
    </person>
    <vehicle id="car621" type="car" depart="869.40" departLane="best" departSpeed="max">
        <route edges="D2D3 D3C3 C3B3 B3A3 A3A2 A2A1 A1A0 A0bottom0" />
    </vehicle>
    <person id="ped870" depart="870.00">
        <walk edges="C2D2 D1D2 D0D1 D0right0" />
    </person>
    <vehicle id="car622" type="car" depart="870.80" departLane="best" departSpeed="max">
        <route edges="bottom3D0 D0D1 D1D2 D2right2" />
    </vehicle>
    <person id="ped871" depart="871.00">
        <walk edges="B3top1 C3B3 C2C3 C1C2 C0C1" />
    </person>
    <person id="ped872" depart="872.00">
        <walk edges="left3A3 B3A3 B3top1" />
    </person>
    <vehicle id="car623" type="car" depart="872.20" departLane="best" departSpeed="max">
        <route edges="left0A0 A0B0 B0C0 C0D0 D0D1 D1D2 D2C2" />
    </vehicle>
    <person id="ped873" depart="873.00">
        <walk edges="A3left3 A3B3 B3C3 C2C3 C1C2 C1D1" />
    </person>
    <vehicle id="car624" type="car" depart="873.60" departLane="best" departSpeed="max">
        <route edges="bottom1B0 B0B1 B1B2 B2C2 C2D2 D2right2" />
    </vehicle>
    <vehicle id="bike156" type="bike_bicycle" depart="873.60" departLane="best" departSpeed="max">
        <route edges="A2B2 B2C2 C2C3 C3D3 D3D2" />
    </vehicle>
    <person id="ped874" depart="874.00">
        <walk edges="top0A3 B3A3 C3B3 C2C3 C2D2" />
    </person>
    <vehicle id="car625" type="car" depart="875.00" departLane="best" departSpeed="max">
        <route edges="D3C3 C3B3 B3B2 B2B1 B1C1" />
    </vehicle>
    <vehicle id="bus25" type="bus_bus" depart="875.00" departLane="best" departSpeed="max">
        <route edges="B0A0 A0A1 A1left1" />
    </vehicle>
    <person id="ped875" depart="875.00">
        <walk edges="D0D1 D0C0 C0C1" />
    </person>
    <person id="ped876" depart="876.00">
        <walk edges="D3C3 C3B3 B3A3 top0A3" />
    </person>
    <vehicle id="car626" type="car" depart="876.40" departLane="best" departSpeed="max">
        <route edges="left0A0 A0A1 A1A2 A2left2" />
    </vehicle>
    <person id="ped877" depart="877.00">
        <walk edges="B3C3 B2B3 B1B2 B0B1 bottom1B0" />
    </person>
    <vehicle id="car627" type="car" depart="877.80" departLane="best" departSpeed="max">
        <route edges="left3A3 A3A2 A2A1 A1left1" />
    </vehicle>
    <person id="ped878" depart="878.00">
        <walk edges="B3top1 B3B2 B2B1 A1B1 A1A0" />
    </person>
    <person id="ped879" depart="879.00">
        <walk edges="D3D2 D2D1 C1D1 B1C1 A1B1 A1A0 A0left0" />
    </person>
    <vehicle id="car628" type="car" depart="879.20" departLane="best" departSpeed="max">
        <route edges="top3D3 D3D2 D2D1 D1C1 C1B1 B1B2" />
    </vehicle>
    <vehicle id="bike157" type="bike_bicycle" depart="879.20" departLane="best" departSpeed="max">
        <route edges="C2B2 B2B1 B1B0" />
    </vehicle>
    <person id="ped880" depart="880.00">
        <walk edges="B3C3 C3C2 C2C1 C1C0 C0bottom2" />
    </person>
    <vehicle id="car629" type="car" depart="880.60" departLane="best" departSpeed="max">
        <route edges="right2D2 D2C2 C2B2 B2B1 B1B0 B0bottom1" />
    </vehicle>
    <person id="ped881" depart="881.00">
        <walk edges="A0bottom0 A1A0 A2A1 left2A2" />
    </person>
    <vehicle id="car630" type="car" depart="882.00" departLane="best" departSpeed="max">
        <route edges="top2C3 C3C2 C2C1 C1C0 C0D0 D0right0" />
    </vehicle>
    <vehicle id="truck42" type="truck_truck" depart="882.00" departLane="best" departSpeed="max">
        <route edges="B0A0 A0A1 A1A2 A2B2 B2C2 C2D2 D2D3 D3C3" />
    </vehicle>
    <vehicle id="moto42" type="moto_motorcycle" depart="882.00" departLane="best" departSpeed="max">
        <route edges="top0A3 A3B3 B3C3 C3C2" />
    </vehicle>
    <person id="ped882" depart="882.00">
        <walk edges="D1D0 D2D1 D2C2 C3C2 B3C3" />
    </person>
    <person id="ped883" depart="883.00">
        <walk edges="A0B0 B0B1 B1C1" />
    </person>
    <vehicle id="car631" type="car" depart="883.40" departLane="best" departSpeed="max">
        <route edges="bottom3D0 D0C0 C0B0 B0A0 A0bottom0" />
    </vehicle>
    <person id="ped884" depart="884.00">
        <walk edges="C2C3 D2C2" />
    </person>
    <vehicle id="car632" type="car" depart="884.80" departLane="best" departSpeed="max">
        <route edges="B2A2 A2A1 A1A0 A0B0 B0C0" />
    </vehicle>
    <vehicle id="bike158" type="bike_bicycle" depart="884.80" departLane="best" departSpeed="max">
        <route edges="D3C3 C3C2 C2C1 C1B1" />
    </vehicle>
    <person id="ped885" depart="885.00">
        <walk edges="D2D1 C1D1 C0C1" />
    </person>
    <person id="ped886" depart="886.00">
        <walk edges="D0right0 D1D0 D1C1 C1B1 B1A1" />
    </person>
    <vehicle id="car633" type="car" depart="886.20" departLane="best" departSpeed="max">
        <route edges="bottom2C0 C0C1 C1B1 B1B2 B2B3 B3C3" />
    </vehicle>
    <person id="ped887" depart="887.00">
        <walk edges="B3C3 B2B3 B1B2 A1B1 A1A0" />
    </person>
    <vehicle id="car634" type="car" depart="887.60" departLane="best" departSpeed="max">
        <route edges="left1A1 A1B1 B1B0 B0C0 C0C1" />
    </vehicle>
    <person id="ped888" depart="888.00">
        <walk edges="B2C2 D2C2 D3D2" />
    </person>
    <vehicle id="car635" type="car" depart="889.00" departLane="best" departSpeed="max">
        <route edges="D1D0 D0C0 C0C1 C1C2 C2C3" />
    </vehicle>
    <person id="ped889" depart="889.00">
        <walk edges="right3D3 D2D3 D1D2 D0D1 C0D0" />
    </person>
    <person id="ped890" depart="890.00">
        <walk edges="D1C1 C1C2 C2B2 B3B2 A3B3" />
    </person>
    <vehicle id="car636" type="car" depart="890.40" departLane="best" departSpeed="max">
        <route edges="B2C2 C2D2 D2D3 D3top3" />
    </vehicle>
    <vehicle id="bike159" type="bike_bicycle" depart="890.40" departLane="best" departSpeed="max">
        <route edges="B2A2 A2A3 A3B3 B3C3 C3D3 D3top3" />
    </vehicle>
    <person id="ped891" depart="891.00">
        <walk edges="D2C2 D3D2" />
    </person>
    <vehicle id="car637" type="car" depart="891.80" departLane="best" departSpeed="max">
        <route edges="right1D1 D1C1 C1B1 B1A1 A1A2 A2A3 A3top0" />
    </vehicle>
    <person id="ped892" depart="892.00">
        <walk edges="D1right1 D2D1" />
    </person>
    <person id="ped893" depart="893.00">
        <walk edges="D2D3 D2D1 D1D0 C0D0 B0C0" />
    </person>
    <vehicle id="car638" type="car" depart="893.20" departLane="best" departSpeed="max">
        <route edges="left0A0 A0B0 B0C0 C0D0 D0bottom3" />
    </vehicle>
    <person id="ped894" depart="894.00">
        <walk edges="top1B3 B3B2 A2B2 A2A1" />
    </person>
    <vehicle id="car639" type="car" depart="894.60" departLane="best" departSpeed="max">
        <route edges="top3D3 D3D2 D2D1 D1C1 C1C2" />
    </vehicle>
    <person id="ped895" depart="895.00">
        <walk edges="B2A2 B3B2 C3B3" />
    </person>
    <vehicle id="car640" type="car" depart="896.00" departLane="best" departSpeed="max">
        <route edges="right2D2 D2D1 D1D0 D0bottom3" />
    </vehicle>
    <vehicle id="bike160" type="bike_bicycle" depart="896.00" departLane="best" departSpeed="max">
        <route edges="D1D2 D2C2 C2B2 B2B1 B1B0" />
    </vehicle>
    <person id="ped896" depart="896.00">
        <walk edges="A1A2 B1A1 C1B1 C1C2" />
    </person>
    <person id="ped897" depart="897.00">
        <walk edges="C2C3 B3C3" />
    </person>
    <vehicle id="car641" type="car" depart="897.40" departLane="best" departSpeed="max">
        <route edges="right0D0 D0C0 C0B0 B0A0 A0bottom0" />
    </vehicle>
    <person id="ped898" depart="898.00">
        <walk edges="C2B2 B2B3 B3A3 A3top0" />
    </person>
    <vehicle id="car642" type="car" depart="898.80" departLane="best" departSpeed="max">
        <route edges="bottom2C0 C0C1 C1C2 C2C3 C3D3 D3top3" />
    </vehicle>
    <person id="ped899" depart="899.00">
        <walk edges="C3C2 top2C3" />
    </person>
    <person id="ped900" depart="900.00">
        <walk edges="top1B3 C3B3 C2C3 C1C2" />
    </person>
    <vehicle id="car643" type="car" depart="900.20" departLane="best" departSpeed="max">
        <route edges="right2D2 D2D1 D1D0 D0right0" />
    </vehicle>
    <person id="ped901" depart="901.00">
        <walk edges="right0D0 D0D1 D1D2 D2D3 D3C3 C3B3 B3top1" />
    </person>
    <vehicle id="car644" type="car" depart="901.60" departLane="best" departSpeed="max">
        <route edges="left1A1 A1B1 B1C1 C1D1 D1D0 D0bottom3" />
    </vehicle>
    <vehicle id="bike161" type="bike_bicycle" depart="901.60" departLane="best" departSpeed="max">
        <route edges="top3D3 D3C3 C3C2" />
    </vehicle>
    <person id="ped902" depart="902.00">
        <walk edges="C2D2 C3C2 C3B3 B3top1" />
    </person>
    <vehicle id="car645" type="car" depart="903.00" departLane="best" departSpeed="max">
        <route edges="left1A1 A1A2 A2A3" />
    </vehicle>
    <vehicle id="truck43" type="truck_truck" depart="903.00" departLane="best" departSpeed="max">
        <route edges="right2D2 D2C2 C2C1 C1B1 B1A1" />
    </vehicle>
    <vehicle id="moto43" type="moto_motorcycle" depart="903.00" departLane="best" departSpeed="max">
        <route edges="C1C0 C0B0 B0A0 A0bottom0" />
    </vehicle>
    <person id="ped903" depart="903.00">
        <walk edges="A1left1 A0A1" />
    </person>
    <person id="ped904" depart="904.00">
        <walk edges="A0A1 B0A0 B1B0" />
    </person>
    <vehicle id="car646" type="car" depart="904.40" departLane="best" departSpeed="max">
        <route edges="left2A2 A2B2 B2C2 C2D2" />
    </vehicle>
    <person id="ped905" depart="905.00">
        <walk edges="bottom0A0 A0B0 B0C0 C0bottom2" />
    </person>
    <vehicle id="car647" type="car" depart="905.80" departLane="best" departSpeed="max">
        <route edges="right3D3 D3C3 C3B3 B3A3 A3A2 A2A1 A1left1" />
    </vehicle>
    <person id="ped906" depart="906.00">
        <walk edges="C1C0 B0C0 B0bottom1" />
    </person>
    <person id="ped907" depart="907.00">
        <walk edges="bottom0A0 left0A0" />
    </person>
    <vehicle id="car648" type="car" depart="907.20" departLane="best" departSpeed="max">
        <route edges="left3A3 A3A2 A2A1 A1A0 A0bottom0" />
    </vehicle>
    <vehicle id="bike162" type="bike_bicycle" depart="907.20" departLane="best" departSpeed="max">
        <route edges="B1B0 B0C0 C0D0 D0D1 D1D2" />
    </vehicle>
    <person id="ped908" depart="908.00">
        <walk edges="bottom2C0 C0B0 B0A0 A0A1" />
    </person>
    <vehicle id="car649" type="car" depart="908.60" departLane="best" departSpeed="max">
        <route edges="top2C3 C3C2 C2B2 B2A2 A2A1 A1B1" />
    </vehicle>
    <person id="ped909" depart="909.00">
        <walk edges="top1B3 B2B3 B1B2 B0B1 B0C0 C0bottom2" />
    </person>
    <vehicle id="car650" type="car" depart="910.00" departLane="best" departSpeed="max">
        <route edges="B2B3 B3C3 C3D3 D3D2 D2D1 D1D0 D0C0" />
    </vehicle>
    <vehicle id="bus26" type="bus_bus" depart="910.00" departLane="best" departSpeed="max">
        <route edges="B0B1 B1B2 B2B3 B3C3 C3top2" />
    </vehicle>
    <person id="ped910" depart="910.00">
        <walk edges="B3top1 B3B2 A2B2 left2A2" />
    </person>
    <person id="ped911" depart="911.00">
        <walk edges="top1B3 B3A3 top0A3" />
    </person>
    <vehicle id="car651" type="car" depart="911.40" departLane="best" departSpeed="max">
        <route edges="bottom0A0 A0B0 B0C0 C0D0 D0right0" />
    </vehicle>
    <person id="ped912" depart="912.00">
        <walk edges="B2B1 B3B2" />
    </person>
    <vehicle id="car652" type="car" depart="912.80" departLane="best" departSpeed="max">
        <route edges="top1B3 B3B2 B2C2 C2D2 D2right2" />
    </vehicle>
    <vehicle id="bike163" type="bike_bicycle" depart="912.80" departLane="best" departSpeed="max">
        <route edges="C2C1 C1B1 B1A1 A1A2 A2A3 A3top0" />
    </vehicle>
    <person id="ped913" depart="913.00">
        <walk edges="D3C3 C3B3 B3A3" />
    </person>
    <person id="ped914" depart="914.00">
        <walk edges="B2B3 C2B2 D2C2 D2D3" />
    </person>
    <vehicle id="car653" type="car" depart="914.20" departLane="best" departSpeed="max">
        <route edges="right1D1 D1C1 C1B1 B1A1 A1A0 A0left0" />
    </vehicle>
    <person id="ped915" depart="915.00">
        <walk edges="D2C2 C1C2 C1C0 C0B0" />
    </person>
    <vehicle id="car654" type="car" depart="915.60" departLane="best" departSpeed="max">
        <route edges="D1D0 D0C0 C0C1 C1C2 C2C3 C3top2" />
    </vehicle>
    <person id="ped916" depart="916.00">
        <walk edges="bottom0A0 A0A1 A1A2 A2A3 A3top0" />
    </person>
    <vehicle id="car655" type="car" depart="917.00" departLane="best" departSpeed="max">
        <route edges="bottom3D0 D0C0 C0B0 B0A0" />
    </vehicle>
    <person id="ped917" depart="917.00">
        <walk edges="D2right2 D1D2 D0D1 C0D0 bottom2C0" />
    </person>
    <person id="ped918" depart="918.00">
        <walk edges="A1A0 A1A2 A2A3 B3A3 C3B3 D3C3 right3D3" />
    </person>
    <vehicle id="car656" type="car" depart="918.40" departLane="best" departSpeed="max">
        <route edges="D2C2 C2B2 B2B1 B1B0 B0bottom1" />
    </vehicle>
    <vehicle id="bike164" type="bike_bicycle" depart="918.40" departLane="best" departSpeed="max">
        <route edges="A3A2 A2A1 A1B1 B1C1 C1D1 D1D2" />
    </vehicle>
    <person id="ped919" depart="919.00">
        <walk edges="A3B3 A2A3 A1A2 A1B1" />
    </person>
    <vehicle id="car657" type="car" depart="919.80" departLane="best" departSpeed="max">
        <route edges="right2D2 D2D1 D1D0 D0bottom3" />
    </vehicle>
    <person id="ped920" depart="920.00">
        <walk edges="C1C0 B1C1 A1B1 A1A0" />
    </person>
    <person id="ped921" depart="921.00">
        <walk edges="A1A0 B1A1 B1B2" />
    </person>
    <vehicle id="car658" type="car" depart="921.20" departLane="best" departSpeed="max">
        <route edges="left2A2 A2B2 B2C2 C2D2 D2D1 D1D0 D0C0" />
    </vehicle>
    <person id="ped922" depart="922.00">
        <walk edges="bottom0A0 B0A0 C0B0 C1C0" />
    </person>
    <vehicle id="car659" type="car" depart="922.60" departLane="best" departSpeed="max">
        <route edges="C2B2 B2B1 B1C1 C1C0 C0bottom2" />
    </vehicle>
    <person id="ped923" depart="923.00">
        <walk edges="D1D2 D2C2 C3C2 B3C3" />
    </person>
    <vehicle id="car660" type="car" depart="924.00" departLane="best" departSpeed="max">
        <route edges="C1C0 C0D0 D0D1 D1D2 D2D3 D3top3" />
    </vehicle>
    <vehicle id="truck44" type="truck_truck" depart="924.00" departLane="best" departSpeed="max">
        <route edges="top3D3 D3D2 D2D1 D1D0 D0right0" />
    </vehicle>
    <vehicle id="moto44" type="moto_motorcycle" depart="924.00" departLane="best" departSpeed="max">
        <route edges="left2A2 A2B2 B2B1 B1B0 B0bottom1" />
    </vehicle>
    <vehicle id="bike165" type="bike_bicycle" depart="924.00" departLane="best" departSpeed="max">
        <route edges="A3B3 B3C3 C3C2" />
    </vehicle>
    <person id="ped924" depart="924.00">
        <walk edges="D1C1 B1C1 A1B1" />
    </person>
    <person id="ped925" depart="925.00">
        <walk edges="left3A3 A3B3 B3C3 C2C3 C2D2 D2D1" />
    </person>
    <vehicle id="car661" type="car" depart="925.40" departLane="best" departSpeed="max">
        <route edges="D0C0 C0B0 B0A0 A0A1 A1A2 A2A3 A3top0" />
    </vehicle>
    <person id="ped926" depart="926.00">
        <walk edges="C0D0 C1C0 C2C1 C3C2" />
    </person>
    <vehicle id="car662" type="car" depart="926.80" departLane="best" departSpeed="max">
        <route edges="D1C1 C1B1 B1B0 B0bottom1" />
    </vehicle>
    <person id="ped927" depart="927.00">
        <walk edges="B0C0 B1B0 B2B1 B2A2" />
    </person>
    <person id="ped928" depart="928.00">
        <walk edges="A2A3 B2A2 C2B2 C1C2" />
    </person>
    <vehicle id="car663" type="car" depart="928.20" departLane="best" departSpeed="max">
        <route edges="top2C3 C3C2 C2D2 D2D1 D1D0" />
    </vehicle>
    <person id="ped929" depart="929.00">
        <walk edges="A1A2 B1A1 C1B1 C2C1" />
    </person>
    <vehicle id="car664" type="car" depart="929.60" departLane="best" departSpeed="max">
        <route edges="C3B3 B3A3 A3A2 A2A1 A1left1" />
    </vehicle>
    <vehicle id="bike166" type="bike_bicycle" depart="929.60" departLane="best" departSpeed="max">
        <route edges="C2B2 B2B3 B3A3 A3A2" />
    </vehicle>
    <person id="ped930" depart="930.00">
        <walk edges="right1D1 D1D2 D2D3 D3C3 C3B3 B3top1" />
    </person>
    <vehicle id="car665" type="car" depart="931.00" departLane="best" departSpeed="max">
        <route edges="left3A3 A3B3 B3B2 B2B1 B1A1" />
    </vehicle>
    <person id="ped931" depart="931.00">
        <walk edges="C2C3 D3C3 top3D3" />
    </person>
    <person id="ped932" depart="932.00">
        <walk edges="B0A0 B1B0 B1A1" />
    </person>
    <vehicle id="car666" type="car" depart="932.40" departLane="best" departSpeed="max">
        <route edges="top3D3 D3D2 D2D1 D1right1" />
    </vehicle>
    <person id="ped933" depart="933.00">
        <walk edges="right0D0 D0C0 C0B0 B0A0 A0left0" />
    </person>
    <vehicle id="car667" type="car" depart="933.80" departLane="best" departSpeed="max">
        <route edges="top2C3 C3C2 C2C1 C1D1 D1D2" />
    </vehicle>
    <person id="ped934" depart="934.00">
        <walk edges="D0C0 C0C1 C1B1 B1B2" />
    </person>
    <person id="ped935" depart="935.00">
        <walk edges="D0right0 D1D0 D1C1 C2C1" />
    </person>
    <vehicle id="car668" type="car" depart="935.20" departLane="best" departSpeed="max">
        <route edges="C3D3 D3D2 D2C2 C2B2 B2A2 A2A3 A3top0" />
    </vehicle>
    <vehicle id="bike167" type="bike_bicycle" depart="935.20" departLane="best" departSpeed="max">
        <route edges="C2B2 B2A2 A2A1 A1A0 A0B0" />
    </vehicle>
    <person id="ped936" depart="936.00">
        <walk edges="top2C3 C3C2 C2C1 B1C1 A1B1 left1A1" />
    </person>
    <vehicle id="car669" type="car" depart="936.60" departLane="best" departSpeed="max">
        <route edges="right0D0 D0C0 C0B0 B0bottom1" />
    </vehicle>
    <person id="ped937" depart="937.00">
        <walk edges="A3B3 B3C3 C2C3 C1C2 C0C1" />
    </person>
    <vehicle id="car670" type="car" depart="938.00" departLane="best" departSpeed="max">
        <route edges="bottom1B0 B0B1 B1B2 B2B3 B3A3 A3left3" />
    </vehicle>
    <person id="ped938" depart="938.00">
        <walk edges="B2B1 B3B2 B3A3 A3left3" />
    </person>
    <person id="ped939" depart="939.00">
        <walk edges="B1A1 A0A1 left0A0" />
    </person>
    <vehicle id="car671" type="car" depart="939.40" departLane="best" departSpeed="max">
        <route edges="bottom2C0 C0C1 C1C2 C2B2 B2A2 A2left2" />
    </vehicle>
    <person id="ped940" depart="940.00">
        <walk edges="A3A2 A2B2" />
    </person>
    <vehicle id="car672" type="car" depart="940.80" departLane="best" departSpeed="max">
        <route edges="left0A0 A0B0 B0C0 C0D0 D0D1 D1D2 D2D3 D3right3" />
    </vehicle>
    <vehicle id="bike168" type="bike_bicycle" depart="940.80" departLane="best" departSpeed="max">
        <route edges="C1C2 C2B2 B2A2 A2A1 A1A0 A0B0" />
    </vehicle>
    <person id="ped941" depart="941.00">
        <walk edges="A3top0 B3A3 C3B3 C3D3 D3D2" />
    </person>
    <person id="ped942" depart="942.00">
        <walk edges="left3A3 B3A3 C3B3" />
    </person>
    <vehicle id="car673" type="car" depart="942.20" departLane="best" departSpeed="max">
        <route edges="right0D0 D0C0 C0B0 B0A0 A0A1 A1left1" />
    </vehicle>
    <person id="ped943" depart="943.00">
        <walk edges="C0D0 C0B0 B1B0" />
    </person>
    <vehicle id="car674" type="car" depart="943.60" departLane="best" departSpeed="max">
        <route edges="left2A2 A2B2 B2C2 C2C1 C1D1" />
    </vehicle>
    <person id="ped944" depart="944.00">
        <walk edges="left2A2 A2B2 B1B2 B1C1" />
    </person>
    <vehicle id="car675" type="car" depart="945.00" departLane="best" departSpeed="max">
        <route edges="bottom3D0 D0D1 D1D2 D2D3 D3C3 C3C2" />
    </vehicle>
    <vehicle id="bus27" type="bus_bus" depart="945.00" departLane="best" departSpeed="max">
        <route edges="B2B3 B3C3 C3D3 D3D2 D2D1 D1right1" />
    </vehicle>
    <vehicle id="truck45" type="truck_truck" depart="945.00" departLane="best" departSpeed="max">
        <route edges="left3A3 A3B3 B3B2" />
    </vehicle>
    <vehicle id="moto45" type="moto_motorcycle" depart="945.00" departLane="best" departSpeed="max">
        <route edges="left3A3 A3B3 B3C3 C3D3 D3D2 D2D1 D1right1" />
    </vehicle>
    <person id="ped945" depart="945.00">
        <walk edges="C1C0 B1C1 A1B1 A1A0" />
    </person>
    <person id="ped946" depart="946.00">
        <walk edges="bottom1B0 B0A0 A0A1" />
    </person>
    <vehicle id="car676" type="car" depart="946.40" departLane="best" departSpeed="max">
        <route edges="right0D0 D0C0 C0B0 B0B1 B1A1 A1A0" />
    </vehicle>
    <vehicle id="bike169" type="bike_bicycle" depart="946.40" departLane="best" departSpeed="max">
        <route edges="C0D0 D0D1 D1C1 C1B1 B1A1 A1A0 A0B0" />
    </vehicle>
    <person id="ped947" depart="947.00">
        <walk edges="A0B0 B1B0 B2B1 C2B2 C2C3" />
    </person>
    <vehicle id="car677" type="car" depart="947.80" departLane="best" departSpeed="max">
        <route edges="right2D2 D2D1 D1D0 D0C0 C0B0 B0A0 A0A1" />
    </vehicle>
    <person id="ped948" depart="948.00">
        <walk edges="D3C3 B3C3 A3B3" />
    </person>
    <person id="ped949" depart="949.00">
        <walk edges="B1C1 B2B1 B2A2 A3A2 left3A3" />
    </person>
    <vehicle id="car678" type="car" depart="949.20" departLane="best" departSpeed="max">
        <route edges="left0A0 A0B0 B0C0 C0D0 D0D1 D1D2 D2D3 D3right3" />
    </vehicle>
    <person id="ped950" depart="950.00">
        <walk edges="D2D3 D2D1 C1D1 C0C1" />
    </person>
    <vehicle id="car679" type="car" depart="950.60" departLane="best" departSpeed="max">
        <route edges="bottom0A0 A0A1 A1A2 A2A3 A3B3 B3C3 C3D3 D3right3" />
    </vehicle>
    <person id="ped951" depart="951.00">
        <walk edges="C1B1 C2C1 C3C2 D3C3" />
    </person>
    <vehicle id="car680" type="car" depart="952.00" departLane="best" departSpeed="max">
        <route edges="C0C1 C1C2 C2C3 C3D3 D3top3" />
    </vehicle>
    <vehicle id="bike170" type="bike_bicycle" depart="952.00" departLane="best" departSpeed="max">
        <route edges="left1A1 A1B1 B1C1 C1D1 D1D0 D0C0" />
    </vehicle>
    <person id="ped952" depart="952.00">
        <walk edges="D0C0 C0C1 C1B1 B1A1 A2A1 left2A2" />
    </person>
    <person id="ped953" depart="953.00">
        <walk edges="B0B1 B0A0 A1A0" />
    </person>
    <vehicle id="car681" type="car" depart="953.40" departLane="best" departSpeed="max">
        <route edges="D1D0 D0C0 C0C1 C1C2 C2C3 C3D3" />
    </vehicle>
    <person id="ped954" depart="954.00">
        <walk edges="A0A1 A1A2 B2A2 C2B2 D2C2 right2D2" />
    </person>
    <vehicle id="car682" type="car" depart="954.80" departLane="best" departSpeed="max">
        <route edges="top1B3 B3B2 B2B1 B1B0 B0A0 A0left0" />
    </vehicle>
    <person id="ped955" depart="955.00">
        <walk edges="A1A0 A1B1 B1C1 C1D1 D1D0" />
    </person>
    <person id="ped956" depart="956.00">
        <walk edges="D3top3 D3D2 D2D1 D1D0" />
    </person>
    <vehicle id="car683" type="car" depart="956.20" departLane="best" departSpeed="max">
        <route edges="left1A1 A1B1 B1C1 C1C0 C0bottom2" />
    </vehicle>
    <person id="ped957" depart="957.00">
        <walk edges="A1left1 A1A2 A2B2" />
    </person>
    <vehicle id="car684" type="car" depart="957.60" departLane="best" departSpeed="max">
        <route edges="right0D0 D0D1 D1D2 D2D3 D3right3" />
    </vehicle>
    <vehicle id="bike171" type="bike_bicycle" depart="957.60" departLane="best" departSpeed="max">
        <route edges="A3A2 A2B2 B2B3 B3C3 C3D3 D3D2" />
    </vehicle>
    <person id="ped958" depart="958.00">
        <walk edges="A0bottom0 B0A0 C0B0 C1C0" />
    </person>
    <vehicle id="car685" type="car" depart="959.00" departLane="best" departSpeed="max">
        <route edges="top0A3 A3A2 A2B2" />
    </vehicle>
    <person id="ped959" depart="959.00">
        <walk edges="B0bottom1 C0B0 C1C0" />
    </person>
    <person id="ped960" depart="960.00">
        <walk edges="D2D3 D2C2 C2B2 B3B2" />
    </person>
    <vehicle id="car686" type="car" depart="960.40" departLane="best" departSpeed="max">
        <route edges="top1B3 B3C3 C3D3 D3top3" />
    </vehicle>
    <person id="ped961" depart="961.00">
        <walk edges="D1D0 D2D1 D2C2 C2B2 B2A2 A3A2 left3A3" />
    </person>
    <vehicle id="car687" type="car" depart="961.80" departLane="best" departSpeed="max">
        <route edges="bottom0A0 A0A1 A1A2 A2A3 A3B3 B3top1" />
    </vehicle>
    <person id="ped962" depart="962.00">
        <walk edges="C0C1 C1C2 C2D2" />
    </person>
    <person id="ped963" depart="963.00">
        <walk edges="A2A3 B2A2 B2B3" />
    </person>
    <vehicle id="car688" type="car" depart="963.20" departLane="best" departSpeed="max">
        <route edges="top2C3 C3C2 C2D2 D2right2" />
    </vehicle>
    <vehicle id="bike172" type="bike_bicycle" depart="963.20" departLane="best" departSpeed="max">
        <route edges="left0A0 A0A1 A1A2 A2left2" />
    </vehicle>
    <person id="ped964" depart="964.00">
        <walk edges="top3D3 C3D3 C3C2" />
    </person>
    <vehicle id="car689" type="car" depart="964.60" departLane="best" departSpeed="max">
        <route edges="B1A1 A1A2 A2A3 A3B3 B3C3 C3D3 D3top3" />
    </vehicle>
    <person id="ped965" depart="965.00">
        <walk edges="C2C3 B2C2 B2B1" />
    </person>
    <vehicle id="car690" type="car" depart="966.00" departLane="best" departSpeed="max">
        <route edges="left0A0 A0B0 B0B1 B1B2 B2B3 B3top1" />
    </vehicle>
    <vehicle id="truck46" type="truck_truck" depart="966.00" departLane="best" departSpeed="max">
        <route edges="right1D1 D1C1 C1C0 C0B0 B0A0 A0A1" />
    </vehicle>
    <vehicle id="moto46" type="moto_motorcycle" depart="966.00" departLane="best" departSpeed="max">
        <route edges="top2C3 C3C2 C2C1 C1D1 D1D2" />
    </vehicle>
    <person id="ped966" depart="966.00">
        <walk edges="C1C0 C1D1 D1D0" />
    </person>
    <person id="ped967" depart="967.00">
        <walk edges="A3top0 B3A3 C3B3 D3C3 D2D3 D1D2 D0D1 bottom3D0" />
    </person>
    <vehicle id="car691" type="car" depart="967.40" departLane="best" departSpeed="max">
        <route edges="bottom2C0 C0C1 C1C2 C2B2 B2A2 A2left2" />
    </vehicle>
    <person id="ped968" depart="968.00">
        <walk edges="top2C3 C3C2 B2C2 A2B2 A1A2" />
    </person>
    <vehicle id="car692" type="car" depart="968.80" departLane="best" departSpeed="max">
        <route edges="bottom2C0 C0C1 C1C2 C2C3 C3B3 B3A3 A3left3" />
    </vehicle>
    <vehicle id="bike173" type="bike_bicycle" depart="968.80" departLane="best" departSpeed="max">
        <route edges="C1D1 D1D2 D2C2 C2C1 C1C0" />
    </vehicle>
    <person id="ped969" depart="969.00">
        <walk edges="B0bottom1 B0B1 B1B2 C2B2 C3C2" />
    </person>
    <person id="ped970" depart="970.00">
        <walk edges="B1B2 C2B2 D2C2 D3D2" />
    </person>
    <vehicle id="car693" type="car" depart="970.20" departLane="best" departSpeed="max">
        <route edges="B3C3 C3D3 D3D2 D2D1 D1D0 D0bottom3" />
    </vehicle>
    <person id="ped971" depart="971.00">
        <walk edges="D1right1 C1D1 B1C1 B0B1" />
    </person>
    <vehicle id="car694" type="car" depart="971.60" departLane="best" departSpeed="max">
        <route edges="right2D2 D2C2 C2C1 C1B1" />
    </vehicle>
    <person id="ped972" depart="972.00">
        <walk edges="left2A2 A2B2 B1B2 C1B1" />
    </person>
    <vehicle id="car695" type="car" depart="973.00" departLane="best" departSpeed="max">
        <route edges="right1D1 D1C1 C1B1 B1A1 A1A2 A2B2" />
    </vehicle>
    <person id="ped973" depart="973.00">
        <walk edges="B2B1 C1B1 C0C1 D0C0" />
    </person>
    <person id="ped974" depart="974.00">
        <walk edges="C2C1 D2C2 right2D2" />
    </person>
    <vehicle id="car696" type="car" depart="974.40" departLane="best" departSpeed="max">
        <route edges="top0A3 A3A2 A2B2 B2C2 C2D2 D2right2" />
    </vehicle>
    <vehicle id="bike174" type="bike_bicycle" depart="974.40" departLane="best" departSpeed="max">
        <route edges="right0D0 D0C0 C0B0 B0A0 A0A1 A1A2 A2B2" />
    </vehicle>
    <person id="ped975" depart="975.00">
        <walk edges="D1right1 D2D1 D2C2 C2B2 B3B2" />
    </person>
    <vehicle id="car697" type="car" depart="975.80" departLane="best" departSpeed="max">
        <route edges="right3D3 D3D2 D2D1 D1D0 D0C0 C0C1" />
    </vehicle>
    <person id="ped976" depart="976.00">
        <walk edges="A1A0 A0A1" />
    </person>
    <person id="ped977" depart="977.00">
        <walk edges="A3left3 B3A3 C3B3 D3C3 D2D3 D1D2 D0D1 bottom3D0" />
    </person>
    <vehicle id="car698" type="car" depart="977.20" departLane="best" departSpeed="max">
        <route edges="B0B1 B1B2 B2B3 B3C3 C3top2" />
    </vehicle>
    <person id="ped978" depart="978.00">
        <walk edges="C1D1 C2C1 C2B2" />
    </person>
    <vehicle id="car699" type="car" depart="978.60" departLane="best" departSpeed="max">
        <route edges="B3C3 C3C2 C2C1 C1B1 B1A1 A1left1" />
    </vehicle>
    <person id="ped979" depart="979.00">
        <walk edges="D0right0 D1D0 D2D1 C2D2" />
    </person>
    <vehicle id="car700" type="car" depart="980.00" departLane="best" departSpeed="max">
        <route edges="D1D0 D0C0 C0B0 B0A0 A0A1 A1A2 A2A3 A3left3" />
    </vehicle>
    <vehicle id="bus28" type="bus_bus" depart="980.00" departLane="best" departSpeed="max">
        <route edges="B1A1 A1A0 A0B0 B0C0 C0bottom2" />
    </vehicle>
    <vehicle id="bike175" type="bike_bicycle" depart="980.00" departLane="best" departSpeed="max">
        <route edges="bottom2C0 C0C1 C1B1 B1B2 B2B3" />
    </vehicle>
    <person id="ped980" depart="980.00">
        <walk edges="D0right0 C0D0 C0bottom2" />
    </person>
    <person id="ped981" depart="981.00">
        <walk edges="D1right1 D2D1 D2C2 C2B2 B3B2" />
    </person>
    <vehicle id="car701" type="car" depart="981.40" departLane="best" departSpeed="max">
        <route edges="C2C3 C3B3 B3A3 A3left3" />
    </vehicle>
    <person id="ped982" depart="982.00">
        <walk edges="D0bottom3 D1D0 D2D1 D3D2 D3C3 C3B3 B3A3 A3top0" />
    </person>
    <vehicle id="car702" type="car" depart="982.80" departLane="best" departSpeed="max">
        <route edges="right1D1 D1D2 D2D3 D3right3" />
    </vehicle>
    <person id="ped983" depart="983.00">
        <walk edges="D3top3 D2D3 D1D2 D1right1" />
    </person>
    <person id="ped984" depart="984.00">
        <walk edges="B0bottom1 B0B1 C1B1 C2C1" />
    </person>
    <vehicle id="car703" type="car" depart="984.20" departLane="best" departSpeed="max">
        <route edges="A0B0 B0C0 C0C1 C1C2 C2C3 C3top2" />
    </vehicle>
    <person id="ped985" depart="985.00">
        <walk edges="D2C2 B2C2 B2B1" />
    </person>
    <vehicle id="car704" type="car" depart="985.60" departLane="best" departSpeed="max">
        <route edges="right0D0 D0C0 C0B0 B0A0 A0left0" />
    </vehicle>
    <vehicle id="bike176" type="bike_bicycle" depart="985.60" departLane="best" departSpeed="max">
        <route edges="A1B1 B1B0 B0bottom1" />
    </vehicle>
    <person id="ped986" depart="986.00">
        <walk edges="A0A1 B1A1 C1B1 D1C1 right1D1" />
    </person>
    <vehicle id="car705" type="car" depart="987.00" departLane="best" departSpeed="max">
        <route edges="B1B2 B2B3 B3A3 A3top0" />
    </vehicle>
    <vehicle id="truck47" type="truck_truck" depart="987.00" departLane="best" departSpeed="max">
        <route edges="C1B1 B1A1 A1left1" />
    </vehicle>
    <vehicle id="moto47" type="moto_motorcycle" depart="987.00" departLane="best" departSpeed="max">
        <route edges="right3D3 D3D2 D2D1 D1C1 C1B1 B1A1" />
    </vehicle>
    <person id="ped987" depart="987.00">
        <walk edges="right0D0 D0D1 D1D2 D2C2 C2B2" />
    </person>
    <person id="ped988" depart="988.00">
        <walk edges="A2A1 left2A2" />
    </person>
    <vehicle id="car706" type="car" depart="988.40" departLane="best" departSpeed="max">
        <route edges="top1B3 B3B2 B2B1 B1B0 B0C0 C0D0 D0bottom3" />
    </vehicle>
    <person id="ped989" depart="989.00">
        <walk edges="A0left0 A1A0 A2A1 B2A2 B2B3" />
    </person>
    <vehicle id="car707" type="car" depart="989.80" departLane="best" departSpeed="max">
        <route edges="D0D1 D1C1 C1B1 B1A1 A1left1" />
    </vehicle>
    <person id="ped990" depart="990.00">
        <walk edges="C1D1 C2C1 C3C2 C3B3 B3A3 top0A3" />
    </person>
    <person id="ped991" depart="991.00">
        <walk edges="B3B2 C2B2 C1C2 C0C1 bottom2C0" />
    </person>
    <vehicle id="car708" type="car" depart="991.20" departLane="best" departSpeed="max">
        <route edges="B2A2 A2A1 A1left1" />
    </vehicle>
    <vehicle id="bike177" type="bike_bicycle" depart="991.20" departLane="best" departSpeed="max">
        <route edges="B0B1 B1B2 B2C2 C2D2 D2D1" />
    </vehicle>
    <person id="ped992" depart="992.00">
        <walk edges="B0bottom1 B0A0 A1A0" />
    </person>
    <vehicle id="car709" type="car" depart="992.60" departLane="best" departSpeed="max">
        <route edges="C2B2 B2B1 B1B0 B0C0 C0D0 D0right0" />
    </vehicle>
    <person id="ped993" depart="993.00">
        <walk edges="B0C0 B1B0 B1A1" />
    </person>
    <vehicle id="car710" type="car" depart="994.00" departLane="best" departSpeed="max">
        <route edges="top0A3 A3A2 A2A1 A1A0 A0left0" />
    </vehicle>
    <person id="ped994" depart="994.00">
        <walk edges="D0D1 D1C1 C1B1 B2B1 A2B2" />
    </person>
    <person id="ped995" depart="995.00">
        <walk edges="A2A3 A2B2 B2B1" />
    </person>
    <vehicle id="car711" type="car" depart="995.40" departLane="best" departSpeed="max">
        <route edges="bottom1B0 B0C0 C0D0 D0bottom3" />
    </vehicle>
    <person id="ped996" depart="996.00">
        <walk edges="B3top1 C3B3 C2C3 C1C2 C0C1 D0C0" />
    </person>
    <vehicle id="car712" type="car" depart="996.80" departLane="best" departSpeed="max">
        <route edges="A3B3 B3C3 C3C2 C2C1 C1B1" />
    </vehicle>
    <vehicle id="bike178" type="bike_bicycle" depart="996.80" departLane="best" departSpeed="max">
        <route edges="left3A3 A3A2 A2A1 A1B1" />
    </vehicle>
    <person id="ped997" depart="997.00">
        <walk edges="C0B0 B0bottom1" />
    </person>
    <person id="ped998" depart="998.00">
        <walk edges="C0C1 C1D1 D1right1" />
    </person>
    <vehicle id="car713" type="car" depart="998.20" departLane="best" departSpeed="max">
        <route edges="A2B2 B2C2 C2C1 C1C0 C0bottom2" />
    </vehicle>
    <person id="ped999" depart="999.00">
        <walk edges="C3C2 C2C1 C1C0 C0B0" />
    </person>
    <vehicle id="car714" type="car" depart="999.60" departLane="best" departSpeed="max">
        <route edges="bottom3D0 D0C0 C0B0 B0A0 A0A1 A1B1" />
    </vehicle>
    <person id="ped1000" depart="1000.00">
        <walk edges="A3left3 A3B3 B3C3 C2C3 D2C2" />
    </person>
    <vehicle id="car715" type="car" depart="1001.00" departLane="best" departSpeed="max">
        <route edges="C0D0 D0D1 D1C1 C1C2" />
    </vehicle>
    <person id="ped1001" depart="1001.00">
        <walk edges="B0C0 C1C0 C2C1 D2C2 right2D2" />
    </person>
    <person id="ped1002" depart="1002.00">
        <walk edges="C0bottom2 C0C1 C1C2 D2C2 D3D2" />
    </person>
    <vehicle id="car716" type="car" depart="1002.40" departLane="best" departSpeed="max">
        <route edges="bottom3D0 D0C0 C0B0 B0B1 B1B2 B2B3 B3C3" />
    </vehicle>
    <vehicle id="bike179" type="bike_bicycle" depart="1002.40" departLane="best" departSpeed="max">
        <route edges="top1B3 B3B2 B2B1 B1C1 C1D1 D1D0 D0C0" />
    </vehicle>
    <person id="ped1003" depart="1003.00">
        <walk edges="D3top3 D3D2 D2C2" />
    </person>
    <vehicle id="car717" type="car" depart="1003.80" departLane="best" departSpeed="max">
        <route edges="A2B2 B2B3 B3top1" />
    </vehicle>
    <person id="ped1004" depart="1004.00">
        <walk edges="D1D2 D1D0 C0D0 B0C0 A0B0 A0bottom0" />
    </person>
    <person id="ped1005" depart="1005.00">
        <walk edges="D0bottom3 D1D0 D2D1 D2C2 C2B2 B2A2 A3A2 left3A3" />
    </person>
    <vehicle id="car718" type="car" depart="1005.20" departLane="best" departSpeed="max">
        <route edges="right3D3 D3D2 D2D1 D1D0 D0bottom3" />
    </vehicle>
    <person id="ped1006" depart="1006.00">
        <walk edges="B2B1 C1B1 D1C1 D0D1 D0right0" />
    </person>
    <vehicle id="car719" type="car" depart="1006.60" departLane="best" departSpeed="max">
        <route edges="bottom0A0 A0A1 A1B1 B1C1 C1D1 D1right1" />
    </vehicle>
    <person id="ped1007" depart="1007.00">
        <walk edges="bottom0A0 A0A1 A1A2 A2A3 A3left3" />
    </person>
    <vehicle id="car720" type="car" depart="1008.00" departLane="best" departSpeed="max">
        <route edges="right1D1 D1C1 C1C2" />
    </vehicle>
    <vehicle id="truck48" type="truck_truck" depart="1008.00" departLane="best" departSpeed="max">
        <route edges="C0B0 B0A0 A0bottom0" />
    </vehicle>
    <vehicle id="moto48" type="moto_motorcycle" depart="1008.00" departLane="best" departSpeed="max">
        <route edges="A2A3 A3B3 B3C3 C3D3 D3D2 D2D1 D1D0 D0right0" />
    </vehicle>
    <vehicle id="bike180" type="bike_bicycle" depart="1008.00" departLane="best" departSpeed="max">
        <route edges="bottom1B0 B0C0 C0D0 D0right0" />
    </vehicle>
    <person id="ped1008" depart="1008.00">
        <walk edges="D1right1 D1C1 C2C1 B2C2" />
    </person>
    <person id="ped1009" depart="1009.00">
        <walk edges="B0A0 B0C0 C0D0" />
    </person>
    <vehicle id="car721" type="car" depart="1009.40" departLane="best" departSpeed="max">
        <route edges="A2A1 A1A0 A0B0 B0bottom1" />
    </vehicle>
    <person id="ped1010" depart="1010.00">
        <walk edges="A3A2 A2B2 B2B1" />
    </person>
    <vehicle id="car722" type="car" depart="1010.80" departLane="best" departSpeed="max">
        <route edges="A3A2 A2B2 B2C2 C2D2 D2D3 D3top3" />
    </vehicle>
    <person id="ped1011" depart="1011.00">
        <walk edges="A2A1 left1A1" />
    </person>
    <person id="ped1012" depart="1012.00">
        <walk edges="left1A1 A2A1 B2A2 C2B2" />
    </person>
    <vehicle id="car723" type="car" depart="1012.20" departLane="best" departSpeed="max">
        <route edges="top2C3 C3C2 C2C1 C1C0 C0B0 B0A0 A0left0" />
    </vehicle>
    <person id="ped1013" depart="1013.00">
        <walk edges="A3top0 A3A2 A2A1" />
    </person>
    <vehicle id="car724" type="car" depart="1013.60" departLane="best" departSpeed="max">
        <route edges="top2C3 C3C2 C2C1 C1C0 C0B0 B0A0 A0bottom0" />
    </vehicle>
    <vehicle id="bike181" type="bike_bicycle" depart="1013.60" departLane="best" departSpeed="max">
        <route edges="left0A0 A0B0 B0C0 C0D0 D0D1 D1D2 D2D3" />
    </vehicle>
    <person id="ped1014" depart="1014.00">
        <walk edges="B2A2 B2B1 B1B0" />
    </person>
    <vehicle id="car725" type="car" depart="1015.00" departLane="best" departSpeed="max">
        <route edges="bottom0A0 A0B0 B0C0 C0D0 D0right0" />
    </vehicle>
    <vehicle id="bus29" type="bus_bus" depart="1015.00" departLane="best" departSpeed="max">
        <route edges="A0A1 A1A2 A2B2 B2C2 C2D2 D2right2" />
    </vehicle>
    <person id="ped1015" depart="1015.00">
        <walk edges="A3B3 B2B3 B2C2" />
    </person>
    <person id="ped1016" depart="1016.00">
        <walk edges="D0right0 D0C0 C0B0 B1B0" />
    </person>
    <vehicle id="car726" type="car" depart="1016.40" departLane="best" departSpeed="max">
        <route edges="left2A2 A2B2 B2B1" />
    </vehicle>
    <person id="ped1017" depart="1017.00">
        <walk edges="B3C3 B2B3 B1B2" />
    </person>
    <vehicle id="car727" type="car" depart="1017.80" departLane="best" departSpeed="max">
        <route edges="top3D3 D3D2 D2D1 D1C1 C1B1 B1A1" />
    </vehicle>
    <person id="ped1018" depart="1018.00">
        <walk edges="D0C0 C0B0" />
    </person>
    <person id="ped1019" depart="1019.00">
        <walk edges="B1B0 B1A1 A1left1" />
    </person>
    <vehicle id="car728" type="car" depart="1019.20" departLane="best" departSpeed="max">
        <route edges="top0A3 A3A2 A2B2 B2C2 C2D2 D2D3 D3C3" />
    </vehicle>
    <vehicle id="bike182" type="bike_bicycle" depart="1019.20" departLane="best" departSpeed="max">
        <route edges="C2C3 C3B3 B3B2 B2C2 C2D2 D2D3 D3C3" />
    </vehicle>
    <person id="ped1020" depart="1020.00">
        <walk edges="C0C1 C1C2" />
    </person>
    <vehicle id="car729" type="car" depart="1020.60" departLane="best" departSpeed="max">
        <route edges="bottom0A0 A0A1 A1A2 A2A3 A3B3 B3C3 C3top2" />
    </vehicle>
    <person id="ped1021" depart="1021.00">
        <walk edges="D3C3 C2C3 B2C2 A2B2" />
    </person>
    <vehicle id="car730" type="car" depart="1022.00" departLane="best" departSpeed="max">
        <route edges="left3A3 A3B3 B3C3 C3C2 C2C1 C1C0 C0bottom2" />
    </vehicle>
    <person id="ped1022" depart="1022.00">
        <walk edges="B2C2 B2A2 A2A3" />
    </person>
    <person id="ped1023" depart="1023.00">
        <walk edges="B1C1 B1B2 B2B3 B3top1" />
    </person>
    <vehicle id="car731" type="car" depart="1023.40" departLane="best" departSpeed="max">
        <route edges="left3A3 A3B3 B3B2 B2B1 B1B0 B0bottom1" />
    </vehicle>
    <person id="ped1024" depart="1024.00">
        <walk edges="A1A2 A1A0 left0A0" />
    </person>
    <vehicle id="car732" type="car" depart="1024.80" departLane="best" departSpeed="max">
        <route edges="B3B2 B2B1 B1B0 B0C0 C0bottom2" />
    </vehicle>
    <vehicle id="bike183" type="bike_bicycle" depart="1024.80" departLane="best" departSpeed="max">
        <route edges="top1B3 B3C3 C3D3 D3D2 D2C2" />
    </vehicle>
    <person id="ped1025" depart="1025.00">
        <walk edges="D1D0 D2D1 D2C2 C2B2 B2A2 A2A3" />
    </person>
    <person id="ped1026" depart="1026.00">
        <walk edges="D2D3 D3C3 C3top2" />
    </person>
    <vehicle id="car733" type="car" depart="1026.20" departLane="best" departSpeed="max">
        <route edges="C1C0 C0B0 B0A0 A0A1" />
    </vehicle>
    <person id="ped1027" depart="1027.00">
        <walk edges="C2C1 C2B2 B3B2" />
    </person>
    <vehicle id="car734" type="car" depart="1027.60" departLane="best" departSpeed="max">
        <route edges="A1A0 A0B0 B0B1 B1A1 A1A2 A2A3 A3top0" />
    </vehicle>
    <person id="ped1028" depart="1028.00">
        <walk edges="A3A2 B3A3 B3top1" />
    </person>
    <vehicle id="car735" type="car" depart="1029.00" departLane="best" departSpeed="max">
        <route edges="left3A3 A3B3 B3C3 C3C2 C2C1 C1C0 C0bottom2" />
    </vehicle>
    <vehicle id="truck49" type="truck_truck" depart="1029.00" departLane="best" departSpeed="max">
        <route edges="bottom3D0 D0D1 D1D2 D2D3 D3C3 C3C2" />
    </vehicle>
    <vehicle id="moto49" type="moto_motorcycle" depart="1029.00" departLane="best" departSpeed="max">
        <route edges="top3D3 D3C3 C3B3 B3top1" />
    </vehicle>
    <person id="ped1029" depart="1029.00">
        <walk edges="D2D3 D2D1 C1D1 B1C1 A1B1 left1A1" />
    </person>
    <person id="ped1030" depart="1030.00">
        <walk edges="D2D3 D3C3 top2C3" />
    </person>
    <vehicle id="car736" type="car" depart="1030.40" departLane="best" departSpeed="max">
        <route edges="left0A0 A0B0 B0C0 C0D0 D0D1 D1right1" />
    </vehicle>
    <vehicle id="bike184" type="bike_bicycle" depart="1030.40" departLane="best" departSpeed="max">
        <route edges="B2B1 B1C1 C1D1 D1D2 D2C2" />
    </vehicle>
    <person id="ped1031" depart="1031.00">
        <walk edges="A3left3 A3B3 B2B3 B1B2 B0B1 C0B0" />
    </person>
    <vehicle id="car737" type="car" depart="1031.80" departLane="best" departSpeed="max">
        <route edges="C2B2 B2B1 B1B0 B0bottom1" />
    </vehicle>
    <person id="ped1032" depart="1032.00">
        <walk edges="C2C3 C2C1 C1C0 B0C0 B0bottom1" />
    </person>
    <person id="ped1033" depart="1033.00">
        <walk edges="top2C3 C3C2 C2C1 B1C1 B1B0 B0A0" />
    </person>
    <vehicle id="car738" type="car" depart="1033.20" departLane="best" departSpeed="max">
        <route edges="right0D0 D0C0 C0B0 B0A0 A0A1 A1B1" />
    </vehicle>
    <person id="ped1034" depart="1034.00">
        <walk edges="top2C3 C3C2 B2C2 A2B2 A2A1 A1left1" />
    </person>
    <vehicle id="car739" type="car" depart="1034.60" departLane="best" departSpeed="max">
        <route edges="right3D3 D3C3 C3B3 B3B2 B2B1" />
    </vehicle>
    <person id="ped1035" depart="1035.00">
        <walk edges="left3A3 A2A3 A2B2 B2B1" />
    </person>
    <vehicle id="car740" type="car" depart="1036.00" departLane="best" departSpeed="max">
        <route edges="left1A1 A1B1 B1C1 C1D1 D1D0 D0bottom3" />
    </vehicle>
    <vehicle id="bike185" type="bike_bicycle" depart="1036.00" departLane="best" departSpeed="max">
        <route edges="C2D2 D2D1 D1C1 C1B1 B1B2 B2B3" />
    </vehicle>
    <person id="ped1036" depart="1036.00">
        <walk edges="right3D3 D2D3 D1D2 right1D1" />
    </person>
    <person id="ped1037" depart="1037.00">
        <walk edges="right1D1 D1C1 C1B1 B1A1 A1A2" />
    </person>
    <vehicle id="car741" type="car" depart="1037.40" departLane="best" departSpeed="max">
        <route edges="A2A3 A3B3 B3C3 C3D3 D3D2 D2D1 D1D0 D0bottom3" />
    </vehicle>
    <person id="ped1038" depart="1038.00">
        <walk edges="C2B2 C1C2" />
    </person>
    <vehicle id="car742" type="car" depart="1038.80" departLane="best" departSpeed="max">
        <route edges="bottom0A0 A0A1 A1A2 A2A3 A3B3" />
    </vehicle>
    <person id="ped1039" depart="1039.00">
        <walk edges="D3right3 D2D3 D1D2 D0D1 D0bottom3" />
    </person>
    <person id="ped1040" depart="1040.00">
        <walk edges="D0C0 D1D0 D2D1 D2C2" />
    </person>
    <vehicle id="car743" type="car" depart="1040.20" departLane="best" departSpeed="max">
        <route edges="C1B1 B1B2 B2C2 C2D2 D2D3" />
    </vehicle>
    <person id="ped1041" depart="1041.00">
        <walk edges="A0A1 A1A2 B2A2 B2B3" />
    </person>
    <vehicle id="car744" type="car" depart="1041.60" departLane="best" departSpeed="max">
        <route edges="A2B2 B2C2 C2C1 C1C0 C0B0" />
    </vehicle>
    <vehicle id="bike186" type="bike_bicycle" depart="1041.60" departLane="best" departSpeed="max">
        <route edges="right1D1 D1D2 D2C2 C2B2 B2A2 A2A1" />
    </vehicle>
    <person id="ped1042" depart="1042.00">
        <walk edges="C1C2 D1C1 right1D1" />
    </person>
    <vehicle id="car745" type="car" depart="1043.00" departLane="best" departSpeed="max">
        <route edges="C3D3 D3D2 D2D1 D1right1" />
    </vehicle>
    <person id="ped1043" depart="1043.00">
        <walk edges="A0bottom0 A0A1 A1A2 A2A3" />
    </person>
    <person id="ped1044" depart="1044.00">
        <walk edges="D3right3 D2D3 C2D2 B2C2 B2B1 B1A1" />
    </person>
    <vehicle id="car746" type="car" depart="1044.40" departLane="best" departSpeed="max">
        <route edges="right1D1 D1C1 C1C0 C0B0 B0A0" />
    </vehicle>
    <person id="ped1045" depart="1045.00">
        <walk edges="C2C3 C2C1 B1C1 A1B1 A1A0" />
    </person>
    <vehicle id="car747" type="car" depart="1045.80" departLane="best" departSpeed="max">
        <route edges="left1A1 A1B1 B1C1 C1C2 C2C3 C3top2" />
    </vehicle>
    <person id="ped1046" depart="1046.00">
        <walk edges="D0D1 C1D1 B1C1 A1B1 left1A1" />
    </person>
    <person id="ped1047" depart="1047.00">
        <walk edges="A2A3 B3A3 C3B3 C3top2" />
    </person>
    <vehicle id="car748" type="car" depart="1047.20" departLane="best" departSpeed="max">
        <route edges="D1D0 D0C0 C0B0 B0A0 A0A1 A1A2 A2A3 A3top0" />
    </vehicle>
    <vehicle id="bike187" type="bike_bicycle" depart="1047.20" departLane="best" departSpeed="max">
        <route edges="C1C2 C2C3 C3B3 B3A3 A3left3" />
    </vehicle>
    <person id="ped1048" depart="1048.00">
        <walk edges="bottom3D0 D0D1 D2D1 C2D2" />
    </person>
    <vehicle id="car749" type="car" depart="1048.60" departLane="best" departSpeed="max">
        <route edges="B2B1 B1C1 C1C2 C2C3 C3top2" />
    </vehicle>
    <person id="ped1049" depart="1049.00">
        <walk edges="top0A3 A2A3" />
    </person>
    <vehicle id="car750" type="car" depart="1050.00" departLane="best" departSpeed="max">
        <route edges="C1C0 C0B0 B0A0 A0A1 A1A2 A2A3 A3top0" />
    </vehicle>
    <vehicle id="bus30" type="bus_bus" depart="1050.00" departLane="best" departSpeed="max">
        <route edges="top3D3 D3D2 D2D1 D1C1 C1B1 B1A1 A1left1" />
    </vehicle>
    <vehicle id="truck50" type="truck_truck" depart="1050.00" departLane="best" departSpeed="max">
        <route edges="D0D1 D1C1 C1B1 B1A1 A1left1" />
    </vehicle>
    <vehicle id="moto50" type="moto_motorcycle" depart="1050.00" departLane="best" departSpeed="max">
        <route edges="top1B3 B3B2 B2C2 C2C1 C1B1" />
    </vehicle>
    <person id="ped1050" depart="1050.00">
        <walk edges="C1C2 C0C1 C0D0 D0bottom3" />
    </person>
    <person id="ped1051" depart="1051.00">
        <walk edges="B0A0 B1B0 B2B1 B2B3" />
    </person>
    <vehicle id="car751" type="car" depart="1051.40" departLane="best" departSpeed="max">
        <route edges="A2B2 B2C2 C2D2 D2D3 D3right3" />
    </vehicle>
    <person id="ped1052" depart="1052.00">
        <walk edges="B0bottom1 B0B1 B1B2 B2C2" />
    </person>
    <vehicle id="car752" type="car" depart="1052.80" departLane="best" departSpeed="max">
        <route edges="top0A3 A3A2 A2B2 B2C2 C2D2 D2D3 D3C3" />
    </vehicle>
    <vehicle id="bike188" type="bike_bicycle" depart="1052.80" departLane="best" departSpeed="max">
        <route edges="right0D0 D0D1 D1D2 D2D3 D3top3" />
    </vehicle>
    <person id="ped1053" depart="1053.00">
        <walk edges="A2A3 A1A2 A0A1 A0B0" />
    </person>
    <person id="ped1054" depart="1054.00">
        <walk edges="top1B3 C3B3 D3C3 D2D3 D1D2 D0D1 right0D0" />
    </person>
    <vehicle id="car753" type="car" depart="1054.20" departLane="best" departSpeed="max">
        <route edges="left2A2 A2B2 B2B3" />
    </vehicle>
    <person id="ped1055" depart="1055.00">
        <walk edges="B2A2 B3B2 C3B3 D3C3 D3top3" />
    </person>
    <vehicle id="car754" type="car" depart="1055.60" departLane="best" departSpeed="max">
        <route edges="bottom3D0 D0D1 D1D2 D2D3 D3top3" />
    </vehicle>
    <person id="ped1056" depart="1056.00">
        <walk edges="bottom3D0 D0D1 D1D2 D2C2 C2B2 B2A2 A3A2" />
    </person>
    <vehicle id="car755" type="car" depart="1057.00" departLane="best" departSpeed="max">
        <route edges="right2D2 D2D1 D1D0 D0C0 C0B0 B0A0" />
    </vehicle>
    <person id="ped1057" depart="1057.00">
        <walk edges="left0A0 A1A0 B1A1 B2B1" />
    </person>
    <person id="ped1058" depart="1058.00">
        <walk edges="C0D0 C1C0 C1B1 B1A1" />
    </person>
    <vehicle id="car756" type="car" depart="1058.40" departLane="best" departSpeed="max">
        <route edges="bottom1B0 B0B1 B1A1 A1left1" />
    </vehicle>
    <vehicle id="bike189" type="bike_bicycle" depart="1058.40" departLane="best" departSpeed="max">
        <route edges="D3D2 D2C2 C2B2 B2B3 B3C3 C3C2" />
    </vehicle>
    <person id="ped1059" depart="1059.00">
        <walk edges="A1A2 B2A2 C2B2 C3C2" />
    </person>
    <vehicle id="car757" type="car" depart="1059.80" departLane="best" departSpeed="max">
        <route edges="bottom0A0 A0B0 B0C0 C0D0 D0right0" />
    </vehicle>
    <person id="ped1060" depart="1060.00">
        <walk edges="B3A3 B2B3 B1B2 B0B1 bottom1B0" />
    </person>
    <person id="ped1061" depart="1061.00">
        <walk edges="D3C3 B3C3 B3B2" />
    </person>
    <vehicle id="car758" type="car" depart="1061.20" departLane="best" departSpeed="max">
        <route edges="bottom2C0 C0C1 C1D1 D1D2 D2C2" />
    </vehicle>
    <person id="ped1062" depart="1062.00">
        <walk edges="B3B2 C3B3 D3C3 top3D3" />
    </person>
    <vehicle id="car759" type="car" depart="1062.60" departLane="best" departSpeed="max">
        <route edges="left0A0 A0B0 B0C0 C0D0 D0D1 D1D2 D2D3 D3top3" />
    </vehicle>
    <person id="ped1063" depart="1063.00">
        <walk edges="top2C3 C3C2 C2C1 B1C1 B0B1" />
    </person>
    <vehicle id="car760" type="car" depart="1064.00" departLane="best" departSpeed="max">
        <route edges="C2B2 B2A2 A2left2" />
    </vehicle>
    <vehicle id="bike190" type="bike_bicycle" depart="1064.00" departLane="best" departSpeed="max">
        <route edges="D0D1 D1D2 D2C2 C2B2 B2B3" />
    </vehicle>
    <person id="ped1064" depart="1064.00">
        <walk edges="A0B0 B0C0" />
    </person>
    <person id="ped1065" depart="1065.00">
        <walk edges="B2A2 B2C2 C2D2 D1D2" />
    </person>
    <vehicle id="car761" type="car" depart="1065.40" departLane="best" departSpeed="max">
        <route edges="left2A2 A2B2 B2C2 C2D2 D2D3 D3right3" />
    </vehicle>
    <person id="ped1066" depart="1066.00">
        <walk edges="D1D0 D2D1 D3D2 D3C3" />
    </person>
    <vehicle id="car762" type="car" depart="1066.80" departLane="best" departSpeed="max">
        <route edges="top0A3 A3A2 A2A1 A1A0 A0left0" />
    </vehicle>
    <person id="ped1067" depart="1067.00">
        <walk edges="D1D2 D2D3 D3right3" />
    </person>
    <person id="ped1068" depart="1068.00">
        <walk edges="left0A0 A1A0 A2A1 B2A2 C2B2 C2C3" />
    </person>
    <vehicle id="car763" type="car" depart="1068.20" departLane="best" departSpeed="max">
        <route edges="right0D0 D0C0 C0B0 B0A0 A0A1 A1A2 A2left2" />
    </vehicle>
    <person id="ped1069" depart="1069.00">
        <walk edges="D3D2 D2D1 D1D0 C0D0 B0C0" />
    </person>
    <vehicle id="car764" type="car" depart="1069.60" departLane="best" departSpeed="max">
        <route edges="left1A1 A1B1 B1C1 C1D1 D1D2 D2right2" />
    </vehicle>
    <vehicle id="bike191" type="bike_bicycle" depart="1069.60" departLane="best" departSpeed="max">
        <route edges="C2C1 C1B1 B1B2 B2C2 C2C3" />
    </vehicle>
    <person id="ped1070" depart="1070.00">
        <walk edges="B3C3 C2C3 C1C2 D1C1" />
    </person>
    <vehicle id="car765" type="car" depart="1071.00" departLane="best" departSpeed="max">
        <route edges="bottom2C0 C0C1 C1C2 C2D2 D2right2" />
    </vehicle>
    <vehicle id="truck51" type="truck_truck" depart="1071.00" departLane="best" departSpeed="max">
        <route edges="left3A3 A3B3 B3C3 C3D3 D3D2 D2D1 D1D0 D0C0" />
    </vehicle>
    <vehicle id="moto51" type="moto_motorcycle" depart="1071.00" departLane="best" departSpeed="max">
        <route edges="bottom0A0 A0A1 A1B1 B1C1 C1D1 D1right1" />
    </vehicle>
    <person id="ped1071" depart="1071.00">
        <walk edges="B3A3 B3C3 C2C3" />
    </person>
    <person id="ped1072" depart="1072.00">
        <walk edges="C0bottom2 C1C0 C2C1 C2B2 B2A2" />
    </person>
    <vehicle id="car766" type="car" depart="1072.40" departLane="best" departSpeed="max">
        <route edges="D1D2 D2D3 D3right3" />
    </vehicle>
    <person id="ped1073" depart="1073.00">
        <walk edges="C3D3 C3B3 B3A3 A3left3" />
    </person>
    <vehicle id="car767" type="car" depart="1073.80" departLane="best" departSpeed="max">
        <route edges="A0B0 B0B1 B1B2 B2B3 B3C3 C3D3 D3right3" />
    </vehicle>
    <person id="ped1074" depart="1074.00">
        <walk edges="B1C1 B0B1 B0C0" />
    </person>
    <person id="ped1075" depart="1075.00">
        <walk edges="C3top2 D3C3" />
    </person>
    <vehicle id="car768" type="car" depart="1075.20" departLane="best" departSpeed="max">
        <route edges="top3D3 D3D2 D2D1 D1C1 C1B1 B1A1 A1left1" />
    </vehicle>
    <vehicle id="bike192" type="bike_bicycle" depart="1075.20" departLane="best" departSpeed="max">
        <route edges="right2D2 D2C2 C2B2 B2A2 A2A1 A1left1" />
    </vehicle>
    <person id="ped1076" depart="1076.00">
        <walk edges="D2D1 C2D2 B2C2 B1B2" />
    </person>
    <vehicle id="car769" type="car" depart="1076.60" departLane="best" departSpeed="max">
        <route edges="top3D3 D3C3 C3B3 B3top1" />
    </vehicle>
    <person id="ped1077" depart="1077.00">
        <walk edges="bottom0A0 A0A1 A1A2 A2A3 B3A3 C3B3 D3C3" />
    </person>
    <vehicle id="car770" type="car" depart="1078.00" departLane="best" departSpeed="max">
        <route edges="C0D0 D0D1 D1C1 C1C2 C2C3 C3D3 D3D2" />
    </vehicle>
    <person id="ped1078" depart="1078.00">
        <walk edges="C2B2 B2B1" />
    </person>
    <person id="ped1079" depart="1079.00">
        <walk edges="A0left0 A0B0 bottom1B0" />
    </person>
    <vehicle id="car771" type="car" depart="1079.40" departLane="best" departSpeed="max">
        <route edges="left0A0 A0B0 B0C0 C0D0 D0right0" />
    </vehicle>
    <person id="ped1080" depart="1080.00">
        <walk edges="right3D3 D2D3 D1D2 C1D1 B1C1 A1B1" />
    </person>
    <vehicle id="car772" type="car" depart="1080.80" departLane="best" departSpeed="max">
        <route edges="bottom0A0 A0B0 B0C0 C0bottom2" />
    </vehicle>
    <vehicle id="bike193" type="bike_bicycle" depart="1080.80" departLane="best" departSpeed="max">
        <route edges="C2C1 C1B1 B1B2 B2A2 A2A1" />
    </vehicle>
    <person id="ped1081" depart="1081.00">
        <walk edges="right1D1 D1D2 D2D3 top3D3" />
    </person>
    <person id="ped1082" depart="1082.00">
        <walk edges="top0A3 A2A3 A1A2 A0A1 A0B0 B0bottom1" />
    </person>
    <vehicle id="car773" type="car" depart="1082.20" departLane="best" departSpeed="max">
        <route edges="D2D3 D3C3 C3B3 B3A3 A3left3" />
    </vehicle>
    <person id="ped1083" depart="1083.00">
        <walk edges="D2right2 D1D2 C1D1 B1C1 B1B0 B0A0" />
    </person>
    <vehicle id="car774" type="car" depart="1083.60" departLane="best" departSpeed="max">
        <route edges="bottom3D0 D0D1 D1D2 D2D3 D3C3 C3B3 B3top1" />
    </vehicle>
    <person id="ped1084" depart="1084.00">
        <walk edges="A2A3 A1A2 A1B1" />
    </person>
    <vehicle id="car775" type="car" depart="1085.00" departLane="best" departSpeed="max">
        <route edges="B0C0 C0D0 D0D1 D1D2 D2D3 D3top3" />
    </vehicle>
    <vehicle id="bus31" type="bus_bus" depart="1085.00" departLane="best" departSpeed="max">
        <route edges="right1D1 D1D2 D2D3 D3top3" />
    </vehicle>
    <person id="ped1085" depart="1085.00">
        <walk edges="B2B3 B2C2 C2C1" />
    </person>
    <person id="ped1086" depart="1086.00">
        <walk edges="D1C1 B1C1 A1B1 left1A1" />
    </person>
    <vehicle id="car776" type="car" depart="1086.40" departLane="best" departSpeed="max">
        <route edges="bottom2C0 C0C1 C1D1 D1right1" />
    </vehicle>
    <vehicle id="bike194" type="bike_bicycle" depart="1086.40" departLane="best" departSpeed="max">
        <route edges="B1B2 B2C2 C2D2 D2D1 D1D0" />
    </vehicle>
    <person id="ped1087" depart="1087.00">
        <walk edges="right0D0 D0C0 C0C1" />
    </person>
    <vehicle id="car777" type="car" depart="1087.80" departLane="best" departSpeed="max">
        <route edges="top1B3 B3B2 B2B1 B1B0 B0bottom1" />
    </vehicle>
    <person id="ped1088" depart="1088.00">
        <walk edges="top2C3 D3C3 D2D3 D1D2 D0D1 bottom3D0" />
    </person>
    <person id="ped1089" depart="1089.00">
        <walk edges="D2right2 D1D2 C1D1 B1C1" />
    </person>
    <vehicle id="car778" type="car" depart="1089.20" departLane="best" departSpeed="max">
        <route edges="bottom0A0 A0B0 B0C0 C0C1 C1B1" />
    </vehicle>
    <person id="ped1090" depart="1090.00">
        <walk edges="top3D3 D3D2 D2D1 C1D1 B1C1 A1B1 A0A1 A0bottom0" />
    </person>
    <vehicle id="car779" type="car" depart="1090.60" departLane="best" departSpeed="max">
        <route edges="C1C0 C0B0 B0A0 A0A1 A1left1" />
    </vehicle>
    <person id="ped1091" depart="1091.00">
        <walk edges="top3D3 D3D2 D2D1 D1D0 D0C0" />
    </person>
    <vehicle id="car780" type="car" depart="1092.00" departLane="best" departSpeed="max">
        <route edges="C2C3 C3D3 D3right3" />
    </vehicle>
    <vehicle id="truck52" type="truck_truck" depart="1092.00" departLane="best" departSpeed="max">
        <route edges="D1C1 C1C2 C2C3 C3top2" />
    </vehicle>
    <vehicle id="moto52" type="moto_motorcycle" depart="1092.00" departLane="best" departSpeed="max">
        <route edges="A2B2 B2B1 B1B0 B0bottom1" />
    </vehicle>
    <vehicle id="bike195" type="bike_bicycle" depart="1092.00" departLane="best" departSpeed="max">
        <route edges="D2D1 D1C1 C1B1 B1A1 A1left1" />
    </vehicle>
    <person id="ped1092" depart="1092.00">
        <walk edges="left1A1 A1B1 B1C1 C1D1" />
    </person>
    <person id="ped1093" depart="1093.00">
        <walk edges="C3B3 top1B3" />
    </person>
    <vehicle id="car781" type="car" depart="1093.40" departLane="best" departSpeed="max">
        <route edges="B2B3 B3A3 A3A2 A2A1 A1A0 A0B0 B0C0" />
    </vehicle>
    <person id="ped1094" depart="1094.00">
        <walk edges="top3D3 D3D2 D2D1 C1D1 B1C1 A1B1 A0A1" />
    </person>
    <vehicle id="car782" type="car" depart="1094.80" departLane="best" departSpeed="max">
        <route edges="bottom0A0 A0A1 A1B1 B1C1 C1D1 D1right1" />
    </vehicle>
    <person id="ped1095" depart="1095.00">
        <walk edges="B1A1 C1B1 D1C1 right1D1" />
    </person>
    <person id="ped1096" depart="1096.00">
        <walk edges="D0C0 B0C0 A0B0 A0bottom0" />
    </person>
    <vehicle id="car783" type="car" depart="1096.20" departLane="best" departSpeed="max">
        <route edges="bottom3D0 D0D1 D1D2 D2D3 D3C3 C3top2" />
    </vehicle>
    <person id="ped1097" depart="1097.00">
        <walk edges="A0left0 B0A0 C0B0" />
    </person>
    <vehicle id="car784" type="car" depart="1097.60" departLane="best" departSpeed="max">
        <route edges="left2A2 A2B2 B2B3 B3top1" />
    </vehicle>
    <vehicle id="bike196" type="bike_bicycle" depart="1097.60" departLane="best" departSpeed="max">
        <route edges="D1D2 D2C2 C2B2 B2A2 A2A1 A1A0" />
    </vehicle>
    <person id="ped1098" depart="1098.00">
        <walk edges="bottom3D0 D0C0 C0B0" />
    </person>
    <vehicle id="car785" type="car" depart="1099.00" departLane="best" departSpeed="max">
        <route edges="B3A3 A3A2 A2A1 A1B1 B1C1 C1D1 D1D0" />
    </vehicle>
    <person id="ped1099" depart="1099.00">
        <walk edges="D3right3 C3D3 B3C3" />
    </person>
    <person id="ped1100" depart="1100.00">
        <walk edges="top1B3 C3B3 D3C3 D2D3 D1D2" />
    </person>
    <vehicle id="car786" type="car" depart="1100.40" departLane="best" departSpeed="max">
        <route edges="B3A3 A3A2 A2A1 A1A0 A0B0 B0C0 C0D0 D0bottom3" />
    </vehicle>
    <person id="ped1101" depart="1101.00">
        <walk edges="D2D3 D2D1 D1D0 C0D0 B0C0 bottom1B0" />
    </person>
    <vehicle id="car787" type="car" depart="1101.80" departLane="best" departSpeed="max">
        <route edges="bottom2C0 C0C1 C1C2 C2C3 C3D3 D3D2" />
    </vehicle>
    <person id="ped1102" depart="1102.00">
        <walk edges="A3A2 top0A3" />
    </person>
    <person id="ped1103" depart="1103.00">
        <walk edges="B0bottom1 B1B0 B2B1 B3B2 B3top1" />
    </person>
    <vehicle id="car788" type="car" depart="1103.20" departLane="best" departSpeed="max">
        <route edges="left0A0 A0A1 A1A2 A2A3 A3B3 B3C3 C3D3" />
    </vehicle>
    <vehicle id="bike197" type="bike_bicycle" depart="1103.20" departLane="best" departSpeed="max">
        <route edges="A1A0 A0B0 B0C0 C0D0 D0D1 D1D2" />
    </vehicle>
    <person id="ped1104" depart="1104.00">
        <walk edges="B3A3 B2B3 B1B2 C1B1" />
    </person>
    <vehicle id="car789" type="car" depart="1104.60" departLane="best" departSpeed="max">
        <route edges="A2B2 B2B1 B1B0 B0A0 A0bottom0" />
    </vehicle>
    <person id="ped1105" depart="1105.00">
        <walk edges="right3D3 D2D3 D1D2 D0D1 C0D0 B0C0 A0B0 bottom0A0" />
    </person>
    <vehicle id="car790" type="car" depart="1106.00" departLane="best" departSpeed="max">
        <route edges="top0A3 A3B3 B3C3 C3D3 D3right3" />
    </vehicle>
    <person id="ped1106" depart="1106.00">
        <walk edges="B2B1 B2B3 C3B3 D3C3 D3top3" />
    </person>
    <person id="ped1107" depart="1107.00">
        <walk edges="B2B1 B2B3 C3B3 D3C3 right3D3" />
    </person>
    <vehicle id="car791" type="car" depart="1107.40" departLane="best" departSpeed="max">
        <route edges="left3A3 A3B3 B3C3 C3D3 D3D2 D2D1 D1D0 D0right0" />
    </vehicle>
    <person id="ped1108" depart="1108.00">
        <walk edges="left2A2 A2A1 A1A0 A0left0" />
    </person>
    <vehicle id="car792" type="car" depart="1108.80" departLane="best" departSpeed="max">
        <route edges="bottom0A0 A0A1 A1B1 B1C1 C1D1 D1right1" />
    </vehicle>
    <vehicle id="bike198" type="bike_bicycle" depart="1108.80" departLane="best" departSpeed="max">
        <route edges="D1D0 D0C0 C0B0" />
    </vehicle>
    <person id="ped1109" depart="1109.00">
        <walk edges="C2B2 B1B2 B0B1 bottom1B0" />
    </person>
    <person id="ped1110" depart="1110.00">
        <walk edges="A1left1 A2A1 B2A2 C2B2 D2C2 D3D2" />
    </person>
    <vehicle id="car793" type="car" depart="1110.20" departLane="best" departSpeed="max">
        <route edges="C1C2 C2D2 D2D1 D1D0 D0bottom3" />
    </vehicle>
    <person id="ped1111" depart="1111.00">
        <walk edges="B3C3 C3C2 C2C1 C1C0" />
    </person>
    <vehicle id="car794" type="car" depart="1111.60" departLane="best" departSpeed="max">
        <route edges="left3A3 A3B3 B3B2 B2C2 C2C3" />
    </vehicle>
    <person id="ped1112" depart="1112.00">
        <walk edges="top1B3 C3B3 C2C3 C2D2" />
    </person>
    <vehicle id="car795" type="car" depart="1113.00" departLane="best" departSpeed="max">
        <route edges="bottom2C0 C0C1 C1C2 C2C3 C3B3 B3top1" />
    </vehicle>
    <vehicle id="truck53" type="truck_truck" depart="1113.00" departLane="best" departSpeed="max">
        <route edges="right3D3 D3C3 C3B3 B3A3 A3A2 A2A1 A1A0 A0bottom0" />
    </vehicle>
    <vehicle id="moto53" type="moto_motorcycle" depart="1113.00" departLane="best" departSpeed="max">
        <route edges="right0D0 D0C0 C0B0 B0A0 A0left0" />
    </vehicle>
    <person id="ped1113" depart="1113.00">
        <walk edges="C2D2 B2C2 A2B2 A1A2" />
    </person>
    <person id="ped1114" depart="1114.00">
        <walk edges="B3B2 B2B1 B1B0 A0B0 left0A0" />
    </person>
    <vehicle id="car796" type="car" depart="1114.40" departLane="best" departSpeed="max">
        <route edges="A0A1 A1B1 B1C1 C1C0 C0bottom2" />
    </vehicle>
    <vehicle id="bike199" type="bike_bicycle" depart="1114.40" departLane="best" departSpeed="max">
        <route edges="top2C3 C3C2 C2D2 D2D1 D1C1 C1C2" />
    </vehicle>
    <person id="ped1115" depart="1115.00">
        <walk edges="B1B0 B1A1 A1left1" />
    </person>
    <vehicle id="car797" type="car" depart="1115.80" departLane="best" departSpeed="max">
        <route edges="A0B0 B0C0 C0bottom2" />
    </vehicle>
    <person id="ped1116" depart="1116.00">
        <walk edges="D3C3 top3D3" />
    </person>
    <person id="ped1117" depart="1117.00">
        <walk edges="C0bottom2 C1C0 C2C1 C3C2 C3top2" />
    </person>
    <vehicle id="car798" type="car" depart="1117.20" departLane="best" departSpeed="max">
        <route edges="A1A0 A0B0 B0C0 C0D0 D0D1 D1right1" />
    </vehicle>
    <person id="ped1118" depart="1118.00">
        <walk edges="A3A2 B2A2 C2B2 D2C2 D1D2 D0D1 D0right0" />
    </person>
    <vehicle id="car799" type="car" depart="1118.60" departLane="best" departSpeed="max">
        <route edges="left3A3 A3B3 B3C3 C3D3 D3D2 D2D1 D1right1" />
    </vehicle>
    <person id="ped1119" depart="1119.00">
        <walk edges="C3B3 B2B3 B1B2 A1B1 A1A0" />
    </person>
    <vehicle id="car800" type="car" depart="1120.00" departLane="best" departSpeed="max">
        <route edges="top1B3 B3B2 B2B1 B1A1 A1A2" />
    </vehicle>
    <vehicle id="bus32" type="bus_bus" depart="1120.00" departLane="best" departSpeed="max">
        <route edges="top1B3 B3B2 B2C2 C2D2 D2right2" />
    </vehicle>
    <vehicle id="bike200" type="bike_bicycle" depart="1120.00" departLane="best" departSpeed="max">
        <route edges="D1C1 C1B1 B1B2 B2B3" />
    </vehicle>
    <person id="ped1120" depart="1120.00">
        <walk edges="D3C3 C2C3 B2C2 A2B2" />
    </person>
    <person id="ped1121" depart="1121.00">
        <walk edges="D2D3 D3C3" />
    </person>
    <vehicle id="car801" type="car" depart="1121.40" departLane="best" departSpeed="max">
        <route edges="B0C0 C0C1 C1B1 B1A1 A1left1" />
    </vehicle>
    <person id="ped1122" depart="1122.00">
        <walk edges="A0bottom0 A0A1 A1A2 B2A2 C2B2 C2C3" />
    </person>
    <vehicle id="car802" type="car" depart="1122.80" departLane="best" departSpeed="max">
        <route edges="right3D3 D3C3 C3B3 B3A3 A3left3" />
    </vehicle>
    <person id="ped1123" depart="1123.00">
        <walk edges="B3top1 C3B3 C3D3 D3D2" />
    </person>
    <person id="ped1124" depart="1124.00">
        <walk edges="B1B0 B0C0 C0bottom2" />
    </person>
    <vehicle id="car803" type="car" depart="1124.20" departLane="best" departSpeed="max">
        <route edges="bottom0A0 A0B0 B0C0 C0C1 C1B1" />
    </vehicle>
    <person id="ped1125" depart="1125.00">
        <walk edges="top0A3 B3A3 C3B3 C2C3 C1C2 C0C1 bottom2C0" />
    </person>
    <vehicle id="car804" type="car" depart="1125.60" departLane="best" departSpeed="max">
        <route edges="top3D3 D3C3 C3B3 B3A3 A3A2" />
    </vehicle>
    <vehicle id="bike201" type="bike_bicycle" depart="1125.60" departLane="best" departSpeed="max">
        <route edges="D1C1 C1C2 C2D2 D2D3 D3C3" />
    </vehicle>
    <person id="ped1126" depart="1126.00">
        <walk edges="D3right3 C3D3 B3C3 A3B3 A3A2" />
    </person>
    <vehicle id="car805" type="car" depart="1127.00" departLane="best" departSpeed="max">
        <route edges="left3A3 A3B3 B3C3 C3D3 D3D2 D2C2" />
    </vehicle>
    <person id="ped1127" depart="1127.00">
        <walk edges="D0D1 D1D2 D2D3 D3C3 C3B3 B3A3 top0A3" />
    </person>
    <person id="ped1128" depart="1128.00">
        <walk edges="A0B0 B1B0 C1B1" />
    </person>
    <vehicle id="car806" type="car" depart="1128.40" departLane="best" departSpeed="max">
        <route edges="left3A3 A3B3 B3C3 C3D3 D3D2 D2D1" />
    </vehicle>
    <person id="ped1129" depart="1129.00">
        <walk edges="C1B1 C1C0 C0bottom2" />
    </person>
    <vehicle id="car807" type="car" depart="1129.80" departLane="best" departSpeed="max">
        <route edges="right1D1 D1C1 C1B1 B1A1 A1A0 A0left0" />
    </vehicle>
    <person id="ped1130" depart="1130.00">
        <walk edges="C0B0 B0B1 B1B2 B2A2 A3A2 left3A3" />
    </person>
    <person id="ped1131" depart="1131.00">
        <walk edges="B1B0 B1B2 B2C2" />
    </person>
    <vehicle id="car808" type="car" depart="1131.20" departLane="best" departSpeed="max">
        <route edges="bottom0A0 A0B0 B0C0 C0bottom2" />
    </vehicle>
    <vehicle id="bike202" type="bike_bicycle" depart="1131.20" departLane="best" departSpeed="max">
        <route edges="D3D2 D2D1 D1D0 D0bottom3" />
    </vehicle>
    <person id="ped1132" depart="1132.00">
        <walk edges="A3A2 B2A2 C2B2 C1C2 C1D1" />
    </person>
    <vehicle id="car809" type="car" depart="1132.60" departLane="best" departSpeed="max">
        <route edges="A2B2 B2B1 B1A1 A1A0 A0B0" />
    </vehicle>
    <person id="ped1133" depart="1133.00">
        <walk edges="C2C3 C3D3" />
    </person>
    <vehicle id="car810" type="car" depart="1134.00" departLane="best" departSpeed="max">
        <route edges="bottom1B0 B0C0 C0D0 D0D1 D1C1" />
    </vehicle>
    <vehicle id="truck54" type="truck_truck" depart="1134.00" departLane="best" departSpeed="max">
        <route edges="right2D2 D2C2 C2B2 B2A2 A2A1 A1B1" />
    </vehicle>
    <vehicle id="moto54" type="moto_motorcycle" depart="1134.00" departLane="best" departSpeed="max">
        <route edges="C1C0 C0B0 B0B1 B1B2 B2A2" />
    </vehicle>
    <person id="ped1134" depart="1134.00">
        <walk edges="B1C1 C0C1 D0C0" />
    </person>
    <person id="ped1135" depart="1135.00">
        <walk edges="right0D0 D0D1 D1C1 C2C1" />
    </person>
    <vehicle id="car811" type="car" depart="1135.40" departLane="best" departSpeed="max">
        <route edges="left0A0 A0A1 A1A2 A2B2 B2C2 C2D2 D2D1" />
    </vehicle>
    <person id="ped1136" depart="1136.00">
        <walk edges="A0left0 B0A0 C0B0 C0C1 C1D1" />
    </person>
    <vehicle id="car812" type="car" depart="1136.80" departLane="best" departSpeed="max">
        <route edges="top0A3 A3A2 A2B2 B2C2 C2D2 D2right2" />
    </vehicle>
    <vehicle id="bike203" type="bike_bicycle" depart="1136.80" departLane="best" departSpeed="max">
        <route edges="top3D3 D3D2" />
    </vehicle>
    <person id="ped1137" depart="1137.00">
        <walk edges="A1A2 B1A1 C1B1 D1C1 D0D1 D0right0" />
    </person>
    <person id="ped1138" depart="1138.00">
        <walk edges="A3A2 A1A2 B1A1" />
    </person>
    <vehicle id="car813" type="car" depart="1138.20" departLane="best" departSpeed="max">
        <route edges="bottom2C0 C0B0 B0A0 A0bottom0" />
    </vehicle>
    <person id="ped1139" depart="1139.00">
        <walk edges="C2B2 B2C2" />
    </person>
    <vehicle id="car814" type="car" depart="1139.60" departLane="best" departSpeed="max">
        <route edges="A3B3 B3C3 C3D3 D3right3" />
    </vehicle>
    <person id="ped1140" depart="1140.00">
        <walk edges="B2A2 A2A3" />
    </person>
    <vehicle id="car815" type="car" depart="1141.00" departLane="best" departSpeed="max">
        <route edges="top1B3 B3B2 B2C2 C2C1 C1B1" />
    </vehicle>
    <person id="ped1141" depart="1141.00">
        <walk edges="B2B1 C1B1 C0C1 bottom2C0" />
    </person>
    <person id="ped1142" depart="1142.00">
        <walk edges="C3D3 B3C3 A3B3 A3A2" />
    </person>
    <vehicle id="car816" type="car" depart="1142.40" departLane="best" departSpeed="max">
        <route edges="A1B1 B1C1 C1C2 C2C3 C3D3 D3right3" />
    </vehicle>
    <vehicle id="bike204" type="bike_bicycle" depart="1142.40" departLane="best" departSpeed="max">
        <route edges="B1B0 B0C0 C0D0 D0D1 D1C1" />
    </vehicle>
    <person id="ped1143" depart="1143.00">
        <walk edges="bottom0A0 A0A1 B1A1 C1B1 C1C2 C2D2" />
    </person>
    <vehicle id="car817" type="car" depart="1143.80" departLane="best" departSpeed="max">
        <route edges="D1C1 C1C2 C2C3 C3D3 D3top3" />
    </vehicle>
    <person id="ped1144" depart="1144.00">
        <walk edges="B0B1 B1A1 A1left1" />
    </person>
    <person id="ped1145" depart="1145.00">
        <walk edges="B2B1 B0B1 B0C0 C0bottom2" />
    </person>
    <vehicle id="car818" type="car" depart="1145.20" departLane="best" departSpeed="max">
        <route edges="left1A1 A1B1 B1C1 C1D1 D1D0 D0right0" />
    </vehicle>
    <person id="ped1146" depart="1146.00">
        <walk edges="A3A2 A1A2 A1B1 B1B0" />
    </person>
    <vehicle id="car819" type="car" depart="1146.60" departLane="best" departSpeed="max">
        <route edges="right0D0 D0C0 C0B0 B0B1 B1B2" />
    </vehicle>
    <person id="ped1147" depart="1147.00">
        <walk edges="B1A1 C1B1 D1C1 right1D1" />
    </person>
    <vehicle id="car820" type="car" depart="1148.00" departLane="best" departSpeed="max">
        <route edges="A3B3 B3B2 B2A2 A2A1" />
    </vehicle>
    <vehicle id="bike205" type="bike_bicycle" depart="1148.00" departLane="best" departSpeed="max">
        <route edges="top3D3 D3C3 C3C2 C2C1" />
    </vehicle>
    <person id="ped1148" depart="1148.00">
        <walk edges="D3C3 D3D2 D2D1 D1D0 C0D0" />
    </person>
    <person id="ped1149" depart="1149.00">
        <walk edges="B2B1 C1B1 D1C1 right1D1" />
    </person>
    <vehicle id="car821" type="car" depart="1149.40" departLane="best" departSpeed="max">
        <route edges="bottom0A0 A0A1 A1A2 A2B2 B2C2 C2D2 D2right2" />
    </vehicle>
    <person id="ped1150" depart="1150.00">
        <walk edges="right0D0 C0D0 B0C0" />
    </person>
    <vehicle id="car822" type="car" depart="1150.80" departLane="best" departSpeed="max">
        <route edges="B2A2 A2A3 A3B3 B3C3 C3D3 D3top3" />
    </vehicle>
    <person id="ped1151" depart="1151.00">
        <walk edges="right0D0 D0D1 D1D2 D2D3" />
    </person>
    <person id="ped1152" depart="1152.00">
        <walk edges="A0bottom0 A1A0 A2A1 A3A2 B3A3 C3B3 D3C3" />
    </person>
    <vehicle id="car823" type="car" depart="1152.20" departLane="best" departSpeed="max">
        <route edges="right0D0 D0C0 C0B0" />
    </vehicle>
    <person id="ped1153" depart="1153.00">
        <walk edges="B2B3 C2B2 D2C2 D3D2" />
    </person>
    <vehicle id="car824" type="car" depart="1153.60" departLane="best" departSpeed="max">
        <route edges="top3D3 D3D2 D2D1 D1D0 D0C0 C0B0 B0A0 A0bottom0" />
    </vehicle>
    <vehicle id="bike206" type="bike_bicycle" depart="1153.60" departLane="best" departSpeed="max">
        <route edges="A2A1 A1B1 B1C1 C1D1 D1D2 D2D3" />
    </vehicle>
    <person id="ped1154" depart="1154.00">
        <walk edges="bottom3D0 D0D1 D1C1 C1B1 B1A1 A1left1" />
    </person>
    <vehicle id="car825" type="car" depart="1155.00" departLane="best" departSpeed="max">
        <route edges="bottom1B0 B0B1 B1C1 C1D1 D1right1" />
    </vehicle>
    <vehicle id="bus33" type="bus_bus" depart="1155.00" departLane="best" departSpeed="max">
        <route edges="D2C2 C2C1 C1D1 D1D0 D0bottom3" />
    </vehicle>
    <vehicle id="truck55" type="truck_truck" depart="1155.00" departLane="best" departSpeed="max">
        <route edges="left0A0 A0A1 A1A2 A2B2 B2C2 C2D2 D2D1" />
    </vehicle>
    <vehicle id="moto55" type="moto_motorcycle" depart="1155.00" departLane="best" departSpeed="max">
        <route edges="right1D1 D1C1 C1C2 C2C3 C3top2" />
    </vehicle>
    <person id="ped1155" depart="1155.00">
        <walk edges="A0bottom0 A1A0" />
    </person>
    <person id="ped1156" depart="1156.00">
        <walk edges="A0A1 A1A2 B2A2 C2B2 C2C3 C3D3" />
    </person>
    <vehicle id="car826" type="car" depart="1156.40" departLane="best" departSpeed="max">
        <route edges="D2C2 C2C1 C1C0 C0D0 D0right0" />
    </vehicle>
    <person id="ped1157" depart="1157.00">
        <walk edges="B1C1 C2C1 C3C2 D3C3 right3D3" />
    </person>
    <vehicle id="car827" type="car" depart="1157.80" departLane="best" departSpeed="max">
        <route edges="top2C3 C3C2 C2C1 C1B1 B1B2" />
    </vehicle>
    <person id="ped1158" depart="1158.00">
        <walk edges="left3A3 A3B3 B2B3 B1B2 C1B1" />
    </person>
    <person id="ped1159" depart="1159.00">
        <walk edges="top1B3 B3B2 B2B1" />
    </person>
    <vehicle id="car828" type="car" depart="1159.20" departLane="best" departSpeed="max">
        <route edges="right2D2 D2C2 C2B2 B2A2 A2A1 A1A0 A0bottom0" />
    </vehicle>
    <vehicle id="bike207" type="bike_bicycle" depart="1159.20" departLane="best" departSpeed="max">
        <route edges="B1B2 B2C2 C2D2 D2D1 D1D0 D0bottom3" />
    </vehicle>
    <person id="ped1160" depart="1160.00">
        <walk edges="top0A3 B3A3 C3B3 D3C3 D2D3 right2D2" />
    </person>
    <vehicle id="car829" type="car" depart="1160.60" departLane="best" departSpeed="max">
        <route edges="C2D2 D2D3 D3top3" />
    </vehicle>
    <person id="ped1161" depart="1161.00">
        <walk edges="B2A2 A2A3" />
    </person>
    <vehicle id="car830" type="car" depart="1162.00" departLane="best" departSpeed="max">
        <route edges="left3A3 A3B3 B3C3 C3top2" />
    </vehicle>
    <person id="ped1162" depart="1162.00">
        <walk edges="bottom1B0 B0B1 C1B1 D1C1 right1D1" />
    </person>
    <person id="ped1163" depart="1163.00">
        <walk edges="left0A0 A1A0 A2A1 A3A2 B3A3 top1B3" />
    </person>
    <vehicle id="car831" type="car" depart="1163.40" departLane="best" departSpeed="max">
        <route edges="B0A0 A0A1 A1A2 A2B2 B2C2 C2D2" />
    </vehicle>
    <person id="ped1164" depart="1164.00">
        <walk edges="top3D3 D3C3 C3B3 B3A3 A3left3" />
    </person>
    <vehicle id="car832" type="car" depart="1164.80" departLane="best" departSpeed="max">
        <route edges="right2D2 D2D1 D1D0 D0bottom3" />
    </vehicle>
    <vehicle id="bike208" type="bike_bicycle" depart="1164.80" departLane="best" departSpeed="max">
        <route edges="A2A1 A1A0 A0B0 B0C0 C0D0" />
    </vehicle>
    <person id="ped1165" depart="1165.00">
        <walk edges="A3left3 B3A3 C3B3 top2C3" />
    </person>
    <person id="ped1166" depart="1166.00">
        <walk edges="C3D3 C2C3 C2D2" />
    </person>
    <vehicle id="car833" type="car" depart="1166.20" departLane="best" departSpeed="max">
        <route edges="B0A0 A0A1 A1left1" />
    </vehicle>
    <person id="ped1167" depart="1167.00">
        <walk edges="A1B1 B1C1 C1D1" />
    </person>
    <vehicle id="car834" type="car" depart="1167.60" departLane="best" departSpeed="max">
        <route edges="right0D0 D0D1 D1D2 D2D3 D3C3 C3C2" />
    </vehicle>
    <person id="ped1168" depart="1168.00">
        <walk edges="B0bottom1 B1B0 B1A1" />
    </person>
    <vehicle id="car835" type="car" depart="1169.00" departLane="best" departSpeed="max">
        <route edges="right1D1 D1C1 C1C0 C0B0 B0A0" />
    </vehicle>
    <person id="ped1169" depart="1169.00">
        <walk edges="C3B3 top1B3" />
    </person>
    <person id="ped1170" depart="1170.00">
        <walk edges="B2B1 A1B1 A1A0 A0left0" />
    </person>
    <vehicle id="car836" type="car" depart="1170.40" departLane="best" departSpeed="max">
        <route edges="D0D1 D1C1 C1B1 B1B0 B0bottom1" />
    </vehicle>
    <vehicle id="bike209" type="bike_bicycle" depart="1170.40" departLane="best" departSpeed="max">
        <route edges="B0C0 C0D0 D0D1 D1D2 D2D3 D3C3 C3C2" />
    </vehicle>
    <person id="ped1171" depart="1171.00">
        <walk edges="top3D3 D3D2" />
    </person>
    <vehicle id="car837" type="car" depart="1171.80" departLane="best" departSpeed="max">
        <route edges="C2D2 D2D1 D1C1 C1B1 B1A1 A1left1" />
    </vehicle>
    <person id="ped1172" depart="1172.00">
        <walk edges="bottom3D0 D0D1 D1D2 D3D2 C3D3" />
    </person>
    <person id="ped1173" depart="1173.00">
        <walk edges="A3B3 A2A3" />
    </person>
    <vehicle id="car838" type="car" depart="1173.20" departLane="best" departSpeed="max">
        <route edges="left0A0 A0B0 B0B1 B1B2 B2A2" />
    </vehicle>
    <person id="ped1174" depart="1174.00">
        <walk edges="left3A3 A3A2 A2A1 left1A1" />
    </person>
    <vehicle id="car839" type="car" depart="1174.60" departLane="best" departSpeed="max">
        <route edges="A1A2 A2B2 B2B1 B1B0 B0bottom1" />
    </vehicle>
    <person id="ped1175" depart="1175.00">
        <walk edges="A1left1 A2A1 A3A2 B3A3 C3B3 D3C3 right3D3" />
    </person>
    <vehicle id="car840" type="car" depart="1176.00" departLane="best" departSpeed="max">
        <route edges="B0B1 B1C1 C1C2 C2B2" />
    </vehicle>
    <vehicle id="truck56" type="truck_truck" depart="1176.00" departLane="best" departSpeed="max">
        <route edges="top2C3 C3C2 C2B2 B2A2 A2A1" />
    </vehicle>
    <vehicle id="moto56" type="moto_motorcycle" depart="1176.00" departLane="best" departSpeed="max">
        <route edges="left1A1 A1B1 B1C1 C1D1 D1D0 D0right0" />
    </vehicle>
    <vehicle id="bike210" type="bike_bicycle" depart="1176.00" departLane="best" departSpeed="max">
        <route edges="D3C3 C3C2 C2C1 C1D1 D1right1" />
    </vehicle>
    <person id="ped1176" depart="1176.00">
        <walk edges="C2C3 C1C2 D1C1" />
    </person>
    <person id="ped1177" depart="1177.00">
        <walk edges="B2C2 C2C1" />
    </person>
    <vehicle id="car841" type="car" depart="1177.40" departLane="best" departSpeed="max">
        <route edges="D1D0 D0C0 C0C1 C1B1 B1B0" />
    </vehicle>
    <person id="ped1178" depart="1178.00">
        <walk edges="D2D1 D2C2 C3C2" />
    </person>
    <vehicle id="car842" type="car" depart="1178.80" departLane="best" departSpeed="max">
        <route edges="C3D3 D3D2 D2D1 D1C1 C1B1 B1B0" />
    </vehicle>
    <person id="ped1179" depart="1179.00">
        <walk edges="C2D2 C1C2 C0C1 bottom2C0" />
    </person>
    <person id="ped1180" depart="1180.00">
        <walk edges="C3B3 C2C3 C1C2 C1D1" />
    </person>
    <vehicle id="car843" type="car" depart="1180.20" departLane="best" departSpeed="max">
        <route edges="B0A0 A0A1 A1A2 A2B2 B2C2 C2D2 D2right2" />
    </vehicle>
    <person id="ped1181" depart="1181.00">
        <walk edges="top3D3 D3D2 C2D2 B2C2 A2B2 A1A2" />
    </person>
    <vehicle id="car844" type="car" depart="1181.60" departLane="best" departSpeed="max">
        <route edges="top1B3 B3C3 C3D3 D3top3" />
    </vehicle>
    <vehicle id="bike211" type="bike_bicycle" depart="1181.60" departLane="best" departSpeed="max">
        <route edges="B1A1 A1A2 A2B2 B2C2 C2D2 D2D3 D3C3" />
    </vehicle>
    <person id="ped1182" depart="1182.00">
        <walk edges="right1D1 C1D1 B1C1 B1B0" />
    </person>
    <vehicle id="car845" type="car" depart="1183.00" departLane="best" departSpeed="max">
        <route edges="left1A1 A1A2 A2A3" />
    </vehicle>
    <person id="ped1183" depart="1183.00">
        <walk edges="B3B2 C2B2 D2C2 D1D2" />
    </person>
    <person id="ped1184" depart="1184.00">
        <walk edges="D0right0 D0D1 D1D2 D2D3 D3right3" />
    </person>
    <vehicle id="car846" type="car" depart="1184.40" departLane="best" departSpeed="max">
        <route edges="D0C0 C0B0 B0B1 B1B2 B2B3 B3top1" />
    </vehicle>
    <person id="ped1185" depart="1185.00">
        <walk edges="C2C3 C1C2 C1D1" />
    </person>
    <vehicle id="car847" type="car" depart="1185.80" departLane="best" departSpeed="max">
        <route edges="A3A2 A2B2 B2C2" />
    </vehicle>
    <person id="ped1186" depart="1186.00">
        <walk edges="B0bottom1 A0B0" />
    </person>
    <person id="ped1187" depart="1187.00">
        <walk edges="C1C2 B1C1 A1B1" />
    </person>
    <vehicle id="car848" type="car" depart="1187.20" departLane="best" departSpeed="max">
        <route edges="bottom1B0 B0B1 B1B2 B2B3 B3top1" />
    </vehicle>
    <vehicle id="bike212" type="bike_bicycle" depart="1187.20" departLane="best" departSpeed="max">
        <route edges="bottom2C0 C0C1 C1C2 C2B2 B2A2 A2A1" />
    </vehicle>
    <person id="ped1188" depart="1188.00">
        <walk edges="A3B3 B3C3 C3D3 D2D3 D1D2 D0D1 right0D0" />
    </person>
    <vehicle id="car849" type="car" depart="1188.60" departLane="best" departSpeed="max">
        <route edges="B1A1 A1A2 A2A3 A3top0" />
    </vehicle>
    <person id="ped1189" depart="1189.00">
        <walk edges="right3D3 D2D3 D2D1" />
    </person>
    <vehicle id="car850" type="car" depart="1190.00" departLane="best" departSpeed="max">
        <route edges="top2C3 C3C2 C2C1 C1B1 B1B0 B0C0" />
    </vehicle>
    <vehicle id="bus34" type="bus_bus" depart="1190.00" departLane="best" departSpeed="max">
        <route edges="bottom3D0 D0D1 D1D2 D2D3 D3right3" />
    </vehicle>
    <person id="ped1190" depart="1190.00">
        <walk edges="B1C1 B0B1 A0B0 left0A0" />
    </person>
    <person id="ped1191" depart="1191.00">
        <walk edges="B1B2 A1B1 A1A0" />
    </person>
    <vehicle id="car851" type="car" depart="1191.40" departLane="best" departSpeed="max">
        <route edges="left2A2 A2B2 B2C2 C2C1 C1D1 D1D2" />
    </vehicle>
    <person id="ped1192" depart="1192.00">
        <walk edges="D2D1 D0D1 D0right0" />
    </person>
    <vehicle id="car852" type="car" depart="1192.80" departLane="best" departSpeed="max">
        <route edges="top3D3 D3D2 D2D1 D1C1 C1B1 B1A1 A1left1" />
    </vehicle>
    <vehicle id="bike213" type="bike_bicycle" depart="1192.80" departLane="best" departSpeed="max">
        <route edges="A2A1 A1B1 B1B0 B0A0 A0A1" />
    </vehicle>
    <person id="ped1193" depart="1193.00">
        <walk edges="B1B0 B2B1 B3B2 B3A3 A3left3" />
    </person>
    <person id="ped1194" depart="1194.00">
        <walk edges="A3left3 top0A3" />
    </person>
    <vehicle id="car853" type="car" depart="1194.20" departLane="best" departSpeed="max">
        <route edges="D1D0 D0C0 C0C1 C1C2 C2C3 C3D3 D3right3" />
    </vehicle>
    <person id="ped1195" depart="1195.00">
        <walk edges="A1B1 C1B1 C2C1" />
    </person>
    <vehicle id="car854" type="car" depart="1195.60" departLane="best" departSpeed="max">
        <route edges="C0C1 C1B1 B1B0 B0A0" />
    </vehicle>
    <person id="ped1196" depart="1196.00">
        <walk edges="C2B2 C3C2 D3C3 right3D3" />
    </person>
    <vehicle id="car855" type="car" depart="1197.00" departLane="best" departSpeed="max">
        <route edges="C3D3 D3D2 D2D1 D1D0 D0C0" />
    </vehicle>
    <vehicle id="truck57" type="truck_truck" depart="1197.00" departLane="best" departSpeed="max">
        <route edges="bottom1B0 B0B1 B1B2 B2B3 B3C3 C3D3 D3right3" />
    </vehicle>
    <vehicle id="moto57" type="moto_motorcycle" depart="1197.00" departLane="best" departSpeed="max">
        <route edges="bottom0A0 A0A1 A1B1 B1C1 C1C2" />
    </vehicle>
    <person id="ped1197" depart="1197.00">
        <walk edges="D1D2 C1D1 B1C1 A1B1 A1A0" />
    </person>
    <person id="ped1198" depart="1198.00">
        <walk edges="top1B3 B3C3" />
    </person>
    <vehicle id="car856" type="car" depart="1198.40" departLane="best" departSpeed="max">
        <route edges="C2B2 B2B1 B1A1" />
    </vehicle>
    <vehicle id="bike214" type="bike_bicycle" depart="1198.40" departLane="best" departSpeed="max">
        <route edges="D2D3 D3C3 C3B3 B3B2 B2B1 B1B0 B0C0" />
    </vehicle>
    <person id="ped1199" depart="1199.00">
        <walk edges="C3C2 C2C1 C1C0 B0C0 A0B0 bottom0A0" />
    </person>
    <vehicle id="car857" type="car" depart="1199.80" departLane="best" departSpeed="max">
        <route edges="right3D3 D3D2 D2D1 D1C1 C1B1 B1B2" />
    </vehicle>
    <person id="ped1200" depart="1200.00">
        <walk edges="D1D2 D1D0 D0bottom3" />
    </person>
    <person id="ped1201" depart="1201.00">
        <walk edges="A1B1 B2B1 B3B2" />
    </person>
    <vehicle id="car858" type="car" depart="1201.20" departLane="best" departSpeed="max">
        <route edges="left1A1 A1B1 B1C1 C1C0 C0bottom2" />
    </vehicle>
    <person id="ped1202" depart="1202.00">
        <walk edges="D0D1 right1D1" />
    </person>
    <vehicle id="car859" type="car" depart="1202.60" departLane="best" departSpeed="max">
        <route edges="left3A3 A3B3 B3C3 C3C2 C2C1 C1C0 C0bottom2" />
    </vehicle>
    <person id="ped1203" depart="1203.00">
        <walk edges="B1B0 A0B0 left0A0" />
    </person>
    <vehicle id="car860" type="car" depart="1204.00" departLane="best" departSpeed="max">
        <route edges="right0D0 D0D1 D1D2 D2D3 D3C3 C3B3 B3A3" />
    </vehicle>
    <vehicle id="bike215" type="bike_bicycle" depart="1204.00" departLane="best" departSpeed="max">
        <route edges="C1B1 B1B2 B2B3 B3C3 C3top2" />
    </vehicle>
    <person id="ped1204" depart="1204.00">
        <walk edges="C3D3 B3C3 A3B3 left3A3" />
    </person>
    <person id="ped1205" depart="1205.00">
        <walk edges="C0B0 C1C0 C2C1 C3C2 D3C3 D3top3" />
    </person>
    <vehicle id="car861" type="car" depart="1205.40" departLane="best" departSpeed="max">
        <route edges="C3D3 D3D2 D2D1 D1D0 D0C0" />
    </vehicle>
    <person id="ped1206" depart="1206.00">
        <walk edges="C0D0 C0C1 C1C2 C2C3" />
    </person>
    <vehicle id="car862" type="car" depart="1206.80" departLane="best" departSpeed="max">
        <route edges="right3D3 D3D2 D2D1 D1D0" />
    </vehicle>
    <person id="ped1207" depart="1207.00">
        <walk edges="C1D1 D2D1 D3D2 top3D3" />
    </person>
    <person id="ped1208" depart="1208.00">
        <walk edges="C0D0 bottom3D0" />
    </person>
    <vehicle id="car863" type="car" depart="1208.20" departLane="best" departSpeed="max">
        <route edges="bottom0A0 A0A1 A1A2 A2A3 A3B3 B3top1" />
    </vehicle>
    <person id="ped1209" depart="1209.00">
        <walk edges="D0bottom3 D0C0 C0C1" />
    </person>
    <vehicle id="car864" type="car" depart="1209.60" departLane="best" departSpeed="max">
        <route edges="left3A3 A3B3 B3C3 C3D3 D3D2 D2D1 D1D0 D0bottom3" />
    </vehicle>
    <vehicle id="bike216" type="bike_bicycle" depart="1209.60" departLane="best" departSpeed="max">
        <route edges="C0B0 B0A0" />
    </vehicle>
    <person id="ped1210" depart="1210.00">
        <walk edges="B0B1 B1B2 B2B3 B3C3" />
    </person>
    <vehicle id="car865" type="car" depart="1211.00" departLane="best" departSpeed="max">
        <route edges="right2D2 D2C2 C2B2 B2A2 A2A1 A1A0 A0left0" />
    </vehicle>
    <person id="ped1211" depart="1211.00">
        <walk edges="D3top3 D3D2 D2D1 C1D1 B1C1" />
    </person>
    <person id="ped1212" depart="1212.00">
        <walk edges="B3A3 B3C3 C2C3 C1C2 C0C1 C0D0 D0bottom3" />
    </person>
    <vehicle id="car866" type="car" depart="1212.40" departLane="best" departSpeed="max">
        <route edges="top3D3 D3C3 C3B3 B3top1" />
    </vehicle>
    <person id="ped1213" depart="1213.00">
        <walk edges="B1C1 B0B1 bottom1B0" />
    </person>
    <vehicle id="car867" type="car" depart="1213.80" departLane="best" departSpeed="max">
        <route edges="top1B3 B3C3 C3D3 D3D2 D2D1 D1D0 D0C0" />
    </vehicle>
    <person id="ped1214" depart="1214.00">
        <walk edges="bottom0A0 A0A1 A1A2 A2A3 top0A3" />
    </person>
    <person id="ped1215" depart="1215.00">
        <walk edges="D2right2 C2D2 C1C2" />
    </person>
    <vehicle id="car868" type="car" depart="1215.20" departLane="best" departSpeed="max">
        <route edges="left0A0 A0B0 B0B1 B1C1 C1D1 D1D0" />
    </vehicle>
    <vehicle id="bike217" type="bike_bicycle" depart="1215.20" departLane="best" departSpeed="max">
        <route edges="D3C3 C3B3 B3top1" />
    </vehicle>
    <person id="ped1216" depart="1216.00">
        <walk edges="A2A3 B2A2 C2B2 D2C2 D1D2 right1D1" />
    </person>
    <vehicle id="car869" type="car" depart="1216.60" departLane="best" departSpeed="max">
        <route edges="left0A0 A0A1 A1A2 A2A3 A3B3 B3C3 C3C2" />
    </vehicle>
    <person id="ped1217" depart="1217.00">
        <walk edges="C0C1 B0C0 A0B0" />
    </person>
    <vehicle id="car870" type="car" depart="1218.00" departLane="best" departSpeed="max">
        <route edges="B0A0 A0A1 A1B1 B1B0 B0C0 C0D0 D0right0" />
    </vehicle>
    <vehicle id="truck58" type="truck_truck" depart="1218.00" departLane="best" departSpeed="max">
        <route edges="top1B3 B3B2 B2B1 B1C1 C1D1 D1right1" />
    </vehicle>
    <vehicle id="moto58" type="moto_motorcycle" depart="1218.00" departLane="best" departSpeed="max">
        <route edges="B0C0 C0C1 C1C2 C2C3 C3top2" />
    </vehicle>
    <person id="ped1218" depart="1218.00">
        <walk edges="right2D2 D1D2 D1right1" />
    </person>
    <person id="ped1219" depart="1219.00">
        <walk edges="B0B1 B1B2 B3B2 A3B3" />
    </person>
    <vehicle id="car871" type="car" depart="1219.40" departLane="best" departSpeed="max">
        <route edges="left3A3 A3B3 B3B2 B2B1 B1B0 B0bottom1" />
    </vehicle>
    <person id="ped1220" depart="1220.00">
        <walk edges="B3top1 A3B3 left3A3" />
    </person>
    <vehicle id="car872" type="car" depart="1220.80" departLane="best" departSpeed="max">
        <route edges="left2A2 A2A1 A1A0 A0bottom0" />
    </vehicle>
    <vehicle id="bike218" type="bike_bicycle" depart="1220.80" departLane="best" departSpeed="max">
        <route edges="B3C3 C3C2 C2D2 D2D3 D3C3" />
    </vehicle>
    <person id="ped1221" depart="1221.00">
        <walk edges="A0B0 B0C0" />
    </person>
    <person id="ped1222" depart="1222.00">
        <walk edges="D1D0 D2D1 D2C2 C2B2 B3B2 A3B3" />
    </person>
    <vehicle id="car873" type="car" depart="1222.20" departLane="best" departSpeed="max">
        <route edges="bottom0A0 A0B0 B0C0 C0D0 D0right0" />
    </vehicle>
    <person id="ped1223" depart="1223.00">
        <walk edges="C1C2 C2C3 C3B3 B3A3 A3left3" />
    </person>
    <vehicle id="car874" type="car" depart="1223.60" departLane="best" departSpeed="max">
        <route edges="top3D3 D3C3 C3B3 B3B2 B2C2" />
    </vehicle>
    <person id="ped1224" depart="1224.00">
        <walk edges="left0A0 A1A0" />
    </person>
    <vehicle id="car875" type="car" depart="1225.00" departLane="best" departSpeed="max">
        <route edges="A0B0 B0B1 B1B2 B2B3 B3A3 A3left3" />
    </vehicle>
    <vehicle id="bus35" type="bus_bus" depart="1225.00" departLane="best" departSpeed="max">
        <route edges="top0A3 A3A2 A2B2 B2B1 B1B0" />
    </vehicle>
    <person id="ped1225" depart="1225.00">
        <walk edges="A3left3 A3B3 B3C3 C2C3 C2D2" />
    </person>
    <person id="ped1226" depart="1226.00">
        <walk edges="C2B2 C3C2 D3C3" />
    </person>
    <vehicle id="car876" type="car" depart="1226.40" departLane="best" departSpeed="max">
        <route edges="left1A1 A1B1 B1C1 C1C0" />
    </vehicle>
    <vehicle id="bike219" type="bike_bicycle" depart="1226.40" departLane="best" departSpeed="max">
        <route edges="C0D0 D0D1 D1C1 C1B1 B1B2" />
    </vehicle>
    <person id="ped1227" depart="1227.00">
        <walk edges="D2D3 D3C3 C3B3 B3A3 A3top0" />
    </person>
    <vehicle id="car877" type="car" depart="1227.80" departLane="best" departSpeed="max">
        <route edges="bottom1B0 B0B1 B1B2" />
    </vehicle>
    <person id="ped1228" depart="1228.00">
        <walk edges="top2C3 C2C3 C2D2" />
    </person>
    <person id="ped1229" depart="1229.00">
        <walk edges="C2C1 D2C2 D3D2" />
    </person>
    <vehicle id="car878" type="car" depart="1229.20" departLane="best" departSpeed="max">
        <route edges="bottom3D0 D0C0 C0B0 B0bottom1" />
    </vehicle>
    <person id="ped1230" depart="1230.00">
        <walk edges="A2B2 A1A2 A0A1 B0A0" />
    </person>
    <vehicle id="car879" type="car" depart="1230.60" departLane="best" departSpeed="max">
        <route edges="bottom1B0 B0B1 B1B2 B2B3 B3C3 C3D3 D3top3" />
    </vehicle>
    <person id="ped1231" depart="1231.00">
        <walk edges="C2C3 C2C1 C1C0 C0bottom2" />
    </person>
    <vehicle id="car880" type="car" depart="1232.00" departLane="best" departSpeed="max">
        <route edges="B1B0 B0C0 C0D0 D0D1 D1D2 D2D3 D3right3" />
    </vehicle>
    <vehicle id="bike220" type="bike_bicycle" depart="1232.00" departLane="best" departSpeed="max">
        <route edges="D2D3 D3C3 C3B3 B3B2 B2B1" />
    </vehicle>
    <person id="ped1232" depart="1232.00">
        <walk edges="D2C2 B2C2 A2B2 A2A1" />
    </person>
    <person id="ped1233" depart="1233.00">
        <walk edges="B1B2 A1B1 A1A0" />
    </person>
    <vehicle id="car881" type="car" depart="1233.40" departLane="best" departSpeed="max">
        <route edges="B2B1 B1A1 A1A2 A2A3 A3top0" />
    </vehicle>
    <person id="ped1234" depart="1234.00">
        <walk edges="C1B1 B1B0 B0A0" />
    </person>
    <vehicle id="car882" type="car" depart="1234.80" departLane="best" departSpeed="max">
        <route edges="bottom2C0 C0C1 C1C2 C2B2 B2A2 A2left2" />
    </vehicle>
    <person id="ped1235" depart="1235.00">
        <walk edges="C2D2 C3C2 C3B3 B3A3 A3top0" />
    </person>
    <person id="ped1236" depart="1236.00">
        <walk edges="D2C2 C2B2" />
    </person>
    <vehicle id="car883" type="car" depart="1236.20" departLane="best" departSpeed="max">
        <route edges="bottom2C0 C0C1 C1C2 C2C3 C3B3 B3top1" />
    </vehicle>
    <person id="ped1237" depart="1237.00">
        <walk edges="C3D3 D2D3 D1D2 D0D1" />
    </person>
    <vehicle id="car884" type="car" depart="1237.60" departLane="best" departSpeed="max">
        <route edges="bottom1B0 B0C0 C0D0 D0D1" />
    </vehicle>
    <vehicle id="bike221" type="bike_bicycle" depart="1237.60" departLane="best" departSpeed="max">
        <route edges="D1D2 D2D3 D3top3" />
    </vehicle>
    <person id="ped1238" depart="1238.00">
        <walk edges="B0B1 B1B2 B2A2" />
    </person>
    <vehicle id="car885" type="car" depart="1239.00" departLane="best" departSpeed="max">
        <route edges="D1C1 C1B1 B1A1 A1A2 A2A3 A3top0" />
    </vehicle>
    <vehicle id="truck59" type="truck_truck" depart="1239.00" departLane="best" departSpeed="max">
        <route edges="C2B2 B2A2 A2A3 A3top0" />
    </vehicle>
    <vehicle id="moto59" type="moto_motorcycle" depart="1239.00" departLane="best" departSpeed="max">
        <route edges="right0D0 D0D1 D1D2 D2D3 D3top3" />
    </vehicle>
    <person id="ped1239" depart="1239.00">
        <walk edges="right1D1 C1D1 B1C1 A1B1" />
    </person>
    <person id="ped1240" depart="1240.00">
        <walk edges="A0bottom0 bottom0A0" />
    </person>
    <vehicle id="car886" type="car" depart="1240.40" departLane="best" departSpeed="max">
        <route edges="right3D3 D3C3 C3B3 B3A3 A3A2 A2A1 A1B1" />
    </vehicle>
    <person id="ped1241" depart="1241.00">
        <walk edges="D2right2 C2D2 B2C2 A2B2" />
    </person>
    <vehicle id="car887" type="car" depart="1241.80" departLane="best" departSpeed="max">
        <route edges="top0A3 A3B3 B3C3 C3D3" />
    </vehicle>
    <person id="ped1242" depart="1242.00">
        <walk edges="C0D0 C0C1 D1C1" />
    </person>
    <person id="ped1243" depart="1243.00">
        <walk edges="A1left1 A2A1 B2A2 B3B2" />
    </person>
    <vehicle id="car888" type="car" depart="1243.20" departLane="best" departSpeed="max">
        <route edges="top3D3 D3C3 C3B3 B3A3 A3left3" />
    </vehicle>
    <vehicle id="bike222" type="bike_bicycle" depart="1243.20" departLane="best" departSpeed="max">
        <route edges="B1A1 A1A0 A0B0 B0C0 C0D0 D0D1 D1D2" />
    </vehicle>
    <person id="ped1244" depart="1244.00">
        <walk edges="D2C2 D2D1 D1D0 D0C0" />
    </person>
    <vehicle id="car889" type="car" depart="1244.60" departLane="best" departSpeed="max">
        <route edges="B3B2 B2A2 A2A1" />
    </vehicle>
    <person id="ped1245" depart="1245.00">
        <walk edges="bottom0A0 A0A1 B1A1 B1B2" />
    </person>
    <vehicle id="car890" type="car" depart="1246.00" departLane="best" departSpeed="max">
        <route edges="left0A0 A0B0 B0C0 C0D0 D0D1 D1D2 D2D3 D3right3" />
    </vehicle>
    <person id="ped1246" depart="1246.00">
        <walk edges="D0C0 D1D0" />
    </person>
    <person id="ped1247" depart="1247.00">
        <walk edges="bottom3D0 D0D1 D1C1 C2C1" />
    </person>
    <vehicle id="car891" type="car" depart="1247.40" departLane="best" departSpeed="max">
        <route edges="left1A1 A1B1 B1B0" />
    </vehicle>
    <person id="ped1248" depart="1248.00">
        <walk edges="left3A3 B3A3 C3B3 top2C3" />
    </person>
    <vehicle id="car892" type="car" depart="1248.80" departLane="best" departSpeed="max">
        <route edges="right0D0 D0C0 C0B0 B0A0 A0A1 A1A2 A2left2" />
    </vehicle>
    <vehicle id="bike223" type="bike_bicycle" depart="1248.80" departLane="best" departSpeed="max">
        <route edges="D0D1 D1D2 D2C2 C2B2 B2B3" />
    </vehicle>
    <person id="ped1249" depart="1249.00">
        <walk edges="D3D2 D2right2" />
    </person>
    <person id="ped1250" depart="1250.00">
        <walk edges="D0D1 D1D2 D2D3 D3right3" />
    </person>
    <vehicle id="car893" type="car" depart="1250.20" departLane="best" departSpeed="max">
        <route edges="D1D0 D0C0 C0B0 B0B1 B1B2 B2B3 B3C3" />
    </vehicle>
    <person id="ped1251" depart="1251.00">
        <walk edges="C3top2 D3C3 D2D3 right2D2" />
    </person>
    <vehicle id="car894" type="car" depart="1251.60" departLane="best" departSpeed="max">
        <route edges="bottom3D0 D0D1 D1D2 D2D3 D3C3 C3C2" />
    </vehicle>
    <person id="ped1252" depart="1252.00">
        <walk edges="D0D1 D1C1 C1B1 B1A1 A2A1" />
    </person>
    <vehicle id="car895" type="car" depart="1253.00" departLane="best" departSpeed="max">
        <route edges="left1A1 A1B1 B1C1 C1C2 C2C3" />
    </vehicle>
    <person id="ped1253" depart="1253.00">
        <walk edges="B2A2 A1A2 A0A1 left0A0" />
    </person>
    <person id="ped1254" depart="1254.00">
        <walk edges="A2A3 B2A2 B2C2 C2C1" />
    </person>
    <vehicle id="car896" type="car" depart="1254.40" departLane="best" departSpeed="max">
        <route edges="left1A1 A1B1 B1B0 B0bottom1" />
    </vehicle>
    <vehicle id="bike224" type="bike_bicycle" depart="1254.40" departLane="best" departSpeed="max">
        <route edges="B0A0 A0A1 A1B1 B1C1 C1D1 D1D2" />
    </vehicle>
    <person id="ped1255" depart="1255.00">
        <walk edges="top0A3 B3A3 B2B3 B1B2 B0B1 bottom1B0" />
    </person>
    <vehicle id="car897" type="car" depart="1255.80" departLane="best" departSpeed="max">
        <route edges="top0A3 A3A2 A2B2 B2C2 C2D2" />
    </vehicle>
    <person id="ped1256" depart="1256.00">
        <walk edges="top2C3 C2C3 C2D2 D2D1" />
    </person>
    <person id="ped1257" depart="1257.00">
        <walk edges="A0left0 A1A0 A2A1 A3A2 B3A3 C3B3 D3C3 right3D3" />
    </person>
    <vehicle id="car898" type="car" depart="1257.20" departLane="best" departSpeed="max">
        <route edges="right3D3 D3D2 D2D1 D1D0 D0bottom3" />
    </vehicle>
    <person id="ped1258" depart="1258.00">
        <walk edges="D3right3 D2D3 D1D2 C1D1 C0C1" />
    </person>
    <vehicle id="car899" type="car" depart="1258.60" departLane="best" departSpeed="max">
        <route edges="D0C0 C0C1 C1C2 C2C3" />
    </vehicle>
    <person id="ped1259" depart="1259.00">
        <walk edges="C0D0 D1D0 D1D2" />
    </person>
    <vehicle id="car900" type="car" depart="1260.00" departLane="best" departSpeed="max">
        <route edges="B0A0 A0A1 A1left1" />
    </vehicle>
    <vehicle id="bus36" type="bus_bus" depart="1260.00" departLane="best" departSpeed="max">
        <route edges="right0D0 D0C0 C0B0 B0A0 A0left0" />
    </vehicle>
    <vehicle id="truck60" type="truck_truck" depart="1260.00" departLane="best" departSpeed="max">
        <route edges="B2B3 B3A3 A3left3" />
    </vehicle>
    <vehicle id="moto60" type="moto_motorcycle" depart="1260.00" departLane="best" departSpeed="max">
        <route edges="top0A3 A3B3 B3C3 C3top2" />
    </vehicle>
    <vehicle id="bike225" type="bike_bicycle" depart="1260.00" departLane="best" departSpeed="max">
        <route edges="C0D0 D0D1 D1D2 D2D3" />
    </vehicle>
    <person id="ped1260" depart="1260.00">
        <walk edges="bottom2C0 C0C1 C1B1 B1A1 A2A1 left2A2" />
    </person>
    <person id="ped1261" depart="1261.00">
        <walk edges="top0A3 A3A2" />
    </person>
    <vehicle id="car901" type="car" depart="1261.40" departLane="best" departSpeed="max">
        <route edges="B1B2 B2B3 B3A3 A3top0" />
    </vehicle>
    <person id="ped1262" depart="1262.00">
        <walk edges="C0C1 C0B0 B0A0" />
    </person>
    <vehicle id="car902" type="car" depart="1262.80" departLane="best" departSpeed="max">
        <route edges="B3C3 C3D3 D3D2 D2D1 D1D0 D0C0" />
    </vehicle>
    <person id="ped1263" depart="1263.00">
        <walk edges="C0B0 C1C0 C2C1 D2C2 D2D3 D3right3" />
    </person>
    <person id="ped1264" depart="1264.00">
        <walk edges="C0C1 C0D0 D0bottom3" />
    </person>
    <vehicle id="car903" type="car" depart="1264.20" departLane="best" departSpeed="max">
        <route edges="bottom3D0 D0D1 D1D2 D2C2 C2B2 B2B1" />
    </vehicle>
    <person id="ped1265" depart="1265.00">
        <walk edges="B0B1 B1B2 B2B3 B3A3 top0A3" />
    </person>
    <vehicle id="car904" type="car" depart="1265.60" departLane="best" departSpeed="max">
        <route edges="B2A2 A2A1 A1B1 B1B0" />
    </vehicle>
    <vehicle id="bike226" type="bike_bicycle" depart="1265.60" departLane="best" departSpeed="max">
        <route edges="left3A3 A3B3 B3B2 B2B1 B1A1 A1A2" />
    </vehicle>
    <person id="ped1266" depart="1266.00">
        <walk edges="D1D2 D2C2 C2B2 B2A2 A3A2" />
    </person>
    <vehicle id="car905" type="car" depart="1267.00" departLane="best" departSpeed="max">
        <route edges="right0D0 D0C0 C0C1 C1C2 C2C3 C3D3" />
    </vehicle>
    <person id="ped1267" depart="1267.00">
        <walk edges="D0bottom3 right0D0" />
    </person>
    <person id="ped1268" depart="1268.00">
        <walk edges="A3top0 B3A3 C3B3 C2C3 C1C2 C1D1 D1D0" />
    </person>
    <vehicle id="car906" type="car" depart="1268.40" departLane="best" departSpeed="max">
        <route edges="top3D3 D3D2 D2D1 D1D0 D0C0 C0bottom2" />
    </vehicle>
    <person id="ped1269" depart="1269.00">
        <walk edges="D2D3 D2D1 C1D1 B1C1 B1B0" />
    </person>
    <vehicle id="car907" type="car" depart="1269.80" departLane="best" departSpeed="max">
        <route edges="bottom2C0 C0C1 C1B1 B1A1 A1left1" />
    </vehicle>
    <person id="ped1270" depart="1270.00">
        <walk edges="B3C3 B2B3 B1B2 B1B0" />
    </person>
    <person id="ped1271" depart="1271.00">
        <walk edges="A2A3 A1A2 A0A1 A0B0 B0bottom1" />
    </person>
    <vehicle id="car908" type="car" depart="1271.20" departLane="best" departSpeed="max">
        <route edges="D1C1 C1C2 C2C3 C3B3 B3B2" />
    </vehicle>
    <vehicle id="bike227" type="bike_bicycle" depart="1271.20" departLane="best" departSpeed="max">
        <route edges="D1D2 D2C2 C2B2 B2B3" />
    </vehicle>
    <person id="ped1272" depart="1272.00">
        <walk edges="B1C1 D1C1 right1D1" />
    </person>
    <vehicle id="car909" type="car" depart="1272.60" departLane="best" departSpeed="max">
        <route edges="A2A3 A3B3 B3B2 B2B1 B1B0 B0bottom1" />
    </vehicle>
    <person id="ped1273" depart="1273.00">
        <walk edges="B0B1 B1B2 B2C2" />
    </person>
    <vehicle id="car910" type="car" depart="1274.00" departLane="best" departSpeed="max">
        <route edges="bottom3D0 D0D1 D1D2 D2D3 D3C3 C3B3 B3top1" />
    </vehicle>
    <person id="ped1274" depart="1274.00">
        <walk edges="B0A0 B1B0 B2B1 B3B2 C3B3 D3C3" />
    </person>
    <person id="ped1275" depart="1275.00">
        <walk edges="D2D3 D1D2 D0D1 bottom3D0" />
    </person>
    <vehicle id="car911" type="car" depart="1275.40" departLane="best" departSpeed="max">
        <route edges="left3A3 A3B3 B3B2 B2B1" />
    </vehicle>
    <person id="ped1276" depart="1276.00">
        <walk edges="B0B1 B1B2 B2A2 A2left2" />
    </person>
    <vehicle id="car912" type="car" depart="1276.80" departLane="best" departSpeed="max">
        <route edges="right3D3 D3C3 C3B3 B3top1" />
    </vehicle>
    <vehicle id="bike228" type="bike_bicycle" depart="1276.80" departLane="best" departSpeed="max">
        <route edges="C3B3 B3A3 A3A2 A2A1 A1A0 A0left0" />
    </vehicle>
    <person id="ped1277" depart="1277.00">
        <walk edges="B1C1 B0B1 A0B0 A0bottom0" />
    </person>
    <person id="ped1278" depart="1278.00">
        <walk edges="B2B3 B2B1 B1B0" />
    </person>
    <vehicle id="car913" type="car" depart="1278.20" departLane="best" departSpeed="max">
        <route edges="right1D1 D1C1 C1B1 B1A1 A1A2 A2A3 A3top0" />
    </vehicle>
    <person id="ped1279" depart="1279.00">
        <walk edges="A0B0 B1B0 B2B1 B3B2" />
    </person>
    <vehicle id="car914" type="car" depart="1279.60" departLane="best" departSpeed="max">
        <route edges="C3B3 B3B2 B2B1 B1B0 B0C0 C0bottom2" />
    </vehicle>
    <person id="ped1280" depart="1280.00">
        <walk edges="D1right1 D2D1 D3D2" />
    </person>
    <vehicle id="car915" type="car" depart="1281.00" departLane="best" departSpeed="max">
        <route edges="left0A0 A0A1 A1B1" />
    </vehicle>
    <vehicle id="truck61" type="truck_truck" depart="1281.00" departLane="best" departSpeed="max">
        <route edges="bottom0A0 A0B0 B0C0 C0D0 D0D1 D1D2" />
    </vehicle>
    <vehicle id="moto61" type="moto_motorcycle" depart="1281.00" departLane="best" departSpeed="max">
        <route edges="left1A1 A1B1 B1C1 C1D1 D1D2 D2D3 D3right3" />
    </vehicle>
    <person id="ped1281" depart="1281.00">
        <walk edges="top0A3 B3A3 C3B3 C2C3 C1C2" />
    </person>
    <person id="ped1282" depart="1282.00">
        <walk edges="D2D3 C3D3 B3C3 A3B3" />
    </person>
    <vehicle id="car916" type="car" depart="1282.40" departLane="best" departSpeed="max">
        <route edges="B1B0 B0C0 C0D0 D0right0" />
    </vehicle>
    <vehicle id="bike229" type="bike_bicycle" depart="1282.40" departLane="best" departSpeed="max">
        <route edges="B0C0 C0C1 C1B1 B1B0 B0A0 A0A1" />
    </vehicle>
    <person id="ped1283" depart="1283.00">
        <walk edges="C1C0 B1C1 A1B1 A1A0" />
    </person>
    <vehicle id="car917" type="car" depart="1283.80" departLane="best" departSpeed="max">
        <route edges="right3D3 D3C3 C3B3 B3B2 B2B1 B1B0 B0bottom1" />
    </vehicle>
    <person id="ped1284" depart="1284.00">
        <walk edges="C3D3 B3C3 B2B3" />
    </person>
    <person id="ped1285" depart="1285.00">
        <walk edges="D1C1 B1C1 A1B1 A1A0 A0left0" />
    </person>
    <vehicle id="car918" type="car" depart="1285.20" departLane="best" departSpeed="max">
        <route edges="right3D3 D3C3 C3B3 B3A3 A3A2 A2A1 A1A0 A0bottom0" />
    </vehicle>
    <person id="ped1286" depart="1286.00">
        <walk edges="D1D2 D1C1 C1C2" />
    </person>
    <vehicle id="car919" type="car" depart="1286.60" departLane="best" departSpeed="max">
        <route edges="top3D3 D3D2 D2D1 D1C1 C1B1 B1A1 A1A2" />
    </vehicle>
    <person id="ped1287" depart="1287.00">
        <walk edges="D3D2 D2D1 C1D1 B1C1 B1B0" />
    </person>
    <vehicle id="car920" type="car" depart="1288.00" departLane="best" departSpeed="max">
        <route edges="right3D3 D3D2 D2D1 D1D0 D0right0" />
    </vehicle>
    <vehicle id="bike230" type="bike_bicycle" depart="1288.00" departLane="best" departSpeed="max">
        <route edges="A2A3 A3B3 B3C3 C3C2 C2C1 C1C0 C0D0 D0D1" />
    </vehicle>
    <person id="ped1288" depart="1288.00">
        <walk edges="A1A2 A2A3 A3left3" />
    </person>
    <person id="ped1289" depart="1289.00">
        <walk edges="C0C1 C1C2 C2C3 C3D3" />
    </person>
    <vehicle id="car921" type="car" depart="1289.40" departLane="best" departSpeed="max">
        <route edges="D0C0 C0C1 C1C2 C2D2 D2D3 D3top3" />
    </vehicle>
    <person id="ped1290" depart="1290.00">
        <walk edges="D1C1 D1D0 D0bottom3" />
    </person>
    <vehicle id="car922" type="car" depart="1290.80" departLane="best" departSpeed="max">
        <route edges="right3D3 D3C3 C3B3 B3A3" />
    </vehicle>
    <person id="ped1291" depart="1291.00">
        <walk edges="C0bottom2 C1C0 C2C1 C3C2 top2C3" />
    </person>
    <person id="ped1292" depart="1292.00">
        <walk edges="D2right2 D2C2 C2B2 B2A2 A2left2" />
    </person>
    <vehicle id="car923" type="car" depart="1292.20" departLane="best" departSpeed="max">
        <route edges="top3D3 D3D2 D2D1 D1D0 D0right0" />
    </vehicle>
    <person id="ped1293" depart="1293.00">
        <walk edges="D0bottom3 D1D0 D2D1 C2D2" />
    </person>
    <vehicle id="car924" type="car" depart="1293.60" departLane="best" departSpeed="max">
        <route edges="left1A1 A1B1 B1B0 B0bottom1" />
    </vehicle>
    <vehicle id="bike231" type="bike_bicycle" depart="1293.60" departLane="best" departSpeed="max">
        <route edges="left1A1 A1A2 A2A3 A3B3" />
    </vehicle>
    <person id="ped1294" depart="1294.00">
        <walk edges="B3A3 B3C3 C2C3 C1C2 C0C1 C0D0" />
    </person>
    <vehicle id="car925" type="car" depart="1295.00" departLane="best" departSpeed="max">
        <route edges="right0D0 D0D1 D1D2 D2D3 D3C3 C3B3" />
    </vehicle>
    <vehicle id="bus37" type="bus_bus" depart="1295.00" departLane="best" departSpeed="max">
        <route edges="C0D0 D0D1 D1D2 D2D3 D3right3" />
    </vehicle>
    <person id="ped1295" depart="1295.00">
        <walk edges="C1C0 C1C2 C2C3 D3C3 D3top3" />
    </person>
    <person id="ped1296" depart="1296.00">
        <walk edges="A3top0 A3B3 B3B2" />
    </person>
    <vehicle id="car926" type="car" depart="1296.40" departLane="best" departSpeed="max">
        <route edges="B3A3 A3A2 A2A1 A1left1" />
    </vehicle>
    <person id="ped1297" depart="1297.00">
        <walk edges="A1A0 A1A2 A2A3 B3A3 C3B3" />
    </person>
    <vehicle id="car927" type="car" depart="1297.80" departLane="best" departSpeed="max">
        <route edges="C0D0 D0D1 D1D2 D2C2 C2B2 B2A2 A2left2" />
    </vehicle>
    <person id="ped1298" depart="1298.00">
        <walk edges="A1A2 A2A3 B3A3 C3B3 C3top2" />
    </person>
    <person id="ped1299" depart="1299.00">
        <walk edges="B1B0 A0B0 bottom0A0" />
    </person>
    <vehicle id="car928" type="car" depart="1299.20" departLane="best" departSpeed="max">
        <route edges="A2B2 B2B1 B1B0 B0bottom1" />
    </vehicle>
    <vehicle id="bike232" type="bike_bicycle" depart="1299.20" departLane="best" departSpeed="max">
        <route edges="top2C3 C3C2 C2C1 C1C0 C0B0 B0A0 A0left0" />
    </vehicle>
    <person id="ped1300" depart="1300.00">
        <walk edges="B2B3 B2B1 B1A1" />
    </person>
    <vehicle id="car929" type="car" depart="1300.60" departLane="best" departSpeed="max">
        <route edges="C3B3 B3B2 B2B1 B1B0 B0C0 C0bottom2" />
    </vehicle>
    <person id="ped1301" depart="1301.00">
        <walk edges="C2C3 C3D3 D3right3" />
    </person>
    <vehicle id="car930" type="car" depart="1302.00" departLane="best" departSpeed="max">
        <route edges="C3D3 D3D2 D2C2 C2C3 C3B3 B3A3 A3left3" />
    </vehicle>
    <vehicle id="truck62" type="truck_truck" depart="1302.00" departLane="best" departSpeed="max">
        <route edges="left3A3 A3A2 A2B2" />
    </vehicle>
    <vehicle id="moto62" type="moto_motorcycle" depart="1302.00" departLane="best" departSpeed="max">
        <route edges="B1B2 B2C2 C2C1 C1C0 C0bottom2" />
    </vehicle>
    <person id="ped1302" depart="1302.00">
        <walk edges="right1D1 D1C1 C1C2" />
    </person>
    <person id="ped1303" depart="1303.00">
        <walk edges="B0A0 C0B0 C1C0" />
    </person>
    <vehicle id="car931" type="car" depart="1303.40" departLane="best" departSpeed="max">
        <route edges="top0A3 A3B3 B3C3 C3D3 D3top3" />
    </vehicle>
    <person id="ped1304" depart="1304.00">
        <walk edges="B0C0 A0B0 bottom0A0" />
    </person>
    <vehicle id="car932" type="car" depart="1304.80" departLane="best" departSpeed="max">
        <route edges="left3A3 A3A2 A2A1 A1A0" />
    </vehicle>
    <vehicle id="bike233" type="bike_bicycle" depart="1304.80" departLane="best" departSpeed="max">
        <route edges="A1A0 A0B0 B0B1 B1B2 B2B3 B3C3 C3C2" />
    </vehicle>
    <person id="ped1305" depart="1305.00">
        <walk edges="C1B1 A1B1 A1A0" />
    </person>
    <person id="ped1306" depart="1306.00">
        <walk edges="A1A2 B1A1 C1B1 D1C1 D0D1 bottom3D0" />
    </person>
    <vehicle id="car933" type="car" depart="1306.20" departLane="best" departSpeed="max">
        <route edges="top3D3 D3D2 D2D1 D1C1" />
    </vehicle>
    <person id="ped1307" depart="1307.00">
        <walk edges="left2A2 A2B2 B2C2 C2D2 D1D2 D0D1" />
    </person>
    <vehicle id="car934" type="car" depart="1307.60" departLane="best" departSpeed="max">
        <route edges="top1B3 B3C3 C3D3 D3top3" />
    </vehicle>
    <person id="ped1308" depart="1308.00">
        <walk edges="D0C0 D1D0 D1C1" />
    </person>
    <vehicle id="car935" type="car" depart="1309.00" departLane="best" departSpeed="max">
        <route edges="top0A3 A3A2 A2A1 A1left1" />
    </vehicle>
    <person id="ped1309" depart="1309.00">
        <walk edges="B2A2 B1B2 B0B1" />
    </person>
    <person id="ped1310" depart="1310.00">
        <walk edges="C0D0 C0B0 B0B1" />
    </person>
    <vehicle id="car936" type="car" depart="1310.40" departLane="best" departSpeed="max">
        <route edges="right1D1 D1C1 C1C2 C2C3 C3top2" />
    </vehicle>
    <vehicle id="bike234" type="bike_bicycle" depart="1310.40" departLane="best" departSpeed="max">
        <route edges="C1D1 D1D0 D0C0 C0B0" />
    </vehicle>
    <person id="ped1311" depart="1311.00">
        <walk edges="B0A0 B1B0 B2B1 C2B2" />
    </person>
    <vehicle id="car937" type="car" depart="1311.80" departLane="best" departSpeed="max">
        <route edges="bottom1B0 B0B1 B1B2 B2B3 B3C3 C3C2" />
    </vehicle>
    <person id="ped1312" depart="1312.00">
        <walk edges="C3B3 C3D3 D2D3 D1D2" />
    </person>
    <person id="ped1313" depart="1313.00">
        <walk edges="A1A2 A3A2 left3A3" />
    </person>
    <vehicle id="car938" type="car" depart="1313.20" departLane="best" departSpeed="max">
        <route edges="top0A3 A3A2 A2A1 A1A0 A0left0" />
    </vehicle>
    <person id="ped1314" depart="1314.00">
        <walk edges="D1D2 C1D1 B1C1" />
    </person>
    <vehicle id="car939" type="car" depart="1314.60" departLane="best" departSpeed="max">
        <route edges="bottom3D0 D0D1 D1D2 D2D3 D3C3 C3B3 B3A3 A3top0" />
    </vehicle>
    <person id="ped1315" depart="1315.00">
        <walk edges="right2D2 D2D3 D3C3 C3B3" />
    </person>
    <vehicle id="car940" type="car" depart="1316.00" departLane="best" departSpeed="max">
        <route edges="top2C3 C3C2 C2C1 C1C0 C0B0 B0bottom1" />
    </vehicle>
    <vehicle id="bike235" type="bike_bicycle" depart="1316.00" departLane="best" departSpeed="max">
        <route edges="B2C2 C2D2 D2D3 D3C3" />
    </vehicle>
    <person id="ped1316" depart="1316.00">
        <walk edges="right3D3 D2D3 C2D2" />
    </person>
    <person id="ped1317" depart="1317.00">
        <walk edges="C1C0 C1C2 D2C2" />
    </person>
    <vehicle id="car941" type="car" depart="1317.40" departLane="best" departSpeed="max">
        <route edges="top2C3 C3C2 C2C1 C1C0 C0B0 B0B1" />
    </vehicle>
    <person id="ped1318" depart="1318.00">
        <walk edges="left3A3 A3B3 B2B3 B1B2 B0B1 B0C0 C0bottom2" />
    </person>
    <vehicle id="car942" type="car" depart="1318.80" departLane="best" departSpeed="max">
        <route edges="A0A1 A1B1 B1C1 C1C0 C0D0 D0right0" />
    </vehicle>
    <person id="ped1319" depart="1319.00">
        <walk edges="B3A3 B3B2 B2B1 B1B0" />
    </person>
    <person id="ped1320" depart="1320.00">
        <walk edges="right1D1 D1D2 D2D3 D3C3 C3B3" />
    </person>
    <vehicle id="car943" type="car" depart="1320.20" departLane="best" departSpeed="max">
        <route edges="bottom2C0 C0C1 C1C2 C2C3 C3top2" />
    </vehicle>
    <person id="ped1321" depart="1321.00">
        <walk edges="D1right1 D1C1 C2C1 B2C2" />
    </person>
    <vehicle id="car944" type="car" depart="1321.60" departLane="best" departSpeed="max">
        <route edges="D2D3 D3C3 C3B3 B3A3 A3A2 A2A1 A1A0 A0left0" />
    </vehicle>
    <vehicle id="bike236" type="bike_bicycle" depart="1321.60" departLane="best" departSpeed="max">
        <route edges="C3C2 C2C1 C1C0 C0B0 B0A0 A0left0" />
    </vehicle>
    <person id="ped1322" depart="1322.00">
        <walk edges="B1A1 A0A1 left0A0" />
    </person>
    <vehicle id="car945" type="car" depart="1323.00" departLane="best" departSpeed="max">
        <route edges="left0A0 A0A1 A1A2 A2left2" />
    </vehicle>
    <vehicle id="truck63" type="truck_truck" depart="1323.00" departLane="best" departSpeed="max">
        <route edges="right2D2 D2D1 D1D0 D0C0" />
    </vehicle>
    <vehicle id="moto63" type="moto_motorcycle" depart="1323.00" departLane="best" departSpeed="max">
        <route edges="right3D3 D3C3 C3B3 B3A3 A3A2 A2A1 A1A0 A0bottom0" />
    </vehicle>
    <person id="ped1323" depart="1323.00">
        <walk edges="top3D3 D3D2 D2D1 D1C1" />
    </person>
    <person id="ped1324" depart="1324.00">
        <walk edges="D0C0 C0C1 C1C2" />
    </person>
    <vehicle id="car946" type="car" depart="1324.40" departLane="best" departSpeed="max">
        <route edges="bottom1B0 B0B1 B1B2 B2A2 A2left2" />
    </vehicle>
    <person id="ped1325" depart="1325.00">
        <walk edges="top2C3 C3D3" />
    </person>
    <vehicle id="car947" type="car" depart="1325.80" departLane="best" departSpeed="max">
        <route edges="C2D2 D2D1 D1right1" />
    </vehicle>
    <person id="ped1326" depart="1326.00">
        <walk edges="C3D3 C2C3 C1C2 C1C0" />
    </person>
    <person id="ped1327" depart="1327.00">
        <walk edges="bottom2C0 C0C1 C1C2 C3C2 B3C3" />
    </person>
    <vehicle id="car948" type="car" depart="1327.20" departLane="best" departSpeed="max">
        <route edges="D2C2 C2C1 C1C0" />
    </vehicle>
    <vehicle id="bike237" type="bike_bicycle" depart="1327.20" departLane="best" departSpeed="max">
        <route edges="D1D0" />
    </vehicle>
    <person id="ped1328" depart="1328.00">
        <walk edges="right3D3 D2D3 D2D1 D1C1" />
    </person>
    <vehicle id="car949" type="car" depart="1328.60" departLane="best" departSpeed="max">
        <route edges="left0A0 A0B0 B0B1 B1B2 B2B3 B3top1" />
    </vehicle>
    <person id="ped1329" depart="1329.00">
        <walk edges="A0B0 B0C0 C0D0 bottom3D0" />
    </person>
    <vehicle id="car950" type="car" depart="1330.00" departLane="best" departSpeed="max">
        <route edges="D2C2 C2C3 C3top2" />
    </vehicle>
    <vehicle id="bus38" type="bus_bus" depart="1330.00" departLane="best" departSpeed="max">
        <route edges="bottom0A0 A0A1 A1A2 A2A3 A3B3 B3C3 C3top2" />
    </vehicle>
    <person id="ped1330" depart="1330.00">
        <walk edges="C3C2 B2C2 A2B2 A1A2" />
    </person>
    <person id="ped1331" depart="1331.00">
        <walk edges="B1C1 D1C1 D1D2 D2right2" />
    </person>
    <vehicle id="car951" type="car" depart="1331.40" departLane="best" departSpeed="max">
        <route edges="A2A3 A3B3 B3B2 B2A2 A2A1 A1A0" />
    </vehicle>
    <person id="ped1332" depart="1332.00">
        <walk edges="top3D3 D2D3" />
    </person>
    <vehicle id="car952" type="car" depart="1332.80" departLane="best" departSpeed="max">
        <route edges="right2D2 D2C2 C2B2 B2B3 B3C3" />
    </vehicle>
    <vehicle id="bike238" type="bike_bicycle" depart="1332.80" departLane="best" departSpeed="max">
        <route edges="top1B3 B3B2 B2C2 C2D2 D2D3 D3C3" />
    </vehicle>
    <person id="ped1333" depart="1333.00">
        <walk edges="C2C3 C2C1 B1C1 A1B1 left1A1" />
    </person>
    <person id="ped1334" depart="1334.00">
        <walk edges="D1D2 C1D1 B1C1" />
    </person>
    <vehicle id="car953" type="car" depart="1334.20" departLane="best" departSpeed="max">
        <route edges="B1B2 B2C2 C2D2 D2D1" />
    </vehicle>
    <person id="ped1335" depart="1335.00">
        <walk edges="D2right2 D1D2 D0D1 right0D0" />
    </person>
    <vehicle id="car954" type="car" depart="1335.60" departLane="best" departSpeed="max">
        <route edges="bottom1B0 B0A0 A0A1" />
    </vehicle>
    <person id="ped1336" depart="1336.00">
        <walk edges="bottom1B0 B0B1 B1B2 B2C2" />
    </person>
    <vehicle id="car955" type="car" depart="1337.00" departLane="best" departSpeed="max">
        <route edges="top2C3 C3C2 C2B2 B2A2 A2left2" />
    </vehicle>
    <person id="ped1337" depart="1337.00">
        <walk edges="bottom1B0 B0B1 B1B2 B2B3" />
    </person>
    <person id="ped1338" depart="1338.00">
        <walk edges="right0D0 D0D1 D1D2 D2C2 C2B2 B2A2 A2A3 A3top0" />
    </person>
    <vehicle id="car956" type="car" depart="1338.40" departLane="best" departSpeed="max">
        <route edges="right0D0 D0C0 C0B0 B0A0 A0A1 A1left1" />
    </vehicle>
    <vehicle id="bike239" type="bike_bicycle" depart="1338.40" departLane="best" departSpeed="max">
        <route edges="right3D3 D3D2 D2D1 D1D0 D0right0" />
    </vehicle>
    <person id="ped1339" depart="1339.00">
        <walk edges="A0A1 A2A1" />
    </person>
    <vehicle id="car957" type="car" depart="1339.80" departLane="best" departSpeed="max">
        <route edges="left3A3 A3A2 A2A1" />
    </vehicle>
    <person id="ped1340" depart="1340.00">
        <walk edges="A1left1 B1A1 C1B1" />
    </person>
    <person id="ped1341" depart="1341.00">
        <walk edges="right1D1 D1C1 C1B1 B1A1 A1left1" />
    </person>
    <vehicle id="car958" type="car" depart="1341.20" departLane="best" departSpeed="max">
        <route edges="top2C3 C3B3 B3A3 A3top0" />
    </vehicle>
    <person id="ped1342" depart="1342.00">
        <walk edges="A0bottom0 A0A1 B1A1 C1B1 D1C1 D2D1" />
    </person>
    <vehicle id="car959" type="car" depart="1342.60" departLane="best" departSpeed="max">
        <route edges="C1C2 C2C3 C3top2" />
    </vehicle>
    <person id="ped1343" depart="1343.00">
        <walk edges="C1C0 C0B0 B0A0" />
    </person>
    <vehicle id="car960" type="car" depart="1344.00" departLane="best" departSpeed="max">
        <route edges="right0D0 D0C0 C0B0 B0A0 A0A1" />
    </vehicle>
    <vehicle id="truck64" type="truck_truck" depart="1344.00" departLane="best" departSpeed="max">
        <route edges="bottom0A0 A0A1 A1A2 A2A3 A3B3 B3C3" />
    </vehicle>
    <vehicle id="moto64" type="moto_motorcycle" depart="1344.00" departLane="best" departSpeed="max">
        <route edges="bottom1B0 B0B1 B1B2 B2C2 C2C3 C3B3" />
    </vehicle>
    <vehicle id="bike240" type="bike_bicycle" depart="1344.00" departLane="best" departSpeed="max">
        <route edges="A0B0 B0C0 C0D0 D0D1" />
    </vehicle>
    <person id="ped1344" depart="1344.00">
        <walk edges="B1B0 C1B1" />
    </person>
    <person id="ped1345" depart="1345.00">
        <walk edges="right3D3 D2D3 C2D2 B2C2 B2B1 B1A1" />
    </person>
    <vehicle id="car961" type="car" depart="1345.40" departLane="best" departSpeed="max">
        <route edges="bottom2C0 C0C1 C1B1 B1A1 A1left1" />
    </vehicle>
    <person id="ped1346" depart="1346.00">
        <walk edges="B0A0 B1B0 B2B1 C2B2 C2C3" />
    </person>
    <vehicle id="car962" type="car" depart="1346.80" departLane="best" departSpeed="max">
        <route edges="C1C0 C0B0 B0B1 B1C1 C1C2 C2C3 C3top2" />
    </vehicle>
    <person id="ped1347" depart="1347.00">
        <walk edges="D2C2 C3C2 B3C3" />
    </person>
    <person id="ped1348" depart="1348.00">
        <walk edges="D0C0 D1D0 D1D2" />
    </person>
    <vehicle id="car963" type="car" depart="1348.20" departLane="best" departSpeed="max">
        <route edges="A0B0 B0C0 C0D0 D0D1" />
    </vehicle>
    <person id="ped1349" depart="1349.00">
        <walk edges="left1A1 A2A1 left2A2" />
    </person>
    <vehicle id="car964" type="car" depart="1349.60" departLane="best" departSpeed="max">
        <route edges="bottom1B0 B0B1 B1A1 A1left1" />
    </vehicle>
    <vehicle id="bike241" type="bike_bicycle" depart="1349.60" departLane="best" departSpeed="max">
        <route edges="C0B0 B0A0 A0A1 A1B1 B1B0" />
    </vehicle>
    <person id="ped1350" depart="1350.00">
        <walk edges="A2A1 A2A3 B3A3 C3B3 top2C3" />
    </person>
    <vehicle id="car965" type="car" depart="1351.00" departLane="best" departSpeed="max">
        <route edges="A3B3 B3B2 B2B1 B1B0" />
    </vehicle>
    <person id="ped1351" depart="1351.00">
        <walk edges="B1A1 B2B1 B3B2 B3top1" />
    </person>
    <person id="ped1352" depart="1352.00">
        <walk edges="A3top0 B3A3 C3B3" />
    </person>
    <vehicle id="car966" type="car" depart="1352.40" departLane="best" departSpeed="max">
        <route edges="right1D1 D1C1 C1B1 B1A1 A1A2" />
    </vehicle>
    <person id="ped1353" depart="1353.00">
        <walk edges="left2A2 A2B2 B1B2 B0B1 bottom1B0" />
    </person>
    <vehicle id="car967" type="car" depart="1353.80" departLane="best" departSpeed="max">
        <route edges="B2A2 A2A1 A1A0 A0B0 B0C0 C0D0 D0right0" />
    </vehicle>
    <person id="ped1354" depart="1354.00">
        <walk edges="B1B0 C1B1 C1C2" />
    </person>
    <person id="ped1355" depart="1355.00">
        <walk edges="A1A0 A1A2 A2A3" />
    </person>
    <vehicle id="car968" type="car" depart="1355.20" departLane="best" departSpeed="max">
        <route edges="right1D1 D1C1 C1B1 B1A1 A1left1" />
    </vehicle>
    <vehicle id="bike242" type="bike_bicycle" depart="1355.20" departLane="best" departSpeed="max">
        <route edges="A2A3 A3B3 B3B2 B2C2" />
    </vehicle>
    <person id="ped1356" depart="1356.00">
        <walk edges="A2A3 B3A3 C3B3" />
    </person>
    <vehicle id="car969" type="car" depart="1356.60" departLane="best" departSpeed="max">
        <route edges="top3D3 D3D2 D2D1 D1C1 C1B1 B1A1 A1left1" />
    </vehicle>
    <person id="ped1357" depart="1357.00">
        <walk edges="B3top1 C3B3 C2C3 C1C2 C0C1 D0C0" />
    </person>
    <vehicle id="car970" type="car" depart="1358.00" departLane="best" departSpeed="max">
        <route edges="bottom3D0 D0D1 D1C1 C1B1 B1A1 A1A0 A0B0" />
    </vehicle>
    <person id="ped1358" depart="1358.00">
        <walk edges="A1A0 B1A1 B1B2" />
    </person>
    <person id="ped1359" depart="1359.00">
        <walk edges="A1A0 A1B1 B1C1 C1D1 D0D1" />
    </person>
    <vehicle id="car971" type="car" depart="1359.40" departLane="best" departSpeed="max">
        <route edges="right0D0 D0D1 D1D2 D2D3 D3C3 C3B3" />
    </vehicle>
    <person id="ped1360" depart="1360.00">
        <walk edges="D2C2 C1C2 C1C0 C0B0" />
    </person>
    <vehicle id="car972" type="car" depart="1360.80" departLane="best" departSpeed="max">
        <route edges="left3A3 A3B3 B3C3 C3C2 C2D2 D2D3" />
    </vehicle>
    <vehicle id="bike243" type="bike_bicycle" depart="1360.80" departLane="best" departSpeed="max">
        <route edges="B2C2 C2C3 C3B3 B3A3 A3top0" />
    </vehicle>
    <person id="ped1361" depart="1361.00">
        <walk edges="A3left3 A2A3 A1A2 A1B1" />
    </person>
    <person id="ped1362" depart="1362.00">
        <walk edges="C1D1 B1C1 A1B1 A0A1" />
    </person>
    <vehicle id="car973" type="car" depart="1362.20" departLane="best" departSpeed="max">
        <route edges="bottom0A0 A0A1 A1A2 A2A3 A3B3 B3C3 C3D3 D3top3" />
    </vehicle>
    <person id="ped1363" depart="1363.00">
        <walk edges="D0right0 D1D0 D2D1 D2C2 C2B2" />
    </person>
    <vehicle id="car974" type="car" depart="1363.60" departLane="best" departSpeed="max">
        <route edges="D1C1 C1B1 B1A1 A1left1" />
    </vehicle>
    <person id="ped1364" depart="1364.00">
        <walk edges="D3D2 D2D1 D1D0 C0D0 B0C0 A0B0 A0bottom0" />
    </person>
    <vehicle id="car975" type="car" depart="1365.00" departLane="best" departSpeed="max">
        <route edges="C3B3 B3B2 B2B1 B1B0 B0A0 A0left0" />
    </vehicle>
    <vehicle id="bus39" type="bus_bus" depart="1365.00" departLane="best" departSpeed="max">
        <route edges="left1A1 A1A2 A2A3 A3left3" />
    </vehicle>
    <vehicle id="truck65" type="truck_truck" depart="1365.00" departLane="best" departSpeed="max">
        <route edges="right2D2 D2C2 C2B2 B2A2 A2A3 A3top0" />
    </vehicle>
    <vehicle id="moto65" type="moto_motorcycle" depart="1365.00" departLane="best" departSpeed="max">
        <route edges="bottom3D0 D0D1 D1D2 D2D3 D3C3 C3B3 B3A3 A3left3" />
    </vehicle>
    <person id="ped1365" depart="1365.00">
        <walk edges="D3D2 C3D3 C3C2" />
    </person>
    <person id="ped1366" depart="1366.00">
        <walk edges="C0C1 C0B0 B1B0" />
    </person>
    <vehicle id="car976" type="car" depart="1366.40" departLane="best" departSpeed="max">
        <route edges="left0A0 A0B0 B0C0 C0C1 C1C2 C2B2" />
    </vehicle>
    <vehicle id="bike244" type="bike_bicycle" depart="1366.40" departLane="best" departSpeed="max">
        <route edges="left0A0 A0B0 B0B1 B1B2 B2B3 B3C3" />
    </vehicle>
    <person id="ped1367" depart="1367.00">
        <walk edges="C0B0 B0B1 B1A1 A1A2" />
    </person>
    <vehicle id="car977" type="car" depart="1367.80" departLane="best" departSpeed="max">
        <route edges="left1A1 A1B1 B1C1 C1D1 D1D0 D0right0" />
    </vehicle>
    <person id="ped1368" depart="1368.00">
        <walk edges="D0D1 D1D2 right2D2" />
    </person>
    <person id="ped1369" depart="1369.00">
        <walk edges="B1A1 B2B1 B3B2 C3B3 D3C3 top3D3" />
    </person>
    <vehicle id="car978" type="car" depart="1369.20" departLane="best" departSpeed="max">
        <route edges="right0D0 D0D1 D1D2 D2C2" />
    </vehicle>
    <person id="ped1370" depart="1370.00">
        <walk edges="A0A1 A2A1 left2A2" />
    </person>
    <vehicle id="car979" type="car" depart="1370.60" departLane="best" departSpeed="max">
        <route edges="bottom3D0 D0C0 C0C1" />
    </vehicle>
    <person id="ped1371" depart="1371.00">
        <walk edges="A2left2 A3A2 A3top0" />
    </person>
    <vehicle id="car980" type="car" depart="1372.00" departLane="best" departSpeed="max">
        <route edges="right1D1 D1C1 C1B1 B1A1 A1A2 A2A3 A3top0" />
    </vehicle>
    <vehicle id="bike245" type="bike_bicycle" depart="1372.00" departLane="best" departSpeed="max">
        <route edges="D1D2 D2C2 C2B2 B2A2 A2A1" />
    </vehicle>
    <person id="ped1372" depart="1372.00">
        <walk edges="left3A3 A3B3 B2B3 B1B2 B1C1" />
    </person>
    <person id="ped1373" depart="1373.00">
        <walk edges="D3right3 D2D3 C2D2 C2C1 C1B1" />
    </person>
    <vehicle id="car981" type="car" depart="1373.40" departLane="best" departSpeed="max">
        <route edges="A2A3 A3B3 B3C3 C3C2 C2D2 D2right2" />
    </vehicle>
    <person id="ped1374" depart="1374.00">
        <walk edges="B2B1 B0B1 B0C0" />
    </person>
    <vehicle id="car982" type="car" depart="1374.80" departLane="best" departSpeed="max">
        <route edges="B1B0 B0A0 A0A1 A1B1 B1B2 B2B3 B3top1" />
    </vehicle>
    <person id="ped1375" depart="1375.00">
        <walk edges="right3D3 D2D3 D1D2 C1D1 B1C1" />
    </person>
    <person id="ped1376" depart="1376.00">
        <walk edges="B0C0 B0B1 B1B2 B2C2" />
    </person>
    <vehicle id="car983" type="car" depart="1376.20" departLane="best" departSpeed="max">
        <route edges="left1A1 A1B1 B1C1 C1C0 C0bottom2" />
    </vehicle>
    <person id="ped1377" depart="1377.00">
        <walk edges="B1B2 B1B0 A0B0" />
    </person>
    <vehicle id="car984" type="car" depart="1377.60" departLane="best" departSpeed="max">
        <route edges="top2C3 C3C2 C2C1 C1B1 B1A1 A1left1" />
    </vehicle>
    <vehicle id="bike246" type="bike_bicycle" depart="1377.60" departLane="best" departSpeed="max">
        <route edges="D1C1 C1C2 C2C3 C3top2" />
    </vehicle>
    <person id="ped1378" depart="1378.00">
        <walk edges="right2D2 D2C2 C2B2 B2A2" />
    </person>
    <vehicle id="car985" type="car" depart="1379.00" departLane="best" departSpeed="max">
        <route edges="top0A3 A3B3 B3C3 C3C2 C2C1 C1B1" />
    </vehicle>
    <person id="ped1379" depart="1379.00">
        <walk edges="C2B2 B2B3 B3A3" />
    </person>
    <person id="ped1380" depart="1380.00">
        <walk edges="D3D2 right3D3" />
    </person>
    <vehicle id="car986" type="car" depart="1380.40" departLane="best" departSpeed="max">
        <route edges="right1D1 D1D2 D2D3 D3right3" />
    </vehicle>
    <person id="ped1381" depart="1381.00">
        <walk edges="A2A3 B2A2 B1B2 B1C1 C1C0" />
    </person>
    <vehicle id="car987" type="car" depart="1381.80" departLane="best" departSpeed="max">
        <route edges="right2D2 D2C2 C2B2 B2A2 A2A1 A1A0 A0bottom0" />
    </vehicle>
    <person id="ped1382" depart="1382.00">
        <walk edges="left1A1 A2A1 A3A2 B3A3 C3B3" />
    </person>
    <person id="ped1383" depart="1383.00">
        <walk edges="B3A3 B3C3 C3D3 D3D2" />
    </person>
    <vehicle id="car988" type="car" depart="1383.20" departLane="best" departSpeed="max">
        <route edges="A2A1 A1A0 A0left0" />
    </vehicle>
    <vehicle id="bike247" type="bike_bicycle" depart="1383.20" departLane="best" departSpeed="max">
        <route edges="B2C2 C2C1 C1B1 B1A1 A1left1" />
    </vehicle>
    <person id="ped1384" depart="1384.00">
        <walk edges="D0bottom3 D1D0 D2D1 D2C2 C3C2" />
    </person>
    <vehicle id="car989" type="car" depart="1384.60" departLane="best" departSpeed="max">
        <route edges="right2D2 D2D1 D1D0 D0C0 C0B0" />
    </vehicle>
    <person id="ped1385" depart="1385.00">
        <walk edges="right1D1 D1D2 D2C2 C2C3" />
    </person>
    <vehicle id="car990" type="car" depart="1386.00" departLane="best" departSpeed="max">
        <route edges="left2A2 A2B2 B2C2 C2C1 C1C0 C0B0" />
    </vehicle>
    <vehicle id="truck66" type="truck_truck" depart="1386.00" departLane="best" departSpeed="max">
        <route edges="C0B0 B0B1 B1C1 C1D1 D1right1" />
    </vehicle>
    <vehicle id="moto66" type="moto_motorcycle" depart="1386.00" departLane="best" departSpeed="max">
        <route edges="top0A3 A3A2 A2A1 A1B1 B1C1 C1D1 D1right1" />
    </vehicle>
    <person id="ped1386" depart="1386.00">
        <walk edges="B0C0 C1C0 C2C1 C3C2 D3C3 top3D3" />
    </person>
    <person id="ped1387" depart="1387.00">
        <walk edges="B2B1 B2B3 C3B3 D3C3 top3D3" />
    </person>
    <vehicle id="car991" type="car" depart="1387.40" departLane="best" departSpeed="max">
        <route edges="bottom1B0 B0C0 C0D0 D0D1" />
    </vehicle>
    <person id="ped1388" depart="1388.00">
        <walk edges="C0B0 B0B1 B1B2 B2B3 B3top1" />
    </person>
    <vehicle id="car992" type="car" depart="1388.80" departLane="best" departSpeed="max">
        <route edges="C0D0 D0D1 D1right1" />
    </vehicle>
    <vehicle id="bike248" type="bike_bicycle" depart="1388.80" departLane="best" departSpeed="max">
        <route edges="A1A0 A0B0 B0B1 B1B2 B2B3 B3top1" />
    </vehicle>
    <person id="ped1389" depart="1389.00">
        <walk edges="B0bottom1 B0A0 A1A0" />
    </person>
    <person id="ped1390" depart="1390.00">
        <walk edges="top0A3 A2A3 A1A2 B1A1" />
    </person>
    <vehicle id="car993" type="car" depart="1390.20" departLane="best" departSpeed="max">
        <route edges="left0A0 A0B0 B0B1 B1B2" />
    </vehicle>
    <person id="ped1391" depart="1391.00">
        <walk edges="B0C0 B1B0 B2B1 A2B2" />
    </person>
    <vehicle id="car994" type="car" depart="1391.60" departLane="best" departSpeed="max">
        <route edges="left2A2 A2B2 B2C2 C2D2 D2D1 D1right1" />
    </vehicle>
    <person id="ped1392" depart="1392.00">
        <walk edges="B3B2 C2B2 D2C2 D1D2" />
    </person>
    <vehicle id="car995" type="car" depart="1393.00" departLane="best" departSpeed="max">
        <route edges="left3A3 A3A2 A2A1 A1A0 A0left0" />
    </vehicle>
    <person id="ped1393" depart="1393.00">
        <walk edges="C3B3 B3B2" />
    </person>
    <person id="ped1394" depart="1394.00">
        <walk edges="C1C0 C1C2 D2C2 D3D2" />
    </person>
    <vehicle id="car996" type="car" depart="1394.40" departLane="best" departSpeed="max">
        <route edges="top0A3 A3A2 A2A1 A1A0 A0left0" />
    </vehicle>
    <vehicle id="bike249" type="bike_bicycle" depart="1394.40" departLane="best" departSpeed="max">
        <route edges="B2B3 B3A3 A3A2 A2A1 A1A0 A0left0" />
    </vehicle>
    <person id="ped1395" depart="1395.00">
        <walk edges="A1A2 A1A0 A0left0" />
    </person>
    <vehicle id="car997" type="car" depart="1395.80" departLane="best" departSpeed="max">
        <route edges="B0B1 B1B2 B2C2" />
    </vehicle>
    <person id="ped1396" depart="1396.00">
        <walk edges="D1D2 C1D1 B1C1" />
    </person>
    <person id="ped1397" depart="1397.00">
        <walk edges="C3C2 C2B2" />
    </person>
    <vehicle id="car998" type="car" depart="1397.20" departLane="best" departSpeed="max">
        <route edges="right1D1 D1C1 C1B1 B1A1 A1left1" />
    </vehicle>
    <person id="ped1398" depart="1398.00">
        <walk edges="left2A2 A1A2 B1A1" />
    </person>
    <vehicle id="car999" type="car" depart="1398.60" departLane="best" departSpeed="max">
        <route edges="B2C2 C2D2 D2D3 D3right3" />
    </vehicle>
    <person id="ped1399" depart="1399.00">
        <walk edges="A2A1 A1A2" />
    </person>
    <vehicle id="car1000" type="car" depart="1400.00" departLane="best" departSpeed="max">
        <route edges="bottom3D0 D0D1 D1C1" />
    </vehicle>
    <vehicle id="bus40" type="bus_bus" depart="1400.00" departLane="best" departSpeed="max">
        <route edges="left1A1 A1B1 B1C1 C1D1 D1D2 D2D3 D3C3" />
    </vehicle>
    <vehicle id="bike250" type="bike_bicycle" depart="1400.00" departLane="best" departSpeed="max">
        <route edges="D2C2 C2C1 C1D1 D1D0 D0C0" />
    </vehicle>
    <person id="ped1400" depart="1400.00">
        <walk edges="bottom1B0 B0B1 B1B2 B2B3 B3C3" />
    </person>
    <person id="ped1401" depart="1401.00">
        <walk edges="A3A2 B2A2 C2B2 C1C2 D1C1" />
    </person>
    <vehicle id="car1001" type="car" depart="1401.40" departLane="best" departSpeed="max">
        <route edges="right0D0 D0C0 C0B0 B0A0 A0A1 A1A2 A2A3" />
    </vehicle>
    <person id="ped1402" depart="1402.00">
        <walk edges="A2left2 A1A2 A0A1" />
    </person>
    <vehicle id="car1002" type="car" depart="1402.80" departLane="best" departSpeed="max">
        <route edges="B1C1 C1D1 D1D0 D0right0" />
    </vehicle>
    <person id="ped1403" depart="1403.00">
        <walk edges="C3C2 D3C3" />
    </person>
    <person id="ped1404" depart="1404.00">
        <walk edges="B2B3 B2A2 A3A2" />
    </person>
    <vehicle id="car1003" type="car" depart="1404.20" departLane="best" departSpeed="max">
        <route edges="right2D2 D2C2 C2B2 B2A2 A2A1 A1A0 A0bottom0" />
    </vehicle>
    <person id="ped1405" depart="1405.00">
        <walk edges="B2C2 B1B2 A1B1 left1A1" />
    </person>
    <vehicle id="car1004" type="car" depart="1405.60" departLane="best" departSpeed="max">
        <route edges="right3D3 D3C3 C3B3 B3A3 A3left3" />
    </vehicle>
    <vehicle id="bike251" type="bike_bicycle" depart="1405.60" departLane="best" departSpeed="max">
        <route edges="C3D3 D3D2 D2C2 C2B2 B2B3 B3A3 A3A2" />
    </vehicle>
    <person id="ped1406" depart="1406.00">
        <walk edges="bottom0A0 A0A1 A2A1" />
    </person>
    <vehicle id="car1005" type="car" depart="1407.00" departLane="best" departSpeed="max">
        <route edges="A3A2 A2B2 B2C2 C2D2 D2D1 D1D0 D0bottom3" />
    </vehicle>
    <vehicle id="truck67" type="truck_truck" depart="1407.00" departLane="best" departSpeed="max">
        <route edges="bottom2C0 C0C1 C1C2 C2C3 C3D3" />
    </vehicle>
    <vehicle id="moto67" type="moto_motorcycle" depart="1407.00" departLane="best" departSpeed="max">
        <route edges="top1B3 B3B2 B2B1 B1A1 A1left1" />
    </vehicle>
    <person id="ped1407" depart="1407.00">
        <walk edges="C3D3 C2C3 C1C2 C0C1 B0C0 A0B0 bottom0A0" />
    </person>
    <person id="ped1408" depart="1408.00">
        <walk edges="D1D0 C1D1 B1C1 B1B0" />
    </person>
    <vehicle id="car1006" type="car" depart="1408.40" departLane="best" departSpeed="max">
        <route edges="bottom3D0 D0D1 D1C1 C1B1" />
    </vehicle>
    <person id="ped1409" depart="1409.00">
        <walk edges="C1C2 D2C2 right2D2" />
    </person>
    <vehicle id="car1007" type="car" depart="1409.80" departLane="best" departSpeed="max">
        <route edges="D3D2 D2C2 C2B2 B2B3 B3A3 A3left3" />
    </vehicle>
    <person id="ped1410" depart="1410.00">
        <walk edges="D0D1 C0D0 C0bottom2" />
    </person>
    <person id="ped1411" depart="1411.00">
        <walk edges="C2B2 C3C2" />
    </person>
    <vehicle id="car1008" type="car" depart="1411.20" departLane="best" departSpeed="max">
        <route edges="right0D0 D0C0 C0B0 B0A0 A0A1 A1A2 A2A3 A3B3" />
    </vehicle>
    <vehicle id="bike252" type="bike_bicycle" depart="1411.20" departLane="best" departSpeed="max">
        <route edges="B1C1 C1C2 C2B2 B2A2" />
    </vehicle>
    <person id="ped1412" depart="1412.00">
        <walk edges="A3B3 B3C3 C3D3 D3D2" />
    </person>
    <vehicle id="car1009" type="car" depart="1412.60" departLane="best" departSpeed="max">
        <route edges="bottom3D0 D0C0 C0B0 B0A0 A0bottom0" />
    </vehicle>
    <person id="ped1413" depart="1413.00">
        <walk edges="A2B2 B1B2 B0B1 bottom1B0" />
    </person>
    <vehicle id="car1010" type="car" depart="1414.00" departLane="best" departSpeed="max">
        <route edges="B2B3 B3C3 C3D3 D3right3" />
    </vehicle>
    <person id="ped1414" depart="1414.00">
        <walk edges="top1B3 B3B2 A2B2 left2A2" />
    </person>
    <person id="ped1415" depart="1415.00">
        <walk edges="C2B2 A2B2" />
    </person>
    <vehicle id="car1011" type="car" depart="1415.40" departLane="best" departSpeed="max">
        <route edges="top0A3 A3A2 A2A1 A1A0 A0B0 B0C0 C0bottom2" />
    </vehicle>
    <person id="ped1416" depart="1416.00">
        <walk edges="B2A2 B2C2 C2D2 D1D2 D0D1" />
    </person>
    <vehicle id="car1012" type="car" depart="1416.80" departLane="best" departSpeed="max">
        <route edges="top1B3 B3B2 B2B1 B1B0 B0C0 C0D0 D0bottom3" />
    </vehicle>
    <vehicle id="bike253" type="bike_bicycle" depart="1416.80" departLane="best" departSpeed="max">
        <route edges="A3A2 A2A1 A1B1 B1C1 C1C2" />
    </vehicle>
    <person id="ped1417" depart="1417.00">
        <walk edges="bottom2C0 C0C1 C1C2 C2C3" />
    </person>
    <person id="ped1418" depart="1418.00">
        <walk edges="D3C3 C2C3 C1C2 B1C1 A1B1" />
    </person>
    <vehicle id="car1013" type="car" depart="1418.20" departLane="best" departSpeed="max">
        <route edges="bottom1B0 B0C0 C0D0 D0bottom3" />
    </vehicle>
    <person id="ped1419" depart="1419.00">
        <walk edges="C1C2 C2B2 B2B3" />
    </person>
    <vehicle id="car1014" type="car" depart="1419.60" departLane="best" departSpeed="max">
        <route edges="C2D2 D2D1 D1D0 D0C0 C0B0 B0A0 A0left0" />
    </vehicle>
    <person id="ped1420" depart="1420.00">
        <walk edges="left3A3 A2A3 A2B2" />
    </person>
    <vehicle id="car1015" type="car" depart="1421.00" departLane="best" departSpeed="max">
        <route edges="D3D2 D2D1 D1D0 D0C0 C0B0" />
    </vehicle>
    <person id="ped1421" depart="1421.00">
        <walk edges="A0B0 B1B0 C1B1 C1C2" />
    </person>
    <person id="ped1422" depart="1422.00">
        <walk edges="B3top1 C3B3 D3C3 D3right3" />
    </person>
    <vehicle id="car1016" type="car" depart="1422.40" departLane="best" departSpeed="max">
        <route edges="top2C3 C3C2 C2C1 C1C0 C0B0 B0A0 A0left0" />
    </vehicle>
    <vehicle id="bike254" type="bike_bicycle" depart="1422.40" departLane="best" departSpeed="max">
        <route edges="C2C3 C3D3 D3D2 D2right2" />
    </vehicle>
    <person id="ped1423" depart="1423.00">
        <walk edges="D0D1 D0C0 C0B0 B0A0 A0A1" />
    </person>
    <vehicle id="car1017" type="car" depart="1423.80" departLane="best" departSpeed="max">
        <route edges="bottom2C0 C0C1 C1C2 C2C3 C3B3 B3A3 A3top0" />
    </vehicle>
    <person id="ped1424" depart="1424.00">
        <walk edges="D0D1 D1D2 D2C2 C3C2 B3C3" />
    </person>
    <person id="ped1425" depart="1425.00">
        <walk edges="left1A1 A2A1 A3A2 left3A3" />
    </person>
    <vehicle id="car1018" type="car" depart="1425.20" departLane="best" departSpeed="max">
        <route edges="top0A3 A3A2 A2A1 A1A0 A0B0 B0B1" />
    </vehicle>
    <person id="ped1426" depart="1426.00">
        <walk edges="A0left0 A1A0 A2A1 B2A2" />
    </person>
    <vehicle id="car1019" type="car" depart="1426.60" departLane="best" departSpeed="max">
        <route edges="D0C0 C0C1 C1C2 C2D2" />
    </vehicle>
    <person id="ped1427" depart="1427.00">
        <walk edges="A1A2 A2B2 B2C2 C2D2 D2right2" />
    </person>
    <vehicle id="car1020" type="car" depart="1428.00" departLane="best" departSpeed="max">
        <route edges="bottom2C0 C0C1 C1D1" />
    </vehicle>
    <vehicle id="truck68" type="truck_truck" depart="1428.00" departLane="best" departSpeed="max">
        <route edges="B3B2 B2B1 B1B0 B0A0 A0bottom0" />
    </vehicle>
    <vehicle id="moto68" type="moto_motorcycle" depart="1428.00" departLane="best" departSpeed="max">
        <route edges="left0A0 A0A1 A1A2 A2A3 A3left3" />
    </vehicle>
    <vehicle id="bike255" type="bike_bicycle" depart="1428.00" departLane="best" departSpeed="max">
        <route edges="D3D2 D2C2 C2B2 B2B1 B1C1" />
    </vehicle>
    <person id="ped1428" depart="1428.00">
        <walk edges="D1D0 C0D0 B0C0" />
    </person>
    <person id="ped1429" depart="1429.00">
        <walk edges="A0B0 B1B0 B2B1 B3B2 C3B3 D3C3 right3D3" />
    </person>
    <vehicle id="car1021" type="car" depart="1429.40" departLane="best" departSpeed="max">
        <route edges="C0C1 C1C2 C2D2 D2right2" />
    </vehicle>
    <person id="ped1430" depart="1430.00">
        <walk edges="right0D0 D0C0 C1C0 B1C1" />
    </person>
    <vehicle id="car1022" type="car" depart="1430.80" departLane="best" departSpeed="max">
        <route edges="right1D1 D1C1 C1B1 B1A1 A1A2 A2A3 A3left3" />
    </vehicle>
    <person id="ped1431" depart="1431.00">
        <walk edges="right3D3 D2D3 D1D2 D1right1" />
    </person>
    <person id="ped1432" depart="1432.00">
        <walk edges="C3top2 C3B3 B3A3 A3top0" />
    </person>
    <vehicle id="car1023" type="car" depart="1432.20" departLane="best" departSpeed="max">
        <route edges="A0A1 A1B1 B1B2 B2A2" />
    </vehicle>
    <person id="ped1433" depart="1433.00">
        <walk edges="D3C3 C2C3 B2C2 A2B2" />
    </person>
    <vehicle id="car1024" type="car" depart="1433.60" departLane="best" departSpeed="max">
        <route edges="C1C2 C2B2 B2B1 B1B0 B0bottom1" />
    </vehicle>
    <vehicle id="bike256" type="bike_bicycle" depart="1433.60" departLane="best" departSpeed="max">
        <route edges="left1A1 A1B1 B1B0 B0A0" />
    </vehicle>
    <person id="ped1434" depart="1434.00">
        <walk edges="right2D2 D2C2 C2B2 B2A2" />
    </person>
    <vehicle id="car1025" type="car" depart="1435.00" departLane="best" departSpeed="max">
        <route edges="top2C3 C3C2 C2C1 C1C0 C0B0 B0A0 A0A1" />
    </vehicle>
    <vehicle id="bus41" type="bus_bus" depart="1435.00" departLane="best" departSpeed="max">
        <route edges="D1D0 D0C0 C0B0 B0bottom1" />
    </vehicle>
    <person id="ped1435" depart="1435.00">
        <walk edges="B0bottom1 B1B0 B1A1 A2A1" />
    </person>
    <person id="ped1436" depart="1436.00">
        <walk edges="A0B0 B1B0 B2B1 C2B2 C3C2" />
    </person>
    <vehicle id="car1026" type="car" depart="1436.40" departLane="best" departSpeed="max">
        <route edges="left3A3 A3B3 B3C3 C3D3 D3D2 D2C2" />
    </vehicle>
    <person id="ped1437" depart="1437.00">
        <walk edges="top2C3 C3C2 C2C1 C1C0 B0C0 A0B0" />
    </person>
    <vehicle id="car1027" type="car" depart="1437.80" departLane="best" departSpeed="max">
        <route edges="right1D1 D1C1 C1B1 B1A1 A1A2" />
    </vehicle>
    <person id="ped1438" depart="1438.00">
        <walk edges="A2left2 B2A2 C2B2 D2C2 D2right2" />
    </person>
    <person id="ped1439" depart="1439.00">
        <walk edges="C1C0 C1C2 C2C3 D3C3" />
    </person>
    <vehicle id="car1028" type="car" depart="1439.20" departLane="best" departSpeed="max">
        <route edges="bottom3D0 D0D1 D1D2 D2D3 D3C3 C3B3 B3A3 A3left3" />
    </vehicle>
    <vehicle id="bike257" type="bike_bicycle" depart="1439.20" departLane="best" departSpeed="max">
        <route edges="C3D3 D3D2 D2D1 D1D0 D0C0 C0B0 B0B1" />
    </vehicle>
    <person id="ped1440" depart="1440.00">
        <walk edges="C3top2 C3C2 C2C1 B1C1 B0B1" />
    </person>
    <vehicle id="car1029" type="car" depart="1440.60" departLane="best" departSpeed="max">
        <route edges="bottom2C0 C0B0 B0A0 A0left0" />
    </vehicle>
    <person id="ped1441" depart="1441.00">
        <walk edges="B0A0 B0C0 C0D0 D0bottom3" />
    </person>
    <vehicle id="car1030" type="car" depart="1442.00" departLane="best" departSpeed="max">
        <route edges="top3D3 D3D2 D2D1 D1D0 D0bottom3" />
    </vehicle>
    <person id="ped1442" depart="1442.00">
        <walk edges="D3right3 D3C3 C3B3 B3A3 top0A3" />
    </person>
    <person id="ped1443" depart="1443.00">
        <walk edges="top2C3 C3C2 C2C1 C1C0" />
    </person>
    <vehicle id="car1031" type="car" depart="1443.40" departLane="best" departSpeed="max">
        <route edges="B0B1 B1B2 B2B3 B3C3 C3D3 D3D2" />
    </vehicle>
    <person id="ped1444" depart="1444.00">
        <walk edges="C2B2 C1C2 C0C1 D0C0" />
    </person>
    <vehicle id="car1032" type="car" depart="1444.80" departLane="best" departSpeed="max">
        <route edges="top1B3 B3B2 B2B1 B1B0 B0C0 C0D0" />
    </vehicle>
    <vehicle id="bike258" type="bike_bicycle" depart="1444.80" departLane="best" departSpeed="max">
        <route edges="D3D2 D2right2" />
    </vehicle>
    <person id="ped1445" depart="1445.00">
        <walk edges="top3D3 D2D3 D1D2 right1D1" />
    </person>
    <person id="ped1446" depart="1446.00">
        <walk edges="B1C1 C2C1 C3C2 D3C3 D3top3" />
    </person>
    <vehicle id="car1033" type="car" depart="1446.20" departLane="best" departSpeed="max">
        <route edges="right0D0 D0C0 C0B0 B0bottom1" />
    </vehicle>
    <person id="ped1447" depart="1447.00">
        <walk edges="bottom1B0 B0bottom1" />
    </person>
    <vehicle id="car1034" type="car" depart="1447.60" departLane="best" departSpeed="max">
        <route edges="top3D3 D3D2 D2D1 D1D0 D0C0 C0B0 B0A0 A0left0" />
    </vehicle>
    <person id="ped1448" depart="1448.00">
        <walk edges="D3D2 C2D2" />
    </person>
    <vehicle id="car1035" type="car" depart="1449.00" departLane="best" departSpeed="max">
        <route edges="B0C0 C0C1 C1B1 B1A1 A1left1" />
    </vehicle>
    <vehicle id="truck69" type="truck_truck" depart="1449.00" departLane="best" departSpeed="max">
        <route edges="C1C0 C0B0 B0B1 B1B2 B2B3" />
    </vehicle>
    <vehicle id="moto69" type="moto_motorcycle" depart="1449.00" departLane="best" departSpeed="max">
        <route edges="B0C0 C0C1 C1C2 C2C3 C3D3 D3right3" />
    </vehicle>
    <person id="ped1449" depart="1449.00">
        <walk edges="bottom3D0 C0D0 B0C0 A0B0 left0A0" />
    </person>
    <person id="ped1450" depart="1450.00">
        <walk edges="A3B3 left3A3" />
    </person>
    <vehicle id="car1036" type="car" depart="1450.40" departLane="best" departSpeed="max">
        <route edges="right3D3 D3C3 C3B3 B3A3 A3A2 A2A1 A1A0 A0left0" />
    </vehicle>
    <vehicle id="bike259" type="bike_bicycle" depart="1450.40" departLane="best" departSpeed="max">
        <route edges="D3C3 C3B3 B3A3 A3top0" />
    </vehicle>
    <person id="ped1451" depart="1451.00">
        <walk edges="A2left2 A1A2 A0A1 B0A0" />
    </person>
    <vehicle id="car1037" type="car" depart="1451.80" departLane="best" departSpeed="max">
        <route edges="left0A0 A0A1 A1A2 A2B2 B2C2" />
    </vehicle>
    <person id="ped1452" depart="1452.00">
        <walk edges="B0bottom1 B0B1 B1B2 C2B2 D2C2 D2D3" />
    </person>
    <person id="ped1453" depart="1453.00">
        <walk edges="D2right2 D3D2 D3C3 C3B3 B3A3 A3top0" />
    </person>
    <vehicle id="car1038" type="car" depart="1453.20" departLane="best" departSpeed="max">
        <route edges="top3D3 D3C3 C3B3 B3A3 A3left3" />
    </vehicle>
    <person id="ped1454" depart="1454.00">
        <walk edges="top3D3 D3D2 C2D2 B2C2 A2B2 left2A2" />
    </person>
    <vehicle id="car1039" type="car" depart="1454.60" departLane="best" departSpeed="max">
        <route edges="C2C3 C3B3 B3B2 B2B1 B1B0 B0A0" />
    </vehicle>
    <person id="ped1455" depart="1455.00">
        <walk edges="D2right2 D1D2 C1D1 C1C0" />
    </person>
    <vehicle id="car1040" type="car" depart="1456.00" departLane="best" departSpeed="max">
        <route edges="right1D1 D1C1 C1C0 C0B0 B0A0" />
    </vehicle>
    <vehicle id="bike260" type="bike_bicycle" depart="1456.00" departLane="best" departSpeed="max">
        <route edges="B0B1 B1C1 C1D1 D1right1" />
    </vehicle>
    <person id="ped1456" depart="1456.00">
        <walk edges="B3top1 B3B2 B2B1 A1B1" />
    </person>
    <person id="ped1457" depart="1457.00">
        <walk edges="B3C3 C3C2 C2C1 C1C0" />
    </person>
    <vehicle id="car1041" type="car" depart="1457.40" departLane="best" departSpeed="max">
        <route edges="C2D2 D2D1 D1D0 D0C0 C0B0 B0A0 A0left0" />
    </vehicle>
    <person id="ped1458" depart="1458.00">
        <walk edges="A2B2 B2C2 C1C2 C0C1 bottom2C0" />
    </person>
    <vehicle id="car1042" type="car" depart="1458.80" departLane="best" departSpeed="max">
        <route edges="bottom0A0 A0B0 B0C0 C0bottom2" />
    </vehicle>
    <person id="ped1459" depart="1459.00">
        <walk edges="C2C1 C1D1 D1D0" />
    </person>
    <person id="ped1460" depart="1460.00">
        <walk edges="C0B0 C1C0 D1C1 D1D2" />
    </person>
    <vehicle id="car1043" type="car" depart="1460.20" departLane="best" departSpeed="max">
        <route edges="top3D3 D3D2 D2C2 C2B2 B2A2 A2left2" />
    </vehicle>
    <person id="ped1461" depart="1461.00">
        <walk edges="C0bottom2 C1C0 C1B1 B2B1 A2B2" />
    </person>
    <vehicle id="car1044" type="car" depart="1461.60" departLane="best" departSpeed="max">
        <route edges="D0D1 D1D2 D2D3 D3C3 C3B3 B3A3 A3left3" />
    </vehicle>
    <vehicle id="bike261" type="bike_bicycle" depart="1461.60" departLane="best" departSpeed="max">
        <route edges="B0B1 B1A1 A1A0 A0B0 B0C0" />
    </vehicle>
    <person id="ped1462" depart="1462.00">
        <walk edges="C2D2 B2C2 A2B2" />
    </person>
    <vehicle id="car1045" type="car" depart="1463.00" departLane="best" departSpeed="max">
        <route edges="left3A3 A3B3 B3C3 C3D3 D3D2 D2D1 D1right1" />
    </vehicle>
    <person id="ped1463" depart="1463.00">
        <walk edges="top0A3 A3A2 A2A1 A1A0 A0bottom0" />
    </person>
    <person id="ped1464" depart="1464.00">
        <walk edges="A1left1 A1B1 B1C1 C1D1" />
    </person>
    <vehicle id="car1046" type="car" depart="1464.40" departLane="best" departSpeed="max">
        <route edges="right0D0 D0C0 C0B0 B0A0 A0bottom0" />
    </vehicle>
    <person id="ped1465" depart="1465.00">
        <walk edges="C3D3 D2D3 D1D2 D0D1" />
    </person>
    <vehicle id="car1047" type="car" depart="1465.80" departLane="best" departSpeed="max">
        <route edges="right3D3 D3D2 D2D1 D1D0 D0C0 C0B0 B0B1" />
    </vehicle>
    <person id="ped1466" depart="1466.00">
        <walk edges="C0C1 C1B1 B1A1 A2A1" />
    </person>
    <person id="ped1467" depart="1467.00">
        <walk edges="D1D2 C1D1 C1C0 C0B0" />
    </person>
    <vehicle id="car1048" type="car" depart="1467.20" departLane="best" departSpeed="max">
        <route edges="B0B1 B1B2 B2B3 B3A3 A3left3" />
    </vehicle>
    <vehicle id="bike262" type="bike_bicycle" depart="1467.20" departLane="best" departSpeed="max">
        <route edges="C0C1 C1C2 C2B2 B2A2 A2A1" />
    </vehicle>
    <person id="ped1468" depart="1468.00">
        <walk edges="D2right2 C2D2" />
    </person>
    <vehicle id="car1049" type="car" depart="1468.60" departLane="best" departSpeed="max">
        <route edges="top3D3 D3D2 D2D1 D1D0 D0C0 C0B0 B0A0 A0bottom0" />
    </vehicle>
    <person id="ped1469" depart="1469.00">
        <walk edges="C3D3 C3B3 B3top1" />
    </person>
    <vehicle id="car1050" type="car" depart="1470.00" departLane="best" departSpeed="max">
        <route edges="bottom0A0 A0A1 A1A2 A2A3 A3B3 B3B2" />
    </vehicle>
    <vehicle id="bus42" type="bus_bus" depart="1470.00" departLane="best" departSpeed="max">
        <route edges="right3D3 D3D2 D2D1 D1D0 D0bottom3" />
    </vehicle>
    <vehicle id="truck70" type="truck_truck" depart="1470.00" departLane="best" departSpeed="max">
        <route edges="A1B1 B1B2 B2B3 B3A3 A3left3" />
    </vehicle>
    <vehicle id="moto70" type="moto_motorcycle" depart="1470.00" departLane="best" departSpeed="max">
        <route edges="left3A3 A3B3 B3C3" />
    </vehicle>
    <person id="ped1470" depart="1470.00">
        <walk edges="C0B0 C1C0 C2C1 C2B2" />
    </person>
    <person id="ped1471" depart="1471.00">
        <walk edges="bottom2C0 C0C1 C1C2 C3C2 B3C3" />
    </person>
    <vehicle id="car1051" type="car" depart="1471.40" departLane="best" departSpeed="max">
        <route edges="right1D1 D1C1 C1B1 B1A1 A1A2 A2A3 A3left3" />
    </vehicle>
    <person id="ped1472" depart="1472.00">
        <walk edges="bottom2C0 C0C1 C1B1" />
    </person>
    <vehicle id="car1052" type="car" depart="1472.80" departLane="best" departSpeed="max">
        <route edges="bottom2C0 C0C1 C1D1 D1D2" />
    </vehicle>
    <vehicle id="bike263" type="bike_bicycle" depart="1472.80" departLane="best" departSpeed="max">
        <route edges="C3B3 B3B2 B2B1 B1B0 B0A0 A0A1" />
    </vehicle>
    <person id="ped1473" depart="1473.00">
        <walk edges="A2A3 B3A3 top1B3" />
    </person>
    <person id="ped1474" depart="1474.00">
        <walk edges="B0C0 C1C0 C2C1 D2C2 right2D2" />
    </person>
    <vehicle id="car1053" type="car" depart="1474.20" departLane="best" departSpeed="max">
        <route edges="B2A2 A2A1 A1A0 A0B0" />
    </vehicle>
    <person id="ped1475" depart="1475.00">
        <walk edges="A3B3 B2B3 B1B2 B1C1 C1C0" />
    </person>
    <vehicle id="car1054" type="car" depart="1475.60" departLane="best" departSpeed="max">
        <route edges="B1C1 C1D1 D1right1" />
    </vehicle>
    <person id="ped1476" depart="1476.00">
        <walk edges="bottom0A0 A0A1 A1A2" />
    </person>
    <vehicle id="car1055" type="car" depart="1477.00" departLane="best" departSpeed="max">
        <route edges="D3D2 D2C2 C2C3 C3B3" />
    </vehicle>
    <person id="ped1477" depart="1477.00">
        <walk edges="right2D2 D2C2 C2B2 B2B3" />
    </person>
    <person id="ped1478" depart="1478.00">
        <walk edges="left3A3 A3B3 B3C3 C3D3" />
    </person>
    <vehicle id="car1056" type="car" depart="1478.40" departLane="best" departSpeed="max">
        <route edges="left2A2 A2B2 B2B1 B1C1 C1C2" />
    </vehicle>
    <vehicle id="bike264" type="bike_bicycle" depart="1478.40" departLane="best" departSpeed="max">
        <route edges="B1B0 B0C0 C0D0 D0D1" />
    </vehicle>
    <person id="ped1479" depart="1479.00">
        <walk edges="B2B3 C2B2 D2C2 D1D2" />
    </person>
    <vehicle id="car1057" type="car" depart="1479.80" departLane="best" departSpeed="max">
        <route edges="C2C3 C3D3 D3D2 D2D1 D1right1" />
    </vehicle>
    <person id="ped1480" depart="1480.00">
        <walk edges="B0bottom1 B1B0 B2B1 B3B2 C3B3 top2C3" />
    </person>
    <person id="ped1481" depart="1481.00">
        <walk edges="right2D2 C2D2 B2C2 A2B2 A2A1 A1left1" />
    </person>
    <vehicle id="car1058" type="car" depart="1481.20" departLane="best" departSpeed="max">
        <route edges="B1C1 C1D1 D1D2 D2right2" />
    </vehicle>
    <person id="ped1482" depart="1482.00">
        <walk edges="right3D3 D2D3 D1D2 D0D1 C0D0 B0C0 A0B0 A0bottom0" />
    </person>
    <vehicle id="car1059" type="car" depart="1482.60" departLane="best" departSpeed="max">
        <route edges="right3D3 D3C3 C3B3 B3B2 B2B1 B1B0 B0C0" />
    </vehicle>
    <person id="ped1483" depart="1483.00">
        <walk edges="left3A3 B3A3 C3B3 D3C3" />
    </person>
    <vehicle id="car1060" type="car" depart="1484.00" departLane="best" departSpeed="max">
        <route edges="A2A1 A1B1 B1B2 B2B3 B3top1" />
    </vehicle>
    <vehicle id="bike265" type="bike_bicycle" depart="1484.00" departLane="best" departSpeed="max">
        <route edges="D1C1 C1C2 C2C3 C3D3 D3D2 D2C2" />
    </vehicle>
    <person id="ped1484" depart="1484.00">
        <walk edges="right3D3 C3D3 C3C2 C2B2" />
    </person>
    <person id="ped1485" depart="1485.00">
        <walk edges="C3C2 D3C3 D3top3" />
    </person>
    <vehicle id="car1061" type="car" depart="1485.40" departLane="best" departSpeed="max">
        <route edges="B3A3 A3A2 A2B2 B2C2 C2C1 C1C0" />
    </vehicle>
    <person id="ped1486" depart="1486.00">
        <walk edges="D1D0 D2D1 D2C2 C2B2 B3B2" />
    </person>
    <vehicle id="car1062" type="car" depart="1486.80" departLane="best" departSpeed="max">
        <route edges="right3D3 D3D2 D2D1 D1C1 C1B1 B1B2" />
    </vehicle>
    <person id="ped1487" depart="1487.00">
        <walk edges="B2B3 B2A2 A2left2" />
    </person>
    <person id="ped1488" depart="1488.00">
        <walk edges="D0bottom3 D1D0 D1C1 C2C1 B2C2" />
    </person>
    <vehicle id="car1063" type="car" depart="1488.20" departLane="best" departSpeed="max">
        <route edges="A1A2 A2B2 B2C2 C2C3 C3top2" />
    </vehicle>
    <person id="ped1489" depart="1489.00">
        <walk edges="A0bottom0 A0A1 A1A2 B2A2 B2B3 B3C3" />
    </person>
    <vehicle id="car1064" type="car" depart="1489.60" departLane="best" departSpeed="max">
        <route edges="B3B2 B2A2 A2left2" />
    </vehicle>
    <vehicle id="bike266" type="bike_bicycle" depart="1489.60" departLane="best" departSpeed="max">
        <route edges="B2A2 A2A1 A1A0 A0left0" />
    </vehicle>
    <person id="ped1490" depart="1490.00">
        <walk edges="B2B3 C2B2 C2D2 D2D1" />
    </person>
    <vehicle id="car1065" type="car" depart="1491.00" departLane="best" departSpeed="max">
        <route edges="top1B3 B3B2 B2B1 B1B0 B0A0 A0bottom0" />
    </vehicle>
    <vehicle id="truck71" type="truck_truck" depart="1491.00" departLane="best" departSpeed="max">
        <route edges="A0A1 A1B1 B1C1 C1D1 D1D2" />
    </vehicle>
    <vehicle id="moto71" type="moto_motorcycle" depart="1491.00" departLane="best" departSpeed="max">
        <route edges="bottom2C0 C0B0 B0A0 A0A1 A1A2" />
    </vehicle>
    <person id="ped1491" depart="1491.00">
        <walk edges="D2right2 D2C2 C2B2 B2B3" />
    </person>
    <person id="ped1492" depart="1492.00">
        <walk edges="B1B2 A2B2" />
    </person>
    <vehicle id="car1066" type="car" depart="1492.40" departLane="best" departSpeed="max">
        <route edges="C3D3 D3D2 D2C2 C2B2 B2A2" />
    </vehicle>
    <person id="ped1493" depart="1493.00">
        <walk edges="D3D2 right2D2" />
    </person>
    <vehicle id="car1067" type="car" depart="1493.80" departLane="best" departSpeed="max">
        <route edges="C3B3 B3A3 A3A2 A2A1 A1left1" />
    </vehicle>
    <person id="ped1494" depart="1494.00">
        <walk edges="C0C1 C0B0 B1B0" />
    </person>
    <person id="ped1495" depart="1495.00">
        <walk edges="B2B3 B2A2 A3A2" />
    </person>
    <vehicle id="car1068" type="car" depart="1495.20" departLane="best" departSpeed="max">
        <route edges="C0C1 C1C2 C2D2 D2right2" />
    </vehicle>
    <vehicle id="bike267" type="bike_bicycle" depart="1495.20" departLane="best" departSpeed="max">
        <route edges="C2D2 D2D3 D3C3 C3B3 B3A3 A3top0" />
    </vehicle>
    <person id="ped1496" depart="1496.00">
        <walk edges="A1A0 A1B1 B1C1" />
    </person>
    <vehicle id="car1069" type="car" depart="1496.60" departLane="best" departSpeed="max">
        <route edges="bottom3D0 D0D1 D1D2 D2D3 D3C3 C3B3" />
    </vehicle>
    <person id="ped1497" depart="1497.00">
        <walk edges="left3A3 A3A2 A2A1 A1A0" />
    </person>
    <vehicle id="car1070" type="car" depart="1498.00" departLane="best" departSpeed="max">
        <route edges="right2D2 D2D1 D1D0" />
    </vehicle>
    <person id="ped1498" depart="1498.00">
        <walk edges="bottom1B0 B0B1 B1B2 C2B2 C2C3" />
    </person>
    <person id="ped1499" depart="1499.00">
        <walk edges="D2right2 D2D3 D3top3" />
    </person>
    <vehicle id="car1071" type="car" depart="1499.40" departLane="best" departSpeed="max">
        <route edges="top3D3 D3D2 D2D1 D1C1" />
    </vehicle>
    <person id="ped1500" depart="1500.00">
        <walk edges="D3right3 D2D3 C2D2 B2C2 A2B2 A2A1 A1left1" />
    </person>
    <vehicle id="car1072" type="car" depart="1500.80" departLane="best" departSpeed="max">
        <route edges="D2D3 D3C3 C3C2 C2C1 C1C0 C0bottom2" />
    </vehicle>
    <vehicle id="bike268" type="bike_bicycle" depart="1500.80" departLane="best" departSpeed="max">
        <route edges="A2A3 A3B3 B3C3 C3C2 C2B2 B2B3" />
    </vehicle>
    <person id="ped1501" depart="1501.00">
        <walk edges="top2C3 D3C3 D3right3" />
    </person>
    <person id="ped1502" depart="1502.00">
        <walk edges="A0bottom0 A0B0 B0C0 C0bottom2" />
    </person>
    <vehicle id="car1073" type="car" depart="1502.20" departLane="best" departSpeed="max">
        <route edges="bottom2C0 C0C1 C1C2 C2D2 D2D3 D3C3" />
    </vehicle>
    <person id="ped1503" depart="1503.00">
        <walk edges="B0bottom1 B0B1 C1B1 C1C2 C2D2" />
    </person>
    <vehicle id="car1074" type="car" depart="1503.60" departLane="best" departSpeed="max">
        <route edges="bottom3D0 D0D1 D1C1 C1B1 B1B0" />
    </vehicle>
    <person id="ped1504" depart="1504.00">
        <walk edges="B1B0 B1C1 C0C1" />
    </person>
    <vehicle id="car1075" type="car" depart="1505.00" departLane="best" departSpeed="max">
        <route edges="B3C3 C3C2 C2C1 C1C0 C0B0 B0A0" />
    </vehicle>
    <vehicle id="bus43" type="bus_bus" depart="1505.00" departLane="best" departSpeed="max">
        <route edges="top2C3 C3B3 B3A3 A3A2" />
    </vehicle>
    <person id="ped1505" depart="1505.00">
        <walk edges="C3B3 C2C3" />
    </person>
    <person id="ped1506" depart="1506.00">
        <walk edges="B0bottom1 A0B0 left0A0" />
    </person>
    <vehicle id="car1076" type="car" depart="1506.40" departLane="best" departSpeed="max">
        <route edges="C1C0 C0D0 D0D1 D1D2 D2right2" />
    </vehicle>
    <vehicle id="bike269" type="bike_bicycle" depart="1506.40" departLane="best" departSpeed="max">
        <route edges="A2A1 A1A0 A0B0 B0B1 B1A1" />
    </vehicle>
    <person id="ped1507" depart="1507.00">
        <walk edges="D2right2 D2D1 D1C1" />
    </person>
    <vehicle id="car1077" type="car" depart="1507.80" departLane="best" departSpeed="max">
        <route edges="right2D2 D2C2 C2B2 B2A2 A2A1 A1A0 A0left0" />
    </vehicle>
    <person id="ped1508" depart="1508.00">
        <walk edges="right1D1 D1D2 D2D3 D3top3" />
    </person>
    <person id="ped1509" depart="1509.00">
        <walk edges="A2B2 B2C2 C1C2 C0C1 C0D0 D0bottom3" />
    </person>
    <vehicle id="car1078" type="car" depart="1509.20" departLane="best" departSpeed="max">
        <route edges="top3D3 D3D2 D2D1 D1D0 D0C0 C0bottom2" />
    </vehicle>
    <person id="ped1510" depart="1510.00">
        <walk edges="top0A3 B3A3 B2B3 B1B2 B1C1" />
    </person>
    <vehicle id="car1079" type="car" depart="1510.60" departLane="best" departSpeed="max">
        <route edges="top3D3 D3C3 C3B3 B3A3 A3A2 A2A1 A1A0" />
    </vehicle>
    <person id="ped1511" depart="1511.00">
        <walk edges="C2D2 C2B2 B3B2" />
    </person>
    <vehicle id="car1080" type="car" depart="1512.00" departLane="best" departSpeed="max">
        <route edges="A2B2 B2C2 C2D2 D2D3 D3top3" />
    </vehicle>
    <vehicle id="truck72" type="truck_truck" depart="1512.00" departLane="best" departSpeed="max">
        <route edges="D0C0 C0B0 B0A0 A0A1 A1A2 A2B2" />
    </vehicle>
    <vehicle id="moto72" type="moto_motorcycle" depart="1512.00" departLane="best" departSpeed="max">
        <route edges="top1B3 B3B2 B2C2 C2C1 C1C0 C0B0" />
    </vehicle>
    <vehicle id="bike270" type="bike_bicycle" depart="1512.00" departLane="best" departSpeed="max">
        <route edges="A2A3 A3B3 B3B2 B2B1 B1B0 B0bottom1" />
    </vehicle>
    <person id="ped1512" depart="1512.00">
        <walk edges="left3A3 A3B3 B3C3 C2C3 C1C2 C0C1 D0C0 D0right0" />
    </person>
    <person id="ped1513" depart="1513.00">
        <walk edges="C3D3 C2C3 C1C2 B1C1 B0B1" />
    </person>
    <vehicle id="car1081" type="car" depart="1513.40" departLane="best" departSpeed="max">
        <route edges="right2D2 D2C2 C2B2 B2B1 B1B0 B0bottom1" />
    </vehicle>
    <person id="ped1514" depart="1514.00">
        <walk edges="B0B1 B1B2 B2A2 A3A2" />
    </person>
    <vehicle id="car1082" type="car" depart="1514.80" departLane="best" departSpeed="max">
        <route edges="right3D3 D3D2 D2C2" />
    </vehicle>
    <person id="ped1515" depart="1515.00">
        <walk edges="A2left2 A2A1 A1A0 A0left0" />
    </person>
    <person id="ped1516" depart="1516.00">
        <walk edges="A3left3 left3A3" />
    </person>
    <vehicle id="car1083" type="car" depart="1516.20" departLane="best" departSpeed="max">
        <route edges="B3B2 B2B1 B1C1 C1D1" />
    </vehicle>
    <person id="ped1517" depart="1517.00">
        <walk edges="left0A0 A1A0 A2A1 A3A2 B3A3 C3B3 D3C3" />
    </person>
    <vehicle id="car1084" type="car" depart="1517.60" departLane="best" departSpeed="max">
        <route edges="right3D3 D3C3 C3C2 C2C1 C1C0 C0D0 D0D1" />
    </vehicle>
    <vehicle id="bike271" type="bike_bicycle" depart="1517.60" departLane="best" departSpeed="max">
        <route edges="B3C3 C3C2 C2D2 D2D3" />
    </vehicle>
    <person id="ped1518" depart="1518.00">
        <walk edges="bottom3D0 D0D1 D1D2 D2D3 D3C3 C3B3" />
    </person>
    <vehicle id="car1085" type="car" depart="1519.00" departLane="best" departSpeed="max">
        <route edges="top1B3 B3B2 B2B1 B1B0 B0A0 A0bottom0" />
    </vehicle>
    <person id="ped1519" depart="1519.00">
        <walk edges="D3top3 D3D2 C2D2 B2C2" />
    </person>
    <person id="ped1520" depart="1520.00">
        <walk edges="B2B3 B2B1 A1B1 left1A1" />
    </person>
    <vehicle id="car1086" type="car" depart="1520.40" departLane="best" departSpeed="max">
        <route edges="right0D0 D0D1 D1D2 D2D3 D3right3" />
    </vehicle>
    <person id="ped1521" depart="1521.00">
        <walk edges="B3A3 A2A3 A1A2 A0A1 left0A0" />
    </person>
    <vehicle id="car1087" type="car" depart="1521.80" departLane="best" departSpeed="max">
        <route edges="left0A0 A0B0 B0C0 C0C1 C1B1" />
    </vehicle>
    <person id="ped1522" depart="1522.00">
        <walk edges="C0B0 B0C0" />
    </person>
    <person id="ped1523" depart="1523.00">
        <walk edges="D0D1 C0D0 B0C0 bottom1B0" />
    </person>
    <vehicle id="car1088" type="car" depart="1523.20" departLane="best" departSpeed="max">
        <route edges="C0B0 B0B1 B1B2 B2B3 B3C3 C3D3 D3top3" />
    </vehicle>
    <vehicle id="bike272" type="bike_bicycle" depart="1523.20" departLane="best" departSpeed="max">
        <route edges="C2D2" />
    </vehicle>
    <person id="ped1524" depart="1524.00">
        <walk edges="top0A3 A2A3 A2B2" />
    </person>
    <vehicle id="car1089" type="car" depart="1524.60" departLane="best" departSpeed="max">
        <route edges="D0D1 D1D2 D2C2 C2B2 B2B3 B3top1" />
    </vehicle>
    <person id="ped1525" depart="1525.00">
        <walk edges="C2D2 D1D2 D0D1 right0D0" />
    </person>
    <vehicle id="car1090" type="car" depart="1526.00" departLane="best" departSpeed="max">
        <route edges="B0B1 B1B2 B2A2 A2A3 A3B3" />
    </vehicle>
    <person id="ped1526" depart="1526.00">
        <walk edges="C1C0 B1C1 A1B1 left1A1" />
    </person>
    <person id="ped1527" depart="1527.00">
        <walk edges="D3D2 D3C3 C3B3 B3A3 A3left3" />
    </person>
    <vehicle id="car1091" type="car" depart="1527.40" departLane="best" departSpeed="max">
        <route edges="A0A1 A1A2 A2A3 A3B3 B3C3 C3D3 D3D2" />
    </vehicle>
    <person id="ped1528" depart="1528.00">
        <walk edges="C0bottom2 C1C0 C2C1 B2C2" />
    </person>
    <vehicle id="car1092" type="car" depart="1528.80" departLane="best" departSpeed="max">
        <route edges="C0C1 C1B1 B1A1 A1left1" />
    </vehicle>
    <vehicle id="bike273" type="bike_bicycle" depart="1528.80" departLane="best" departSpeed="max">
        <route edges="B1B0 B0C0 C0D0 D0D1 D1D2 D2D3 D3top3" />
    </vehicle>
    <person id="ped1529" depart="1529.00">
        <walk edges="D0bottom3 D1D0 D2D1 D2C2 C2B2" />
    </person>
    <person id="ped1530" depart="1530.00">
        <walk edges="D1right1 D1C1 C1B1 B1B2" />
    </person>
    <vehicle id="car1093" type="car" depart="1530.20" departLane="best" departSpeed="max">
        <route edges="right0D0 D0C0 C0C1 C1C2 C2C3 C3D3 D3D2" />
    </vehicle>
    <person id="ped1531" depart="1531.00">
        <walk edges="B2B3 B2A2 A3A2" />
    </person>
    <vehicle id="car1094" type="car" depart="1531.60" departLane="best" departSpeed="max">
        <route edges="top0A3 A3A2 A2A1 A1A0 A0B0 B0B1" />
    </vehicle>
    <person id="ped1532" depart="1532.00">
        <walk edges="B3top1 B2B3 B1B2 B0B1 B0bottom1" />
    </person>
    <vehicle id="car1095" type="car" depart="1533.00" departLane="best" departSpeed="max">
        <route edges="A1A0 A0B0 B0B1 B1C1 C1D1" />
    </vehicle>
    <vehicle id="truck73" type="truck_truck" depart="1533.00" departLane="best" departSpeed="max">
        <route edges="left2A2 A2B2 B2C2 C2C3 C3top2" />
    </vehicle>
    <vehicle id="moto73" type="moto_motorcycle" depart="1533.00" departLane="best" departSpeed="max">
        <route edges="bottom1B0 B0B1 B1B2 B2A2 A2left2" />
    </vehicle>
    <person id="ped1533" depart="1533.00">
        <walk edges="A3top0 B3A3 B2B3 B1B2 B0B1" />
    </person>
    <person id="ped1534" depart="1534.00">
        <walk edges="D3right3 D2D3" />
    </person>
    <vehicle id="car1096" type="car" depart="1534.40" departLane="best" departSpeed="max">
        <route edges="top1B3 B3B2 B2B1 B1B0 B0C0 C0D0 D0right0" />
    </vehicle>
    <vehicle id="bike274" type="bike_bicycle" depart="1534.40" departLane="best" departSpeed="max">
        <route edges="bottom2C0 C0C1 C1C2 C2C3 C3B3 B3A3 A3A2" />
    </vehicle>
    <person id="ped1535" depart="1535.00">
        <walk edges="A1A0 A1A2 B2A2 C2B2 C2C3" />
    </person>
    <vehicle id="car1097" type="car" depart="1535.80" departLane="best" departSpeed="max">
        <route edges="top0A3 A3A2 A2B2 B2C2 C2D2 D2D3" />
    </vehicle>
    <person id="ped1536" depart="1536.00">
        <walk edges="right3D3 C3D3 B3C3 B2B3" />
    </person>
    <person id="ped1537" depart="1537.00">
        <walk edges="B0B1 B1B2 B2A2 A2A3" />
    </person>
    <vehicle id="car1098" type="car" depart="1537.20" departLane="best" departSpeed="max">
        <route edges="top2C3 C3C2 C2C1 C1C0 C0B0 B0bottom1" />
    </vehicle>
    <person id="ped1538" depart="1538.00">
        <walk edges="D1D2 D2D3 D3C3 C3B3 B3A3 top0A3" />
    </person>
    <vehicle id="car1099" type="car" depart="1538.60" departLane="best" departSpeed="max">
        <route edges="top2C3 C3C2 C2C1 C1B1 B1B2" />
    </vehicle>
    <person id="ped1539" depart="1539.00">
        <walk edges="A2left2 A1A2" />
    </person>
    <vehicle id="car1100" type="car" depart="1540.00" departLane="best" departSpeed="max">
        <route edges="B0C0 C0C1 C1C2 C2C3 C3B3 B3A3 A3top0" />
    </vehicle>
    <vehicle id="bus44" type="bus_bus" depart="1540.00" departLane="best" departSpeed="max">
        <route edges="C0B0 B0B1 B1B2 B2A2 A2left2" />
    </vehicle>
    <vehicle id="bike275" type="bike_bicycle" depart="1540.00" departLane="best" departSpeed="max">
        <route edges="A0A1 A1A2 A2A3" />
    </vehicle>
    <person id="ped1540" depart="1540.00">
        <walk edges="A2B2 B1B2" />
    </person>
    <person id="ped1541" depart="1541.00">
        <walk edges="A3A2 B2A2 B2C2 C2C1" />
    </person>
    <vehicle id="car1101" type="car" depart="1541.40" departLane="best" departSpeed="max">
        <route edges="top2C3 C3C2 C2D2 D2D1 D1D0" />
    </vehicle>
    <person id="ped1542" depart="1542.00">
        <walk edges="C2C1 C0C1 bottom2C0" />
    </person>
    <vehicle id="car1102" type="car" depart="1542.80" departLane="best" departSpeed="max">
        <route edges="B3B2 B2C2 C2D2 D2D3 D3top3" />
    </vehicle>
    <person id="ped1543" depart="1543.00">
        <walk edges="D3top3 D2D3 D1D2 D0D1 C0D0 B0C0 A0B0" />
    </person>
    <person id="ped1544" depart="1544.00">
        <walk edges="B3B2 B2B1 B1B0 A0B0" />
    </person>
    <vehicle id="car1103" type="car" depart="1544.20" departLane="best" departSpeed="max">
        <route edges="right0D0 D0D1 D1D2 D2D3 D3right3" />
    </vehicle>
    <person id="ped1545" depart="1545.00">
        <walk edges="D2D1 D3D2 D3C3 C3B3 B3A3 top0A3" />
    </person>
    <vehicle id="car1104" type="car" depart="1545.60" departLane="best" departSpeed="max">
        <route edges="right2D2 D2C2 C2B2 B2B3 B3A3 A3A2" />
    </vehicle>
    <vehicle id="bike276" type="bike_bicycle" depart="1545.60" departLane="best" departSpeed="max">
        <route edges="C0B0 B0B1 B1B2 B2B3 B3C3 C3C2" />
    </vehicle>
    <person id="ped1546" depart="1546.00">
        <walk edges="B1B2 B2B1" />
    </person>
    <vehicle id="car1105" type="car" depart="1547.00" departLane="best" departSpeed="max">
        <route edges="left1A1 A1A2 A2B2" />
    </vehicle>
    <person id="ped1547" depart="1547.00">
        <walk edges="C1B1 C2C1 B2C2" />
    </person>
    <person id="ped1548" depart="1548.00">
        <walk edges="C3B3 C2C3 C1C2 C0C1" />
    </person>
    <vehicle id="car1106" type="car" depart="1548.40" departLane="best" departSpeed="max">
        <route edges="B1C1 C1D1 D1D0 D0bottom3" />
    </vehicle>
    <person id="ped1549" depart="1549.00">
        <walk edges="D2D3 D2D1 D1C1" />
    </person>
    <vehicle id="car1107" type="car" depart="1549.80" departLane="best" departSpeed="max">
        <route edges="bottom0A0 A0A1 A1A2 A2A3 A3B3 B3C3 C3D3 D3top3" />
    </vehicle>
    <person id="ped1550" depart="1550.00">
        <walk edges="D3C3 D2D3 D1D2 D1right1" />
    </person>
    <person id="ped1551" depart="1551.00">
        <walk edges="D0D1 D1D2 D2C2 C3C2" />
    </person>
    <vehicle id="car1108" type="car" depart="1551.20" departLane="best" departSpeed="max">
        <route edges="top3D3 D3D2 D2D1 D1D0 D0C0 C0B0 B0A0 A0bottom0" />
    </vehicle>
    <vehicle id="bike277" type="bike_bicycle" depart="1551.20" departLane="best" departSpeed="max">
        <route edges="B1B2 B2A2 A2A1 A1A0 A0bottom0" />
    </vehicle>
    <person id="ped1552" depart="1552.00">
        <walk edges="D1C1 B1C1 A1B1 A1A0" />
    </person>
    <vehicle id="car1109" type="car" depart="1552.60" departLane="best" departSpeed="max">
        <route edges="left1A1 A1A2 A2A3 A3B3 B3C3 C3D3 D3D2" />
    </vehicle>
    <person id="ped1553" depart="1553.00">
        <walk edges="A0A1 A1A2 B2A2 C2B2 D2C2 D2D3 D3right3" />
    </person>
    <vehicle id="car1110" type="car" depart="1554.00" departLane="best" departSpeed="max">
        <route edges="top3D3 D3C3 C3B3 B3A3 A3A2" />
    </vehicle>
    <vehicle id="truck74" type="truck_truck" depart="1554.00" departLane="best" departSpeed="max">
        <route edges="top0A3 A3A2 A2A1 A1A0 A0B0 B0bottom1" />
    </vehicle>
    <vehicle id="moto74" type="moto_motorcycle" depart="1554.00" departLane="best" departSpeed="max">
        <route edges="bottom3D0 D0D1 D1D2 D2right2" />
    </vehicle>
    <person id="ped1554" depart="1554.00">
        <walk edges="top2C3 C3C2 C2C1 C1C0 B0C0 A0B0 A0bottom0" />
    </person>
    <person id="ped1555" depart="1555.00">
        <walk edges="B2A2 B1B2 B0B1 bottom1B0" />
    </person>
    <vehicle id="car1111" type="car" depart="1555.40" departLane="best" departSpeed="max">
        <route edges="left0A0 A0B0 B0C0 C0D0 D0D1 D1D2 D2D3 D3right3" />
    </vehicle>
    <person id="ped1556" depart="1556.00">
        <walk edges="B0A0 A0A1 A1A2 A2A3" />
    </person>
    <vehicle id="car1112" type="car" depart="1556.80" departLane="best" departSpeed="max">
        <route edges="B2B1 B1B0 B0C0 C0D0 D0right0" />
    </vehicle>
    <vehicle id="bike278" type="bike_bicycle" depart="1556.80" departLane="best" departSpeed="max">
        <route edges="left0A0 A0B0 B0B1 B1B2 B2C2 C2C1" />
    </vehicle>
    <person id="ped1557" depart="1557.00">
        <walk edges="C3D3 top2C3" />
    </person>
    <person id="ped1558" depart="1558.00">
        <walk edges="C1C0 C2C1" />
    </person>
    <vehicle id="car1113" type="car" depart="1558.20" departLane="best" departSpeed="max">
        <route edges="C1D1 D1D2 D2D3 D3top3" />
    </vehicle>
    <person id="ped1559" depart="1559.00">
        <walk edges="bottom0A0 A0A1 A1A2 A2A3 A3top0" />
    </person>
    <vehicle id="car1114" type="car" depart="1559.60" departLane="best" departSpeed="max">
        <route edges="B3A3 A3A2 A2B2 B2C2 C2D2 D2right2" />
    </vehicle>
    <person id="ped1560" depart="1560.00">
        <walk edges="D2right2 D2C2 C2B2 B2A2 A3A2" />
    </person>
    <vehicle id="car1115" type="car" depart="1561.00" departLane="best" departSpeed="max">
        <route edges="B0B1 B1C1 C1D1 D1D0 D0bottom3" />
    </vehicle>
    <person id="ped1561" depart="1561.00">
        <walk edges="D3top3 D3D2 C2D2 B2C2 B2B1 B1A1" />
    </person>
    <person id="ped1562" depart="1562.00">
        <walk edges="C0bottom2 C0B0 B0A0 A0left0" />
    </person>
    <vehicle id="car1116" type="car" depart="1562.40" departLane="best" departSpeed="max">
        <route edges="left2A2 A2B2 B2C2 C2D2 D2right2" />
    </vehicle>
    <vehicle id="bike279" type="bike_bicycle" depart="1562.40" departLane="best" departSpeed="max">
        <route edges="D1C1 C1C2 C2D2 D2D3 D3C3" />
    </vehicle>
    <person id="ped1563" depart="1563.00">
        <walk edges="D1right1 D0D1 C0D0 B0C0 A0B0" />
    </person>
    <vehicle id="car1117" type="car" depart="1563.80" departLane="best" departSpeed="max">
        <route edges="bottom1B0 B0B1 B1B2 B2B3 B3A3 A3left3" />
    </vehicle>
    <person id="ped1564" depart="1564.00">
        <walk edges="C2C1 C2B2 B2A2" />
    </person>
    <person id="ped1565" depart="1565.00">
        <walk edges="C2D2 C2B2 B2A2 A3A2 left3A3" />
    </person>
    <vehicle id="car1118" type="car" depart="1565.20" departLane="best" departSpeed="max">
        <route edges="C2B2 B2A2 A2A1 A1A0 A0left0" />
    </vehicle>
    <person id="ped1566" depart="1566.00">
        <walk edges="bottom0A0 A0B0 B0C0 C0D0 D0bottom3" />
    </person>
    <vehicle id="car1119" type="car" depart="1566.60" departLane="best" departSpeed="max">
        <route edges="C2C1 C1B1 B1A1 A1A2" />
    </vehicle>
    <person id="ped1567" depart="1567.00">
        <walk edges="D1C1 C0C1 B0C0 A0B0 bottom0A0" />
    </person>
    <vehicle id="car1120" type="car" depart="1568.00" departLane="best" departSpeed="max">
        <route edges="right1D1 D1D2 D2D3 D3top3" />
    </vehicle>
    <vehicle id="bike280" type="bike_bicycle" depart="1568.00" departLane="best" departSpeed="max">
        <route edges="C2C3 C3B3 B3B2 B2B1 B1B0 B0C0" />
    </vehicle>
    <person id="ped1568" depart="1568.00">
        <walk edges="A1A0 B0A0" />
    </person>
    <person id="ped1569" depart="1569.00">
        <walk edges="right2D2 D1D2 D0D1" />
    </person>
    <vehicle id="car1121" type="car" depart="1569.40" departLane="best" departSpeed="max">
        <route edges="bottom0A0 A0B0 B0C0 C0bottom2" />
    </vehicle>
    <person id="ped1570" depart="1570.00">
        <walk edges="B2A2 B3B2 A3B3" />
    </person>
    <vehicle id="car1122" type="car" depart="1570.80" departLane="best" departSpeed="max">
        <route edges="B0C0 C0C1 C1C2 C2C3 C3B3 B3top1" />
    </vehicle>
    <person id="ped1571" depart="1571.00">
        <walk edges="B1A1 A1A2 A2left2" />
    </person>
    <person id="ped1572" depart="1572.00">
        <walk edges="B3top1 B3A3 top0A3" />
    </person>
    <vehicle id="car1123" type="car" depart="1572.20" departLane="best" departSpeed="max">
        <route edges="top0A3 A3B3 B3C3 C3top2" />
    </vehicle>
    <person id="ped1573" depart="1573.00">
        <walk edges="C1C0 C2C1 C2B2 B2B3" />
    </person>
    <vehicle id="car1124" type="car" depart="1573.60" departLane="best" departSpeed="max">
        <route edges="left3A3 A3A2 A2A1" />
    </vehicle>
    <vehicle id="bike281" type="bike_bicycle" depart="1573.60" departLane="best" departSpeed="max">
        <route edges="C3B3 B3A3 A3A2 A2A1 A1A0" />
    </vehicle>
    <person id="ped1574" depart="1574.00">
        <walk edges="B2B1 C1B1 C0C1 C0D0 D0bottom3" />
    </person>
    <vehicle id="car1125" type="car" depart="1575.00" departLane="best" departSpeed="max">
        <route edges="A3B3 B3C3 C3D3 D3D2 D2C2" />
    </vehicle>
    <vehicle id="bus45" type="bus_bus" depart="1575.00" departLane="best" departSpeed="max">
        <route edges="bottom0A0 A0A1 A1A2 A2A3 A3B3 B3C3 C3D3 D3top3" />
    </vehicle>
    <vehicle id="truck75" type="truck_truck" depart="1575.00" departLane="best" departSpeed="max">
        <route edges="bottom3D0 D0C0 C0B0 B0A0 A0A1" />
    </vehicle>
    <vehicle id="moto75" type="moto_motorcycle" depart="1575.00" departLane="best" departSpeed="max">
        <route edges="top2C3 C3C2 C2C1 C1B1 B1A1 A1left1" />
    </vehicle>
    <person id="ped1575" depart="1575.00">
        <walk edges="D1C1 D2D1 D3D2 C3D3" />
    </person>
    <person id="ped1576" depart="1576.00">
        <walk edges="bottom2C0 C0C1 D1C1 right1D1" />
    </person>
    <vehicle id="car1126" type="car" depart="1576.40" departLane="best" departSpeed="max">
        <route edges="C3D3 D3D2 D2D1 D1D0 D0C0 C0B0 B0A0" />
    </vehicle>
    <person id="ped1577" depart="1577.00">
        <walk edges="top3D3 C3D3 B3C3 B3B2 B2A2" />
    </person>
    <vehicle id="car1127" type="car" depart="1577.80" departLane="best" departSpeed="max">
        <route edges="top2C3 C3C2 C2C1 C1C0 C0B0 B0A0 A0left0" />
    </vehicle>
    <person id="ped1578" depart="1578.00">
        <walk edges="D3C3 C2C3 C1C2 C0C1 B0C0 A0B0 A0bottom0" />
    </person>
    <person id="ped1579" depart="1579.00">
        <walk edges="top2C3 D3C3 D2D3 D1D2" />
    </person>
    <vehicle id="car1128" type="car" depart="1579.20" departLane="best" departSpeed="max">
        <route edges="B3A3 A3A2 A2B2 B2B1 B1A1" />
    </vehicle>
    <vehicle id="bike282" type="bike_bicycle" depart="1579.20" departLane="best" departSpeed="max">
        <route edges="A0B0 B0C0 C0D0 D0D1 D1C1" />
    </vehicle>
    <person id="ped1580" depart="1580.00">
        <walk edges="C1D1 C2C1 C2B2 B2B3" />
    </person>
    <vehicle id="car1129" type="car" depart="1580.60" departLane="best" departSpeed="max">
        <route edges="right1D1 D1C1 C1C0 C0bottom2" />
    </vehicle>
    <person id="ped1581" depart="1581.00">
        <walk edges="B3B2 B2B1 A1B1 A1A0 A0left0" />
    </person>
    <vehicle id="car1130" type="car" depart="1582.00" departLane="best" departSpeed="max">
        <route edges="top1B3 B3B2 B2B1 B1B0 B0A0 A0left0" />
    </vehicle>
    <person id="ped1582" depart="1582.00">
        <walk edges="bottom2C0 B0C0 B0bottom1" />
    </person>
    <person id="ped1583" depart="1583.00">
        <walk edges="D1D2 D2D3" />
    </person>
    <vehicle id="car1131" type="car" depart="1583.40" departLane="best" departSpeed="max">
        <route edges="left1A1 A1B1 B1C1 C1C2 C2C3" />
    </vehicle>
    <person id="ped1584" depart="1584.00">
        <walk edges="A2A3 B2A2 C2B2 C1C2 D1C1" />
    </person>
    <vehicle id="car1132" type="car" depart="1584.80" departLane="best" departSpeed="max">
        <route edges="bottom2C0 C0B0 B0A0 A0bottom0" />
    </vehicle>
    <vehicle id="bike283" type="bike_bicycle" depart="1584.80" departLane="best" departSpeed="max">
        <route edges="C1C2 C2B2 B2B1 B1B0" />
    </vehicle>
    <person id="ped1585" depart="1585.00">
        <walk edges="D0D1 D1C1 C1B1 B1A1 A2A1 left2A2" />
    </person>
    <person id="ped1586" depart="1586.00">
        <walk edges="A2B2 B2C2 C2D2 D1D2" />
    </person>
    <vehicle id="car1133" type="car" depart="1586.20" departLane="best" departSpeed="max">
        <route edges="top2C3 C3C2 C2B2 B2A2 A2A3" />
    </vehicle>
    <person id="ped1587" depart="1587.00">
        <walk edges="D3D2 C2D2" />
    </person>
    <vehicle id="car1134" type="car" depart="1587.60" departLane="best" departSpeed="max">
        <route edges="top1B3 B3B2 B2A2 A2A1" />
    </vehicle>
    <person id="ped1588" depart="1588.00">
        <walk edges="B1C1 B1B2 B2B3 C3B3" />
    </person>
    <vehicle id="car1135" type="car" depart="1589.00" departLane="best" departSpeed="max">
        <route edges="B0C0 C0C1 C1C2 C2B2 B2A2 A2left2" />
    </vehicle>
    <person id="ped1589" depart="1589.00">
        <walk edges="A1B1 B2B1 B3B2 C3B3" />
    </person>
    <person id="ped1590" depart="1590.00">
        <walk edges="C2C1 C3C2 C3B3 B3A3 top0A3" />
    </person>
    <vehicle id="car1136" type="car" depart="1590.40" departLane="best" departSpeed="max">
        <route edges="C2C3 C3B3 B3A3 A3top0" />
    </vehicle>
    <vehicle id="bike284" type="bike_bicycle" depart="1590.40" departLane="best" departSpeed="max">
        <route edges="B1C1 C1D1 D1D0 D0C0" />
    </vehicle>
    <person id="ped1591" depart="1591.00">
        <walk edges="left0A0 A1A0 A2A1 B2A2 C2B2" />
    </person>
    <vehicle id="car1137" type="car" depart="1591.80" departLane="best" departSpeed="max">
        <route edges="C1D1 D1D0 D0C0 C0B0 B0A0 A0bottom0" />
    </vehicle>
    <person id="ped1592" depart="1592.00">
        <walk edges="top1B3 C3B3 D3C3 top3D3" />
    </person>
    <person id="ped1593" depart="1593.00">
        <walk edges="C3B3 C3D3 D2D3 D1D2 D0D1 D0right0" />
    </person>
    <vehicle id="car1138" type="car" depart="1593.20" departLane="best" departSpeed="max">
        <route edges="left1A1 A1B1 B1C1 C1D1 D1right1" />
    </vehicle>
    <person id="ped1594" depart="1594.00">
        <walk edges="A3B3 B3C3 C3D3 D3right3" />
    </person>
    <vehicle id="car1139" type="car" depart="1594.60" departLane="best" departSpeed="max">
        <route edges="B2B3 B3C3 C3C2 C2B2 B2B1 B1B0 B0bottom1" />
    </vehicle>
    <person id="ped1595" depart="1595.00">
        <walk edges="D0D1 D1D2 D2D3 D3C3 C3B3 B3A3 A3top0" />
    </person>
    <vehicle id="car1140" type="car" depart="1596.00" departLane="best" departSpeed="max">
        <route edges="bottom1B0 B0B1 B1B2 B2B3 B3A3 A3top0" />
    </vehicle>
    <vehicle id="truck76" type="truck_truck" depart="1596.00" departLane="best" departSpeed="max">
        <route edges="left1A1 A1A2 A2A3 A3top0" />
    </vehicle>
    <vehicle id="moto76" type="moto_motorcycle" depart="1596.00" departLane="best" departSpeed="max">
        <route edges="B1B2 B2C2 C2D2 D2D3 D3top3" />
    </vehicle>
    <vehicle id="bike285" type="bike_bicycle" depart="1596.00" departLane="best" departSpeed="max">
        <route edges="A3B3 B3B2 B2B1 B1B0 B0A0 A0bottom0" />
    </vehicle>
    <person id="ped1596" depart="1596.00">
        <walk edges="C2D2 D2D1 D1D0 D0bottom3" />
    </person>
    <person id="ped1597" depart="1597.00">
        <walk edges="right3D3 D2D3 D1D2 D0D1" />
    </person>
    <vehicle id="car1141" type="car" depart="1597.40" departLane="best" departSpeed="max">
        <route edges="left3A3 A3B3 B3C3 C3C2 C2B2" />
    </vehicle>
    <person id="ped1598" depart="1598.00">
        <walk edges="C3C2 C3B3 B3A3 top0A3" />
    </person>
    <vehicle id="car1142" type="car" depart="1598.80" departLane="best" departSpeed="max">
        <route edges="C0C1 C1B1 B1A1 A1A0 A0bottom0" />
    </vehicle>
    <person id="ped1599" depart="1599.00">
        <walk edges="B3top1 C3B3 C2C3 C1C2 C1D1 D1D0" />
    </person>
    <person id="ped1600" depart="1600.00">
        <walk edges="D1D0 D0C0" />
    </person>
    <vehicle id="car1143" type="car" depart="1600.20" departLane="best" departSpeed="max">
        <route edges="B0A0 A0A1 A1B1 B1C1 C1D1 D1D2 D2C2" />
    </vehicle>
    <person id="ped1601" depart="1601.00">
        <walk edges="C0D0 B0C0" />
    </person>
    <vehicle id="car1144" type="car" depart="1601.60" departLane="best" departSpeed="max">
        <route edges="D0D1 D1C1 C1B1 B1B2" />
    </vehicle>
    <vehicle id="bike286" type="bike_bicycle" depart="1601.60" departLane="best" departSpeed="max">
        <route edges="A2A1 A1B1 B1C1 C1C2" />
    </vehicle>
    <person id="ped1602" depart="1602.00">
        <walk edges="B2B1 C2B2 D2C2" />
    </person>
    <vehicle id="car1145" type="car" depart="1603.00" departLane="best" departSpeed="max">
        <route edges="bottom2C0 C0C1 C1C2 C2C3 C3top2" />
    </vehicle>
    <person id="ped1603" depart="1603.00">
        <walk edges="D3top3 C3D3 C3C2 C2B2" />
    </person>
    <person id="ped1604" depart="1604.00">
        <walk edges="B1B2 B1B0 A0B0 left0A0" />
    </person>
    <vehicle id="car1146" type="car" depart="1604.40" departLane="best" departSpeed="max">
        <route edges="B3C3 C3D3 D3D2 D2right2" />
    </vehicle>
    <person id="ped1605" depart="1605.00">
        <walk edges="B0C0 B1B0 B2B1 B3B2" />
    </person>
    <vehicle id="car1147" type="car" depart="1605.80" departLane="best" departSpeed="max">
        <route edges="D3D2 D2C2 C2C3 C3B3 B3B2" />
    </vehicle>
    <person id="ped1606" depart="1606.00">
        <walk edges="B3A3 B3C3 C2C3 C1C2 C0C1 C0D0" />
    </person>
    <person id="ped1607" depart="1607.00">
        <walk edges="bottom2C0 C0C1 C1B1 B2B1" />
    </person>
    <vehicle id="car1148" type="car" depart="1607.20" departLane="best" departSpeed="max">
        <route edges="C2C3 C3B3 B3top1" />
    </vehicle>
    <vehicle id="bike287" type="bike_bicycle" depart="1607.20" departLane="best" departSpeed="max">
        <route edges="D2D3 D3C3 C3C2 C2B2 B2A2" />
    </vehicle>
    <person id="ped1608" depart="1608.00">
        <walk edges="B2B1 C2B2 D2C2 D2D3 D3right3" />
    </person>
    <vehicle id="car1149" type="car" depart="1608.60" departLane="best" departSpeed="max">
        <route edges="C1C0 C0B0 B0A0 A0A1 A1A2 A2A3 A3left3" />
    </vehicle>
    <person id="ped1609" depart="1609.00">
        <walk edges="B2B1 B1B0 A0B0 left0A0" />
    </person>
    <vehicle id="car1150" type="car" depart="1610.00" departLane="best" departSpeed="max">
        <route edges="A2B2 B2C2 C2D2 D2D1 D1D0 D0right0" />
    </vehicle>
    <vehicle id="bus46" type="bus_bus" depart="1610.00" departLane="best" departSpeed="max">
        <route edges="C1C0 C0B0 B0B1 B1B2 B2B3 B3C3" />
    </vehicle>
    <person id="ped1610" depart="1610.00">
        <walk edges="D0D1 D1C1 C1B1 B1A1" />
    </person>
    <person id="ped1611" depart="1611.00">
        <walk edges="A1left1 A2A1 A2A3" />
    </person>
    <vehicle id="car1151" type="car" depart="1611.40" departLane="best" departSpeed="max">
        <route edges="left3A3 A3A2 A2A1 A1A0 A0left0" />
    </vehicle>
    <person id="ped1612" depart="1612.00">
        <walk edges="top2C3 C3C2 C2C1 C1C0 B0C0 B0bottom1" />
    </person>
    <vehicle id="car1152" type="car" depart="1612.80" departLane="best" departSpeed="max">
        <route edges="D2D1 D1D0 D0C0 C0bottom2" />
    </vehicle>
    <vehicle id="bike288" type="bike_bicycle" depart="1612.80" departLane="best" departSpeed="max">
        <route edges="B1C1 C1C0 C0D0 D0right0" />
    </vehicle>
    <person id="ped1613" depart="1613.00">
        <walk edges="B3top1 B3B2 A2B2 A2A1" />
    </person>
    <person id="ped1614" depart="1614.00">
        <walk edges="right2D2 D1D2 C1D1 B1C1 B1B0 B0A0" />
    </person>
    <vehicle id="car1153" type="car" depart="1614.20" departLane="best" departSpeed="max">
        <route edges="top3D3 D3D2 D2C2 C2C1 C1D1" />
    </vehicle>
    <person id="ped1615" depart="1615.00">
        <walk edges="top3D3 C3D3 B3C3 A3B3 A3A2" />
    </person>
    <vehicle id="car1154" type="car" depart="1615.60" departLane="best" departSpeed="max">
        <route edges="left0A0 A0B0 B0C0 C0D0 D0D1 D1right1" />
    </vehicle>
    <person id="ped1616" depart="1616.00">
        <walk edges="A0B0 C0B0" />
    </person>
    <vehicle id="car1155" type="car" depart="1617.00" departLane="best" departSpeed="max">
        <route edges="right3D3 D3C3 C3B3 B3B2 B2B1" />
    </vehicle>
    <vehicle id="truck77" type="truck_truck" depart="1617.00" departLane="best" departSpeed="max">
        <route edges="left3A3 A3B3 B3C3 C3D3 D3D2 D2D1 D1D0 D0right0" />
    </vehicle>
    <vehicle id="moto77" type="moto_motorcycle" depart="1617.00" departLane="best" departSpeed="max">
        <route edges="bottom3D0 D0D1 D1D2 D2D3 D3C3 C3C2" />
    </vehicle>
    <person id="ped1617" depart="1617.00">
        <walk edges="C3top2 C3B3 top1B3" />
    </person>
    <person id="ped1618" depart="1618.00">
        <walk edges="A0B0 B1B0 B2B1 B3B2 C3B3 D3C3 top3D3" />
    </person>
    <vehicle id="car1156" type="car" depart="1618.40" departLane="best" departSpeed="max">
        <route edges="left0A0 A0B0 B0C0 C0D0 D0D1 D1D2 D2D3" />
    </vehicle>
    <vehicle id="bike289" type="bike_bicycle" depart="1618.40" departLane="best" departSpeed="max">
        <route edges="bottom1B0 B0B1 B1A1" />
    </vehicle>
    <person id="ped1619" depart="1619.00">
        <walk edges="B0B1 C0B0 D0C0 bottom3D0" />
    </person>
    <vehicle id="car1157" type="car" depart="1619.80" departLane="best" departSpeed="max">
        <route edges="bottom2C0 C0C1 C1C2 C2D2 D2right2" />
    </vehicle>
    <person id="ped1620" depart="1620.00">
        <walk edges="B1C1 B0B1 A0B0 left0A0" />
    </person>
    <person id="ped1621" depart="1621.00">
        <walk edges="D3C3 C2C3 C1C2" />
    </person>
    <vehicle id="car1158" type="car" depart="1621.20" departLane="best" departSpeed="max">
        <route edges="bottom2C0 C0B0 B0A0 A0left0" />
    </vehicle>
    <person id="ped1622" depart="1622.00">
        <walk edges="C0B0 bottom1B0" />
    </person>
    <vehicle id="car1159" type="car" depart="1622.60" departLane="best" departSpeed="max">
        <route edges="top1B3 B3B2 B2B1 B1B0 B0C0 C0D0 D0bottom3" />
    </vehicle>
    <person id="ped1623" depart="1623.00">
        <walk edges="bottom0A0 A0A1 A1A2 B2A2 C2B2 C2C3 C3D3 top3D3" />
    </person>
    <vehicle id="car1160" type="car" depart="1624.00" departLane="best" departSpeed="max">
        <route edges="bottom3D0 D0D1 D1D2 D2right2" />
    </vehicle>
    <vehicle id="bike290" type="bike_bicycle" depart="1624.00" departLane="best" departSpeed="max">
        <route edges="C2D2 D2D3 D3C3 C3B3" />
    </vehicle>
    <person id="ped1624" depart="1624.00">
        <walk edges="B3top1 C3B3 D3C3" />
    </person>
    <person id="ped1625" depart="1625.00">
        <walk edges="top0A3 B3A3 C3B3 D3C3 D2D3 D1D2 right1D1" />
    </person>
    <vehicle id="car1161" type="car" depart="1625.40" departLane="best" departSpeed="max">
        <route edges="right2D2 D2C2 C2C3 C3top2" />
    </vehicle>
    <person id="ped1626" depart="1626.00">
        <walk edges="A3top0 B3A3 B2B3 C2B2" />
    </person>
    <vehicle id="car1162" type="car" depart="1626.80" departLane="best" departSpeed="max">
        <route edges="right1D1 D1C1 C1B1 B1A1 A1A2 A2B2" />
    </vehicle>
    <person id="ped1627" depart="1627.00">
        <walk edges="right1D1 C1D1 B1C1 B0B1" />
    </person>
    <person id="ped1628" depart="1628.00">
        <walk edges="C0D0 C0C1 C1C2 C2C3 D3C3" />
    </person>
    <vehicle id="car1163" type="car" depart="1628.20" departLane="best" departSpeed="max">
        <route edges="right3D3 D3C3 C3B3 B3A3 A3A2 A2A1 A1left1" />
    </vehicle>
    <person id="ped1629" depart="1629.00">
        <walk edges="B0C0 B1B0 A1B1" />
    </person>
    <vehicle id="car1164" type="car" depart="1629.60" departLane="best" departSpeed="max">
        <route edges="bottom1B0 B0B1 B1B2 B2B3 B3C3 C3D3 D3top3" />
    </vehicle>
    <vehicle id="bike291" type="bike_bicycle" depart="1629.60" departLane="best" departSpeed="max">
        <route edges="B3C3 C3C2 C2C1 C1B1 B1A1 A1A0 A0B0" />
    </vehicle>
    <person id="ped1630" depart="1630.00">
        <walk edges="B3C3 A3B3" />
    </person>
    <vehicle id="car1165" type="car" depart="1631.00" departLane="best" departSpeed="max">
        <route edges="bottom1B0 B0B1 B1B2 B2B3 B3C3 C3D3 D3top3" />
    </vehicle>
    <person id="ped1631" depart="1631.00">
        <walk edges="B1B0 B2B1 B3B2 B3A3 A3top0" />
    </person>
    <person id="ped1632" depart="1632.00">
        <walk edges="C1C0 C2C1 C3C2" />
    </person>
    <vehicle id="car1166" type="car" depart="1632.40" departLane="best" departSpeed="max">
        <route edges="left2A2 A2B2 B2C2 C2D2 D2D1 D1right1" />
    </vehicle>
    <person id="ped1633" depart="1633.00">
        <walk edges="B0A0 B1B0 B2B1 B3B2 C3B3 C3top2" />
    </person>
    <vehicle id="car1167" type="car" depart="1633.80" departLane="best" departSpeed="max">
        <route edges="top1B3 B3B2 B2B1 B1B0 B0A0 A0left0" />
    </vehicle>
    <person id="ped1634" depart="1634.00">
        <walk edges="A1left1 A0A1 bottom0A0" />
    </person>
    <person id="ped1635" depart="1635.00">
        <walk edges="D1right1 D0D1 C0D0 B0C0 A0B0 A0bottom0" />
    </person>
    <vehicle id="car1168" type="car" depart="1635.20" departLane="best" departSpeed="max">
        <route edges="bottom0A0 A0A1 A1B1 B1B2" />
    </vehicle>
    <vehicle id="bike292" type="bike_bicycle" depart="1635.20" departLane="best" departSpeed="max">
        <route edges="B0A0 A0A1 A1A2" />
    </vehicle>
    <person id="ped1636" depart="1636.00">
        <walk edges="right0D0 D0D1 right1D1" />
    </person>
    <vehicle id="car1169" type="car" depart="1636.60" departLane="best" departSpeed="max">
        <route edges="D1D0 D0C0 C0B0 B0A0 A0A1 A1A2 A2A3 A3top0" />
    </vehicle>
    <person id="ped1637" depart="1637.00">
        <walk edges="A1B1 C1B1 C1C2" />
    </person>
    <vehicle id="car1170" type="car" depart="1638.00" departLane="best" departSpeed="max">
        <route edges="bottom2C0 C0C1 C1C2 C2D2 D2right2" />
    </vehicle>
    <vehicle id="truck78" type="truck_truck" depart="1638.00" departLane="best" departSpeed="max">
        <route edges="D2C2 C2C3 C3top2" />
    </vehicle>
    <vehicle id="moto78" type="moto_motorcycle" depart="1638.00" departLane="best" departSpeed="max">
        <route edges="right0D0 D0C0 C0C1 C1C2 C2B2 B2A2" />
    </vehicle>
    <person id="ped1638" depart="1638.00">
        <walk edges="A2left2 A2B2 B2C2 C1C2 C0C1" />
    </person>
    <person id="ped1639" depart="1639.00">
        <walk edges="C2C1 C1C0" />
    </person>
    <vehicle id="car1171" type="car" depart="1639.40" departLane="best" departSpeed="max">
        <route edges="bottom3D0 D0D1 D1D2 D2C2 C2B2 B2B1" />
    </vehicle>
    <person id="ped1640" depart="1640.00">
        <walk edges="D1D0 D2D1 D3D2 D3C3" />
    </person>
    <vehicle id="car1172" type="car" depart="1640.80" departLane="best" departSpeed="max">
        <route edges="bottom1B0 B0B1 B1A1 A1left1" />
    </vehicle>
    <vehicle id="bike293" type="bike_bicycle" depart="1640.80" departLane="best" departSpeed="max">
        <route edges="B0C0 C0D0 D0bottom3" />
    </vehicle>
    <person id="ped1641" depart="1641.00">
        <walk edges="A0B0 B0C0 C0D0 D0right0" />
    </person>
    <person id="ped1642" depart="1642.00">
        <walk edges="A2left2 A3A2 left3A3" />
    </person>
    <vehicle id="car1173" type="car" depart="1642.20" departLane="best" departSpeed="max">
        <route edges="left1A1 A1B1 B1C1 C1D1 D1D0 D0right0" />
    </vehicle>
    <person id="ped1643" depart="1643.00">
        <walk edges="bottom1B0 B0B1 B1B2 B2A2 A3A2" />
    </person>
    <vehicle id="car1174" type="car" depart="1643.60" departLane="best" departSpeed="max">
        <route edges="C3C2 C2C1 C1C0 C0bottom2" />
    </vehicle>
    <person id="ped1644" depart="1644.00">
        <walk edges="top3D3 D3D2 D2D1 D1D0" />
    </person>
    <vehicle id="car1175" type="car" depart="1645.00" departLane="best" departSpeed="max">
        <route edges="D2D1 D1C1 C1B1 B1B2 B2A2" />
    </vehicle>
    <vehicle id="bus47" type="bus_bus" depart="1645.00" departLane="best" departSpeed="max">
        <route edges="A2B2 B2B1 B1B0 B0A0 A0bottom0" />
    </vehicle>
    <person id="ped1645" depart="1645.00">
        <walk edges="C3top2 D3C3 D2D3 D1D2 D0D1" />
    </person>
    <person id="ped1646" depart="1646.00">
        <walk edges="left2A2 B2A2 C2B2 C2C3" />
    </person>
    <vehicle id="car1176" type="car" depart="1646.40" departLane="best" departSpeed="max">
        <route edges="bottom0A0 A0A1 A1A2 A2A3 A3B3 B3top1" />
    </vehicle>
    <vehicle id="bike294" type="bike_bicycle" depart="1646.40" departLane="best" departSpeed="max">
        <route edges="top3D3 D3C3 C3top2" />
    </vehicle>
    <person id="ped1647" depart="1647.00">
        <walk edges="C3C2 top2C3" />
    </person>
    <vehicle id="car1177" type="car" depart="1647.80" departLane="best" departSpeed="max">
        <route edges="C3B3 B3A3 A3A2 A2A1 A1left1" />
    </vehicle>
    <person id="ped1648" depart="1648.00">
        <walk edges="B2B3 C3B3" />
    </person>
    <person id="ped1649" depart="1649.00">
        <walk edges="C3top2 C3C2 C2B2" />
    </person>
    <vehicle id="car1178" type="car" depart="1649.20" departLane="best" departSpeed="max">
        <route edges="left1A1 A1B1 B1C1 C1D1 D1D0 D0C0" />
    </vehicle>
    <person id="ped1650" depart="1650.00">
        <walk edges="A0bottom0 A0A1 B1A1 C1B1" />
    </person>
    <vehicle id="car1179" type="car" depart="1650.60" departLane="best" departSpeed="max">
        <route edges="A1B1 B1C1 C1D1 D1D2 D2right2" />
    </vehicle>
    <person id="ped1651" depart="1651.00">
        <walk edges="C2C1 C2B2 B2A2" />
    </person>
    <vehicle id="car1180" type="car" depart="1652.00" departLane="best" departSpeed="max">
        <route edges="D1D2 D2D3 D3C3 C3B3 B3A3 A3left3" />
    </vehicle>
    <vehicle id="bike295" type="bike_bicycle" depart="1652.00" departLane="best" departSpeed="max">
        <route edges="bottom0A0 A0B0 B0B1 B1B2 B2B3 B3A3" />
    </vehicle>
    <person id="ped1652" depart="1652.00">
        <walk edges="B2A2 B2B1 B1B0 B0bottom1" />
    </person>
    <person id="ped1653" depart="1653.00">
        <walk edges="C0bottom2 B0C0 A0B0 left0A0" />
    </person>
    <vehicle id="car1181" type="car" depart="1653.40" departLane="best" departSpeed="max">
        <route edges="top1B3 B3B2 B2B1 B1B0 B0A0 A0bottom0" />
    </vehicle>
    <person id="ped1654" depart="1654.00">
        <walk edges="D3D2 D2D1 D1D0 C0D0 B0C0 B0bottom1" />
    </person>
    <vehicle id="car1182" type="car" depart="1654.80" departLane="best" departSpeed="max">
        <route edges="right3D3 D3C3 C3B3 B3A3 A3top0" />
    </vehicle>
    <person id="ped1655" depart="1655.00">
        <walk edges="top3D3 D3D2 D2D1 C1D1 C1C0" />
    </person>
    <person id="ped1656" depart="1656.00">
        <walk edges="A0left0 A1A0 A2A1 B2A2 C2B2 D2C2 right2D2" />
    </person>
    <vehicle id="car1183" type="car" depart="1656.20" departLane="best" departSpeed="max">
        <route edges="right0D0 D0C0 C0B0 B0B1 B1A1 A1A0" />
    </vehicle>
    <person id="ped1657" depart="1657.00">
        <walk edges="C2C1 C1C0 B0C0 B0bottom1" />
    </person>
    <vehicle id="car1184" type="car" depart="1657.60" departLane="best" departSpeed="max">
        <route edges="top0A3 A3A2 A2A1 A1left1" />
    </vehicle>
    <vehicle id="bike296" type="bike_bicycle" depart="1657.60" departLane="best" departSpeed="max">
        <route edges="B2B1 B1C1 C1D1 D1right1" />
    </vehicle>
    <person id="ped1658" depart="1658.00">
        <walk edges="B3A3 B2B3 B1B2" />
    </person>
    <vehicle id="car1185" type="car" depart="1659.00" departLane="best" departSpeed="max">
        <route edges="top3D3 D3C3 C3B3 B3A3" />
    </vehicle>
    <vehicle id="truck79" type="truck_truck" depart="1659.00" departLane="best" departSpeed="max">
        <route edges="top2C3 C3C2 C2B2 B2A2 A2A3" />
    </vehicle>
    <vehicle id="moto79" type="moto_motorcycle" depart="1659.00" departLane="best" departSpeed="max">
        <route edges="bottom0A0 A0A1 A1A2 A2B2 B2C2 C2D2 D2right2" />
    </vehicle>
    <person id="ped1659" depart="1659.00">
        <walk edges="left3A3 A2A3 A2B2 B2B1" />
    </person>
    <person id="ped1660" depart="1660.00">
        <walk edges="C2C1 C3C2 C3B3 B3A3" />
    </person>
    <vehicle id="car1186" type="car" depart="1660.40" departLane="best" departSpeed="max">
        <route edges="right3D3 D3C3 C3B3 B3A3 A3left3" />
    </vehicle>
    <person id="ped1661" depart="1661.00">
        <walk edges="C0C1 C1C2 C2C3 D3C3 top3D3" />
    </person>
    <vehicle id="car1187" type="car" depart="1661.80" departLane="best" departSpeed="max">
        <route edges="bottom1B0 B0B1 B1B2 B2B3 B3C3 C3D3" />
    </vehicle>
    <person id="ped1662" depart="1662.00">
        <walk edges="B1C1 C1D1 D0D1 D0right0" />
    </person>
    <person id="ped1663" depart="1663.00">
        <walk edges="right0D0 C0D0 B0C0 B0bottom1" />
    </person>
    <vehicle id="car1188" type="car" depart="1663.20" departLane="best" departSpeed="max">
        <route edges="C0B0 B0B1 B1B2 B2A2 A2left2" />
    </vehicle>
    <vehicle id="bike297" type="bike_bicycle" depart="1663.20" departLane="best" departSpeed="max">
        <route edges="bottom0A0 A0A1 A1A2 A2A3 A3B3 B3C3 C3D3 D3top3" />
    </vehicle>
    <person id="ped1664" depart="1664.00">
        <walk edges="D0bottom3 D1D0 D2D1 D3D2 right3D3" />
    </person>
    <vehicle id="car1189" type="car" depart="1664.60" departLane="best" departSpeed="max">
        <route edges="right3D3 D3D2 D2D1 D1D0 D0bottom3" />
    </vehicle>
    <person id="ped1665" depart="1665.00">
        <walk edges="A0left0 A0B0 B0C0" />
    </person>
    <vehicle id="car1190" type="car" depart="1666.00" departLane="best" departSpeed="max">
        <route edges="right3D3 D3D2 D2D1 D1D0 D0C0 C0C1" />
    </vehicle>
    <person id="ped1666" depart="1666.00">
        <walk edges="A3A2 B2A2 C2B2 D2C2" />
    </person>
    <person id="ped1667" depart="1667.00">
        <walk edges="D1C1 C1C2 C2C3 C3top2" />
    </person>
    <vehicle id="car1191" type="car" depart="1667.40" departLane="best" departSpeed="max">
        <route edges="B2C2 C2C3 C3B3 B3A3 A3top0" />
    </vehicle>
    <person id="ped1668" depart="1668.00">
        <walk edges="B1B2 A1B1 A1A0" />
    </person>
    <vehicle id="car1192" type="car" depart="1668.80" departLane="best" departSpeed="max">
        <route edges="bottom3D0 D0D1 D1C1 C1B1 B1A1 A1left1" />
    </vehicle>
    <vehicle id="bike298" type="bike_bicycle" depart="1668.80" departLane="best" departSpeed="max">
        <route edges="D1D2 D2C2 C2B2 B2B1 B1B0 B0A0" />
    </vehicle>
    <person id="ped1669" depart="1669.00">
        <walk edges="D0C0 right0D0" />
    </person>
    <person id="ped1670" depart="1670.00">
        <walk edges="C1D1 C2C1 C3C2" />
    </person>
    <vehicle id="car1193" type="car" depart="1670.20" departLane="best" departSpeed="max">
        <route edges="top0A3 A3A2 A2B2 B2C2 C2D2 D2right2" />
    </vehicle>
    <person id="ped1671" depart="1671.00">
        <walk edges="top2C3 C2C3 C2D2 D2D1" />
    </person>
    <vehicle id="car1194" type="car" depart="1671.60" departLane="best" departSpeed="max">
        <route edges="right3D3 D3D2 D2D1 D1right1" />
    </vehicle>
    <person id="ped1672" depart="1672.00">
        <walk edges="C3B3 C3D3 D2D3 D1D2 D0D1 D0right0" />
    </person>
    <vehicle id="car1195" type="car" depart="1673.00" departLane="best" departSpeed="max">
        <route edges="top1B3 B3B2 B2B1 B1B0 B0C0 C0D0 D0bottom3" />
    </vehicle>
    <person id="ped1673" depart="1673.00">
        <walk edges="top2C3 C2C3 C1C2 C0C1 C0D0" />
    </person>
    <person id="ped1674" depart="1674.00">
        <walk edges="left3A3 A3A2 A2A1 A1A0 left0A0" />
    </person>
    <vehicle id="car1196" type="car" depart="1674.40" departLane="best" departSpeed="max">
        <route edges="C3B3 B3B2 B2B1 B1C1 C1D1 D1right1" />
    </vehicle>
    <vehicle id="bike299" type="bike_bicycle" depart="1674.40" departLane="best" departSpeed="max">
        <route edges="A0B0 B0C0 C0C1 C1C2 C2C3" />
    </vehicle>
    <person id="ped1675" depart="1675.00">
        <walk edges="right1D1 D1D2 D2C2 C3C2" />
    </person>
    <vehicle id="car1197" type="car" depart="1675.80" departLane="best" departSpeed="max">
        <route edges="bottom3D0 D0D1 D1D2 D2D3 D3C3 C3C2" />
    </vehicle>
    <person id="ped1676" depart="1676.00">
        <walk edges="D3top3 D3C3 C3B3 B3A3 A3left3" />
    </person>
    <person id="ped1677" depart="1677.00">
        <walk edges="B2B3 B2B1 B1B0 A0B0 A0bottom0" />
    </person>
    <vehicle id="car1198" type="car" depart="1677.20" departLane="best" departSpeed="max">
        <route edges="B1B2 B2A2 A2A1 A1A0 A0bottom0" />
    </vehicle>
    <person id="ped1678" depart="1678.00">
        <walk edges="C0B0 C1C0 C2C1 B2C2" />
    </person>
    <vehicle id="car1199" type="car" depart="1678.60" departLane="best" departSpeed="max">
        <route edges="D3D2 D2C2 C2B2" />
    </vehicle>
    <person id="ped1679" depart="1679.00">
        <walk edges="D2D1 C1D1 B1C1 A1B1" />
    </person>
    <vehicle id="car1200" type="car" depart="1680.00" departLane="best" departSpeed="max">
        <route edges="B3B2 B2C2 C2D2 D2right2" />
    </vehicle>
    <vehicle id="bus48" type="bus_bus" depart="1680.00" departLane="best" departSpeed="max">
        <route edges="left0A0 A0B0 B0C0 C0C1 C1C2 C2C3" />
    </vehicle>
    <vehicle id="truck80" type="truck_truck" depart="1680.00" departLane="best" departSpeed="max">
        <route edges="right2D2 D2C2 C2B2 B2B3 B3top1" />
    </vehicle>
    <vehicle id="moto80" type="moto_motorcycle" depart="1680.00" departLane="best" departSpeed="max">
        <route edges="left2A2 A2A1 A1A0 A0bottom0" />
    </vehicle>
    <vehicle id="bike300" type="bike_bicycle" depart="1680.00" departLane="best" departSpeed="max">
        <route edges="D0D1 D1C1 C1C0 C0B0" />
    </vehicle>
    <person id="ped1680" depart="1680.00">
        <walk edges="A1left1 A1B1 B0B1" />
    </person>
    <person id="ped1681" depart="1681.00">
        <walk edges="C2B2 B2A2" />
    </person>
    <vehicle id="car1201" type="car" depart="1681.40" departLane="best" departSpeed="max">
        <route edges="left1A1 A1B1 B1B0 B0bottom1" />
    </vehicle>
    <person id="ped1682" depart="1682.00">
        <walk edges="C0bottom2 C1C0" />
    </person>
    <vehicle id="car1202" type="car" depart="1682.80" departLane="best" departSpeed="max">
        <route edges="B2C2 C2D2 D2right2" />
    </vehicle>
    <person id="ped1683" depart="1683.00">
        <walk edges="D3top3 D3D2 D2D1 C1D1 B1C1 A1B1 A1A0" />
    </person>
    <person id="ped1684" depart="1684.00">
        <walk edges="right3D3 D3C3 C3B3 B3top1" />
    </person>
    <vehicle id="car1203" type="car" depart="1684.20" departLane="best" departSpeed="max">
        <route edges="right1D1 D1D0 D0C0" />
    </vehicle>
    <person id="ped1685" depart="1685.00">
        <walk edges="B1C1 B1A1 A1A2" />
    </person>
    <vehicle id="car1204" type="car" depart="1685.60" departLane="best" departSpeed="max">
        <route edges="C3C2 C2C1 C1B1 B1B0" />
    </vehicle>
    <vehicle id="bike301" type="bike_bicycle" depart="1685.60" departLane="best" departSpeed="max">
        <route edges="bottom2C0 C0C1 C1C2 C2B2 B2A2" />
    </vehicle>
    <person id="ped1686" depart="1686.00">
        <walk edges="A3left3 A3B3 B2B3 B1B2 B1C1 C1C0" />
    </person>
    <vehicle id="car1205" type="car" depart="1687.00" departLane="best" departSpeed="max">
        <route edges="B2C2 C2C1 C1C0" />
    </vehicle>
    <person id="ped1687" depart="1687.00">
        <walk edges="B1A1 A0A1" />
    </person>
    <person id="ped1688" depart="1688.00">
        <walk edges="B3C3 C2C3 C1C2 C0C1" />
    </person>
    <vehicle id="car1206" type="car" depart="1688.40" departLane="best" departSpeed="max">
        <route edges="top3D3 D3D2 D2D1" />
    </vehicle>
    <person id="ped1689" depart="1689.00">
        <walk edges="A2A3 B2A2 C2B2 C2D2" />
    </person>
    <vehicle id="car1207" type="car" depart="1689.80" departLane="best" departSpeed="max">
        <route edges="left2A2 A2B2 B2C2 C2C3 C3top2" />
    </vehicle>
    <person id="ped1690" depart="1690.00">
        <walk edges="C2D2 C1C2 C1D1" />
    </person>
    <person id="ped1691" depart="1691.00">
        <walk edges="B0A0 B1B0 A1B1" />
    </person>
    <vehicle id="car1208" type="car" depart="1691.20" departLane="best" departSpeed="max">
        <route edges="C2D2 D2D1 D1C1 C1C2 C2B2 B2A2" />
    </vehicle>
    <vehicle id="bike302" type="bike_bicycle" depart="1691.20" departLane="best" departSpeed="max">
        <route edges="C1D1 D1D2 D2C2 C2C3 C3D3" />
    </vehicle>
    <person id="ped1692" depart="1692.00">
        <walk edges="D0C0 C0B0 B1B0 A1B1" />
    </person>
    <vehicle id="car1209" type="car" depart="1692.60" departLane="best" departSpeed="max">
        <route edges="A1A0 A0B0 B0C0 C0D0 D0right0" />
    </vehicle>
    <person id="ped1693" depart="1693.00">
        <walk edges="A3A2 A1A2 A1B1" />
    </person>
    <vehicle id="car1210" type="car" depart="1694.00" departLane="best" departSpeed="max">
        <route edges="right2D2 D2C2 C2B2 B2A2 A2A1 A1A0 A0B0" />
    </vehicle>
    <person id="ped1694" depart="1694.00">
        <walk edges="right2D2 D1D2 D0D1 C0D0 B0C0" />
    </person>
    <person id="ped1695" depart="1695.00">
        <walk edges="C1D1 D2D1 D3D2" />
    </person>
    <vehicle id="car1211" type="car" depart="1695.40" departLane="best" departSpeed="max">
        <route edges="top1B3 B3C3 C3D3" />
    </vehicle>
    <person id="ped1696" depart="1696.00">
        <walk edges="A0bottom0 A0A1 B1A1" />
    </person>
    <vehicle id="car1212" type="car" depart="1696.80" departLane="best" departSpeed="max">
        <route edges="left1A1 A1A0 A0B0" />
    </vehicle>
    <vehicle id="bike303" type="bike_bicycle" depart="1696.80" departLane="best" departSpeed="max">
        <route edges="D1D0 D0C0 C0B0 B0B1 B1B2 B2B3 B3C3" />
    </vehicle>
    <person id="ped1697" depart="1697.00">
        <walk edges="bottom3D0 D0D1 D1D2 D2D3 D3C3 C3B3 top1B3" />
    </person>
    <person id="ped1698" depart="1698.00">
        <walk edges="top0A3 B3A3 C3B3 D3C3 D3top3" />
    </person>
    <vehicle id="car1213" type="car" depart="1698.20" departLane="best" departSpeed="max">
        <route edges="C2C1 C1D1 D1right1" />
    </vehicle>
    <person id="ped1699" depart="1699.00">
        <walk edges="B1B2 B1B0 A0B0 bottom0A0" />
    </person>
    <vehicle id="car1214" type="car" depart="1699.60" departLane="best" departSpeed="max">
        <route edges="D0D1 D1D2 D2D3 D3top3" />
    </vehicle>
    <person id="ped1700" depart="1700.00">
        <walk edges="right1D1 D1D2 D2D3 D3C3 C3B3 top1B3" />
    </person>
    <vehicle id="car1215" type="car" depart="1701.00" departLane="best" departSpeed="max">
        <route edges="left2A2 A2B2 B2B3" />
    </vehicle>
    <vehicle id="truck81" type="truck_truck" depart="1701.00" departLane="best" departSpeed="max">
        <route edges="top2C3 C3C2 C2C1 C1C0 C0B0 B0A0 A0left0" />
    </vehicle>
    <vehicle id="moto81" type="moto_motorcycle" depart="1701.00" departLane="best" departSpeed="max">
        <route edges="A1B1 B1C1 C1D1 D1right1" />
    </vehicle>
    <person id="ped1701" depart="1701.00">
        <walk edges="right2D2 D2C2 C2B2 B2A2" />
    </person>
    <person id="ped1702" depart="1702.00">
        <walk edges="D3right3 D2D3 D1D2 D0D1 C0D0 B0C0 A0B0 bottom0A0" />
    </person>
    <vehicle id="car1216" type="car" depart="1702.40" departLane="best" departSpeed="max">
        <route edges="C2C1 C1B1 B1B2 B2B3 B3top1" />
    </vehicle>
    <vehicle id="bike304" type="bike_bicycle" depart="1702.40" departLane="best" departSpeed="max">
        <route edges="A3B3 B3B2 B2B1 B1B0 B0A0" />
    </vehicle>
    <person id="ped1703" depart="1703.00">
        <walk edges="B1A1 B2B1" />
    </person>
    <vehicle id="car1217" type="car" depart="1703.80" departLane="best" departSpeed="max">
        <route edges="left3A3 A3B3 B3C3 C3D3 D3D2 D2D1 D1right1" />
    </vehicle>
    <person id="ped1704" depart="1704.00">
        <walk edges="left3A3 B3A3 C3B3 D3C3 D3top3" />
    </person>
    <person id="ped1705" depart="1705.00">
        <walk edges="B2C2 B1B2 B1B0 B0A0" />
    </person>
    <vehicle id="car1218" type="car" depart="1705.20" departLane="best" departSpeed="max">
        <route edges="bottom0A0 A0A1 A1A2" />
    </vehicle>
    <person id="ped1706" depart="1706.00">
        <walk edges="B3top1 A3B3 A3A2" />
    </person>
    <vehicle id="car1219" type="car" depart="1706.60" departLane="best" departSpeed="max">
        <route edges="bottom3D0 D0D1 D1D2 D2D3 D3C3 C3top2" />
    </vehicle>
    <person id="ped1707" depart="1707.00">
        <walk edges="C3B3 C2C3" />
    </person>
    <vehicle id="car1220" type="car" depart="1708.00" departLane="best" departSpeed="max">
        <route edges="right3D3 D3C3 C3B3 B3B2 B2B1 B1B0 B0bottom1" />
    </vehicle>
    <vehicle id="bike305" type="bike_bicycle" depart="1708.00" departLane="best" departSpeed="max">
        <route edges="C1B1 B1A1 A1A0 A0left0" />
    </vehicle>
    <person id="ped1708" depart="1708.00">
        <walk edges="left0A0 B0A0 B0B1" />
    </person>
    <person id="ped1709" depart="1709.00">
        <walk edges="C0C1 C1C2 C2B2 B2A2 A2left2" />
    </person>
    <vehicle id="car1221" type="car" depart="1709.40" departLane="best" departSpeed="max">
        <route edges="left2A2 A2B2 B2C2 C2C1" />
    </vehicle>
    <person id="ped1710" depart="1710.00">
        <walk edges="D1D2 D0D1 right0D0" />
    </person>
    <vehicle id="car1222" type="car" depart="1710.80" departLane="best" departSpeed="max">
        <route edges="D0C0 C0B0 B0A0 A0A1 A1A2" />
    </vehicle>
    <person id="ped1711" depart="1711.00">
        <walk edges="B0B1 C1B1 D1C1 D1D2 D2right2" />
    </person>
    <person id="ped1712" depart="1712.00">
        <walk edges="D1D2 D1D0 C0D0 B0C0 A0B0 left0A0" />
    </person>
    <vehicle id="car1223" type="car" depart="1712.20" departLane="best" departSpeed="max">
        <route edges="A3A2 A2B2 B2C2 C2D2 D2D3 D3top3" />
    </vehicle>
    <person id="ped1713" depart="1713.00">
        <walk edges="B1B0 B2B1 B2A2" />
    </person>
    <vehicle id="car1224" type="car" depart="1713.60" departLane="best" departSpeed="max">
        <route edges="left2A2 A2B2 B2C2 C2D2 D2D3" />
    </vehicle>
    <vehicle id="bike306" type="bike_bicycle" depart="1713.60" departLane="best" departSpeed="max">
        <route edges="C1C2 C2B2" />
    </vehicle>
    <person id="ped1714" depart="1714.00">
        <walk edges="D2right2 C2D2 C2C1" />
    </person>
    <vehicle id="car1225" type="car" depart="1715.00" departLane="best" departSpeed="max">
        <route edges="C2C3 C3D3 D3D2 D2D1 D1D0 D0bottom3" />
    </vehicle>
    <vehicle id="bus49" type="bus_bus" depart="1715.00" departLane="best" departSpeed="max">
        <route edges="bottom3D0 D0D1 D1C1 C1C2 C2C3 C3D3 D3D2" />
    </vehicle>
    <person id="ped1715" depart="1715.00">
        <walk edges="D3C3 B3C3 B3B2 B2A2" />
    </person>
    <person id="ped1716" depart="1716.00">
        <walk edges="A0left0 A1A0 A1A2" />
    </person>
    <vehicle id="car1226" type="car" depart="1716.40" departLane="best" departSpeed="max">
        <route edges="B2B3 B3C3 C3D3 D3D2 D2D1 D1D0 D0right0" />
    </vehicle>
    <person id="ped1717" depart="1717.00">
        <walk edges="C1B1 A1B1 A0A1" />
    </person>
    <vehicle id="car1227" type="car" depart="1717.80" departLane="best" departSpeed="max">
        <route edges="top1B3 B3B2 B2B1 B1C1 C1D1 D1right1" />
    </vehicle>
    <person id="ped1718" depart="1718.00">
        <walk edges="C0B0 B0B1 B1B2 B3B2" />
    </person>
    <person id="ped1719" depart="1719.00">
        <walk edges="D1right1 D2D1 D2C2 C2C3" />
    </person>
    <vehicle id="car1228" type="car" depart="1719.20" departLane="best" departSpeed="max">
        <route edges="right2D2 D2C2 C2B2" />
    </vehicle>
    <vehicle id="bike307" type="bike_bicycle" depart="1719.20" departLane="best" departSpeed="max">
        <route edges="C1C2 C2C3 C3B3 B3top1" />
    </vehicle>
    <person id="ped1720" depart="1720.00">
        <walk edges="B0bottom1 C0B0 D0C0 right0D0" />
    </person>
    <vehicle id="car1229" type="car" depart="1720.60" departLane="best" departSpeed="max">
        <route edges="left3A3 A3B3 B3C3 C3top2" />
    </vehicle>
    <person id="ped1721" depart="1721.00">
        <walk edges="bottom2C0 C0C1 C1B1 B1A1 A2A1 left2A2" />
    </person>
    <vehicle id="car1230" type="car" depart="1722.00" departLane="best" departSpeed="max">
        <route edges="right0D0 D0C0 C0C1 C1C2 C2C3 C3top2" />
    </vehicle>
    <vehicle id="truck82" type="truck_truck" depart="1722.00" departLane="best" departSpeed="max">
        <route edges="bottom3D0 D0C0 C0B0 B0bottom1" />
    </vehicle>
    <vehicle id="moto82" type="moto_motorcycle" depart="1722.00" departLane="best" departSpeed="max">
        <route edges="left1A1 A1B1 B1C1 C1D1 D1D0 D0right0" />
    </vehicle>
    <person id="ped1722" depart="1722.00">
        <walk edges="C0bottom2 C1C0 C2C1 C3C2 C3B3 top1B3" />
    </person>
    <person id="ped1723" depart="1723.00">
        <walk edges="D2D3 D1D2 right1D1" />
    </person>
    <vehicle id="car1231" type="car" depart="1723.40" departLane="best" departSpeed="max">
        <route edges="top3D3 D3C3 C3B3 B3A3 A3left3" />
    </vehicle>
    <person id="ped1724" depart="1724.00">
        <walk edges="B2C2 C1C2 C0C1" />
    </person>
    <vehicle id="car1232" type="car" depart="1724.80" departLane="best" departSpeed="max">
        <route edges="A1B1 B1C1 C1D1 D1D0 D0bottom3" />
    </vehicle>
    <vehicle id="bike308" type="bike_bicycle" depart="1724.80" departLane="best" departSpeed="max">
        <route edges="left2A2 A2B2 B2C2 C2C1 C1C0 C0B0" />
    </vehicle>
    <person id="ped1725" depart="1725.00">
        <walk edges="right1D1 C1D1 C0C1" />
    </person>
    <person id="ped1726" depart="1726.00">
        <walk edges="C1B1 B1B2 B2A2 A3A2" />
    </person>
    <vehicle id="car1233" type="car" depart="1726.20" departLane="best" departSpeed="max">
        <route edges="right0D0 D0D1 D1D2 D2D3 D3C3 C3B3 B3A3 A3A2" />
    </vehicle>
    <person id="ped1727" depart="1727.00">
        <walk edges="left2A2 A2A3" />
    </person>
    <vehicle id="car1234" type="car" depart="1727.60" departLane="best" departSpeed="max">
        <route edges="left0A0 A0B0 B0C0 C0D0 D0D1 D1C1" />
    </vehicle>
    <person id="ped1728" depart="1728.00">
        <walk edges="A2left2 B2A2" />
    </person>
    <vehicle id="car1235" type="car" depart="1729.00" departLane="best" departSpeed="max">
        <route edges="bottom3D0 D0D1 D1D2 D2C2" />
    </vehicle>
    <person id="ped1729" depart="1729.00">
        <walk edges="left2A2 A1A2" />
    </person>
    <person id="ped1730" depart="1730.00">
        <walk edges="bottom1B0 C0B0 C0C1" />
    </person>
    <vehicle id="car1236" type="car" depart="1730.40" departLane="best" departSpeed="max">
        <route edges="B3C3 C3C2 C2C1 C1B1 B1A1 A1A0" />
    </vehicle>
    <vehicle id="bike309" type="bike_bicycle" depart="1730.40" departLane="best" departSpeed="max">
        <route edges="D3D2 D2C2 C2C3 C3B3" />
    </vehicle>
    <person id="ped1731" depart="1731.00">
        <walk edges="A1left1 A2A1 A3A2 A3top0" />
    </person>
    <vehicle id="car1237" type="car" depart="1731.80" departLane="best" departSpeed="max">
        <route edges="B1C1 C1C2 C2C3 C3B3 B3A3 A3left3" />
    </vehicle>
    <person id="ped1732" depart="1732.00">
        <walk edges="A2left2 A2B2 B2C2 C1C2 C1D1 D1D0" />
    </person>
    <person id="ped1733" depart="1733.00">
        <walk edges="C0C1 C1C2 C2C3 C3B3" />
    </person>
    <vehicle id="car1238" type="car" depart="1733.20" departLane="best" departSpeed="max">
        <route edges="right3D3 D3D2 D2D1 D1D0 D0right0" />
    </vehicle>
    <person id="ped1734" depart="1734.00">
        <walk edges="B2B3 A2B2 left2A2" />
    </person>
    <vehicle id="car1239" type="car" depart="1734.60" departLane="best" departSpeed="max">
        <route edges="D1D2 D2C2 C2B2 B2A2 A2A1 A1A0 A0left0" />
    </vehicle>
    <person id="ped1735" depart="1735.00">
        <walk edges="A0left0 A0B0 bottom1B0" />
    </person>
    <vehicle id="car1240" type="car" depart="1736.00" departLane="best" departSpeed="max">
        <route edges="D2D3 D3C3 C3C2 C2C1 C1C0 C0D0 D0right0" />
    </vehicle>
    <vehicle id="bike310" type="bike_bicycle" depart="1736.00" departLane="best" departSpeed="max">
        <route edges="D1D0 D0C0 C0B0 B0bottom1" />
    </vehicle>
    <person id="ped1736" depart="1736.00">
        <walk edges="D2D3 D2D1 D1D0 C0D0 B0C0 A0B0 bottom0A0" />
    </person>
    <person id="ped1737" depart="1737.00">
        <walk edges="A0B0 A1A0 A2A1 left2A2" />
    </person>
    <vehicle id="car1241" type="car" depart="1737.40" departLane="best" departSpeed="max">
        <route edges="D1D2 D2D3 D3C3 C3B3 B3A3 A3left3" />
    </vehicle>
    <person id="ped1738" depart="1738.00">
        <walk edges="left0A0 A1A0 A2A1 A3A2 B3A3 C3B3 D3C3 right3D3" />
    </person>
    <vehicle id="car1242" type="car" depart="1738.80" departLane="best" departSpeed="max">
        <route edges="bottom2C0 C0C1 C1C2 C2D2 D2D3" />
    </vehicle>
    <person id="ped1739" depart="1739.00">
        <walk edges="D3C3 C2C3 C1C2 B1C1 B1B0" />
    </person>
    <person id="ped1740" depart="1740.00">
        <walk edges="B3B2 B2A2" />
    </person>
    <vehicle id="car1243" type="car" depart="1740.20" departLane="best" departSpeed="max">
        <route edges="left1A1 A1B1 B1C1 C1D1 D1D2 D2D3 D3right3" />
    </vehicle>
    <person id="ped1741" depart="1741.00">
        <walk edges="A0A1 A1A2 B2A2 C2B2 C2C3" />
    </person>
    <vehicle id="car1244" type="car" depart="1741.60" departLane="best" departSpeed="max">
        <route edges="A3B3 B3C3 C3D3 D3D2 D2right2" />
    </vehicle>
    <vehicle id="bike311" type="bike_bicycle" depart="1741.60" departLane="best" departSpeed="max">
        <route edges="C0C1 C1C2 C2D2 D2right2" />
    </vehicle>
    <person id="ped1742" depart="1742.00">
        <walk edges="A2left2 A3A2 B3A3 C3B3 D3C3 top3D3" />
    </person>
    <vehicle id="car1245" type="car" depart="1743.00" departLane="best" departSpeed="max">
        <route edges="bottom3D0 D0D1 D1D2 D2right2" />
    </vehicle>
    <vehicle id="truck83" type="truck_truck" depart="1743.00" departLane="best" departSpeed="max">
        <route edges="top3D3 D3D2 D2D1 D1D0 D0C0 C0B0 B0A0 A0bottom0" />
    </vehicle>
    <vehicle id="moto83" type="moto_motorcycle" depart="1743.00" departLane="best" departSpeed="max">
        <route edges="D2D1 D1C1 C1B1 B1B0 B0bottom1" />
    </vehicle>
    <person id="ped1743" depart="1743.00">
        <walk edges="B3B2 B1B2 B0B1 B0C0" />
    </person>
    <person id="ped1744" depart="1744.00">
        <walk edges="C2C3 B2C2 A2B2 A2A1" />
    </person>
    <vehicle id="car1246" type="car" depart="1744.40" departLane="best" departSpeed="max">
        <route edges="bottom0A0 A0A1 A1A2 A2A3 A3top0" />
    </vehicle>
    <person id="ped1745" depart="1745.00">
        <walk edges="bottom0A0 A0A1 B1A1 C1B1 C1C2 C2D2" />
    </person>
    <vehicle id="car1247" type="car" depart="1745.80" departLane="best" departSpeed="max">
        <route edges="A2A3 A3B3 B3C3 C3D3 D3D2 D2D1" />
    </vehicle>
    <person id="ped1746" depart="1746.00">
        <walk edges="A1left1 B1A1 C1B1 C1C2 C2D2" />
    </person>
    <person id="ped1747" depart="1747.00">
        <walk edges="bottom1B0 B0B1 B1A1 A1A2" />
    </person>
    <vehicle id="car1248" type="car" depart="1747.20" departLane="best" departSpeed="max">
        <route edges="bottom0A0 A0B0 B0C0 C0C1 C1B1" />
    </vehicle>
    <vehicle id="bike312" type="bike_bicycle" depart="1747.20" departLane="best" departSpeed="max">
        <route edges="C3C2 C2C1 C1D1 D1D2" />
    </vehicle>
    <person id="ped1748" depart="1748.00">
        <walk edges="A2A1 A2B2 B2C2 C1C2" />
    </person>
    <vehicle id="car1249" type="car" depart="1748.60" departLane="best" departSpeed="max">
        <route edges="right2D2 D2C2 C2B2 B2B3 B3top1" />
    </vehicle>
    <person id="ped1749" depart="1749.00">
        <walk edges="right2D2 D2C2 C3C2" />
    </person>
    <vehicle id="car1250" type="car" depart="1750.00" departLane="best" departSpeed="max">
        <route edges="C3B3 B3B2 B2B1 B1B0 B0C0 C0D0 D0right0" />
    </vehicle>
    <vehicle id="bus50" type="bus_bus" depart="1750.00" departLane="best" departSpeed="max">
        <route edges="top0A3 A3B3 B3C3 C3D3 D3right3" />
    </vehicle>
    <person id="ped1750" depart="1750.00">
        <walk edges="B0B1 bottom1B0" />
    </person>
    <person id="ped1751" depart="1751.00">
        <walk edges="D0bottom3 D0C0 C0B0 B1B0 A1B1" />
    </person>
    <vehicle id="car1251" type="car" depart="1751.40" departLane="best" departSpeed="max">
        <route edges="B3A3 A3A2 A2A1 A1A0 A0B0 B0C0 C0D0 D0right0" />
    </vehicle>
    <person id="ped1752" depart="1752.00">
        <walk edges="B1B0 B2B1 B3B2 top1B3" />
    </person>
    <vehicle id="car1252" type="car" depart="1752.80" departLane="best" departSpeed="max">
        <route edges="B0B1 B1B2 B2C2 C2C3" />
    </vehicle>
    <vehicle id="bike313" type="bike_bicycle" depart="1752.80" departLane="best" departSpeed="max">
        <route edges="C1C2 C2C3 C3B3 B3A3 A3left3" />
    </vehicle>
    <person id="ped1753" depart="1753.00">
        <walk edges="right3D3 D2D3 D1D2 C1D1 C1C0 C0B0" />
    </person>
    <person id="ped1754" depart="1754.00">
        <walk edges="D2D3 top3D3" />
    </person>
    <vehicle id="car1253" type="car" depart="1754.20" departLane="best" departSpeed="max">
        <route edges="left2A2 A2B2 B2B1 B1C1" />
    </vehicle>
    <person id="ped1755" depart="1755.00">
        <walk edges="B1B0 B1B2 C2B2 C2C3 C3D3" />
    </person>
    <vehicle id="car1254" type="car" depart="1755.60" departLane="best" departSpeed="max">
        <route edges="top3D3 D3D2 D2C2 C2B2 B2B1 B1B0" />
    </vehicle>
    <person id="ped1756" depart="1756.00">
        <walk edges="A2A1 A1A0 left0A0" />
    </person>
    <vehicle id="car1255" type="car" depart="1757.00" departLane="best" departSpeed="max">
        <route edges="D3D2 D2C2 C2B2 B2A2 A2A1 A1A0 A0B0" />
    </vehicle>
    <person id="ped1757" depart="1757.00">
        <walk edges="right0D0 D0D1 D1D2 D2D3 D3C3" />
    </person>
    <person id="ped1758" depart="1758.00">
        <walk edges="B3A3 A3A2" />
    </person>
    <vehicle id="car1256" type="car" depart="1758.40" departLane="best" departSpeed="max">
        <route edges="C0B0 B0B1 B1B2 B2C2 C2C3 C3top2" />
    </vehicle>
    <vehicle id="bike314" type="bike_bicycle" depart="1758.40" departLane="best" departSpeed="max">
        <route edges="bottom0A0 A0A1 A1A2 A2B2 B2C2" />
    </vehicle>
    <person id="ped1759" depart="1759.00">
        <walk edges="B1B2 C1B1 D1C1" />
    </person>
    <vehicle id="car1257" type="car" depart="1759.80" departLane="best" departSpeed="max">
        <route edges="right0D0 D0C0 C0B0 B0bottom1" />
    </vehicle>
    <person id="ped1760" depart="1760.00">
        <walk edges="C1C2 C0C1 C0D0 D0bottom3" />
    </person>
    <person id="ped1761" depart="1761.00">
        <walk edges="D0bottom3 D1D0 D1C1 C1C2" />
    </person>
    <vehicle id="car1258" type="car" depart="1761.20" departLane="best" departSpeed="max">
        <route edges="left1A1 A1A2 A2A3" />
    </vehicle>
    <person id="ped1762" depart="1762.00">
        <walk edges="B0bottom1 B0B1 B1B2 C2B2 D2C2 right2D2" />
    </person>
    <vehicle id="car1259" type="car" depart="1762.60" departLane="best" departSpeed="max">
        <route edges="right3D3 D3C3 C3B3 B3A3 A3top0" />
    </vehicle>
    <person id="ped1763" depart="1763.00">
        <walk edges="B3top1 C3B3 C2C3 C1C2 D1C1" />
    </person>
    <vehicle id="car1260" type="car" depart="1764.00" departLane="best" departSpeed="max">
        <route edges="C3D3 D3D2 D2D1 D1D0 D0bottom3" />
    </vehicle>
    <vehicle id="truck84" type="truck_truck" depart="1764.00" departLane="best" departSpeed="max">
        <route edges="A1A0 A0B0 B0C0 C0D0 D0right0" />
    </vehicle>
    <vehicle id="moto84" type="moto_motorcycle" depart="1764.00" departLane="best" departSpeed="max">
        <route edges="D2C2 C2B2 B2A2 A2A3 A3top0" />
    </vehicle>
    <vehicle id="bike315" type="bike_bicycle" depart="1764.00" departLane="best" departSpeed="max">
        <route edges="D2D3 D3C3 C3B3 B3A3 A3A2 A2A1 A1B1" />
    </vehicle>
    <person id="ped1764" depart="1764.00">
        <walk edges="bottom2C0 C0C1 C1B1 B2B1" />
    </person>
    <person id="ped1765" depart="1765.00">
        <walk edges="C3C2 C2C1 B1C1 A1B1 left1A1" />
    </person>
    <vehicle id="car1261" type="car" depart="1765.40" departLane="best" departSpeed="max">
        <route edges="left1A1 A1B1 B1B0 B0bottom1" />
    </vehicle>
    <person id="ped1766" depart="1766.00">
        <walk edges="left3A3 A3B3 B2B3 B2C2 C2C1" />
    </person>
    <vehicle id="car1262" type="car" depart="1766.80" departLane="best" departSpeed="max">
        <route edges="top1B3 B3C3 C3D3 D3top3" />
    </vehicle>
    <person id="ped1767" depart="1767.00">
        <walk edges="B2B3 C3B3 D3C3 top3D3" />
    </person>
    <person id="ped1768" depart="1768.00">
        <walk edges="A1A0 A0B0 B0bottom1" />
    </person>
    <vehicle id="car1263" type="car" depart="1768.20" departLane="best" departSpeed="max">
        <route edges="D2D3 D3C3 C3B3 B3A3 A3A2 A2left2" />
    </vehicle>
    <person id="ped1769" depart="1769.00">
        <walk edges="C0C1 C1C2 C2B2" />
    </person>
    <vehicle id="car1264" type="car" depart="1769.60" departLane="best" departSpeed="max">
        <route edges="top2C3 C3D3 D3D2" />
    </vehicle>
    <vehicle id="bike316" type="bike_bicycle" depart="1769.60" departLane="best" departSpeed="max">
        <route edges="bottom1B0 B0C0 C0D0 D0right0" />
    </vehicle>
    <person id="ped1770" depart="1770.00">
        <walk edges="D1D0 D2D1 D3D2 top3D3" />
    </person>
    <vehicle id="car1265" type="car" depart="1771.00" departLane="best" departSpeed="max">
        <route edges="bottom0A0 A0A1 A1A2 A2A3 A3B3" />
    </vehicle>
    <person id="ped1771" depart="1771.00">
        <walk edges="B0B1 B1B2 C2B2 C2C3" />
    </person>
    <person id="ped1772" depart="1772.00">
        <walk edges="A3top0 B3A3 C3B3 C3D3" />
    </person>
    <vehicle id="car1266" type="car" depart="1772.40" departLane="best" departSpeed="max">
        <route edges="right1D1 D1C1 C1B1 B1A1 A1left1" />
    </vehicle>
    <person id="ped1773" depart="1773.00">
        <walk edges="B2C2 D2C2 right2D2" />
    </person>
    <vehicle id="car1267" type="car" depart="1773.80" departLane="best" departSpeed="max">
        <route edges="B3A3 A3A2 A2A1 A1A0 A0B0 B0bottom1" />
    </vehicle>
    <person id="ped1774" depart="1774.00">
        <walk edges="B0A0 B1B0 B2B1 B3B2 C3B3" />
    </person>
    <person id="ped1775" depart="1775.00">
        <walk edges="left1A1 A2A1" />
    </person>
    <vehicle id="car1268" type="car" depart="1775.20" departLane="best" departSpeed="max">
        <route edges="left3A3 A3A2 A2A1 A1A0 A0bottom0" />
    </vehicle>
    <vehicle id="bike317" type="bike_bicycle" depart="1775.20" departLane="best" departSpeed="max">
        <route edges="A3B3 B3B2 B2A2" />
    </vehicle>
    <person id="ped1776" depart="1776.00">
        <walk edges="A2A3 B3A3 C3B3 D3C3 right3D3" />
    </person>
    <vehicle id="car1269" type="car" depart="1776.60" departLane="best" departSpeed="max">
        <route edges="left3A3 A3A2 A2A1 A1A0 A0bottom0" />
    </vehicle>
    <person id="ped1777" depart="1777.00">
        <walk edges="bottom2C0 C0C1 C1B1 B2B1" />
    </person>
    <vehicle id="car1270" type="car" depart="1778.00" departLane="best" departSpeed="max">
        <route edges="right0D0 D0C0 C0C1 C1C2 C2B2 B2B1" />
    </vehicle>
    <person id="ped1778" depart="1778.00">
        <walk edges="C2D2 C1C2 C0C1" />
    </person>
    <person id="ped1779" depart="1779.00">
        <walk edges="B0B1 B0A0 A0A1" />
    </person>
    <vehicle id="car1271" type="car" depart="1779.40" departLane="best" departSpeed="max">
        <route edges="bottom0A0 A0B0 B0C0 C0bottom2" />
    </vehicle>
    <person id="ped1780" depart="1780.00">
        <walk edges="B0bottom1 B1B0 B2B1 B3B2 A3B3" />
    </person>
    <vehicle id="car1272" type="car" depart="1780.80" departLane="best" departSpeed="max">
        <route edges="bottom2C0 C0C1 C1B1 B1A1 A1left1" />
    </vehicle>
    <vehicle id="bike318" type="bike_bicycle" depart="1780.80" departLane="best" departSpeed="max">
        <route edges="D1D0 D0C0 C0B0 B0B1 B1B2 B2B3" />
    </vehicle>
    <person id="ped1781" depart="1781.00">
        <walk edges="right1D1 D1D2 D2D3 top3D3" />
    </person>
    <person id="ped1782" depart="1782.00">
        <walk edges="D2D3 D3top3" />
    </person>
    <vehicle id="car1273" type="car" depart="1782.20" departLane="best" departSpeed="max">
        <route edges="right0D0 D0D1 D1D2 D2D3 D3C3 C3B3" />
    </vehicle>
    <person id="ped1783" depart="1783.00">
        <walk edges="bottom0A0 A0A1 B1A1 B1B2 B2C2" />
    </person>
    <vehicle id="car1274" type="car" depart="1783.60" departLane="best" departSpeed="max">
        <route edges="D0C0 C0C1 C1C2 C2C3 C3top2" />
    </vehicle>
    <person id="ped1784" depart="1784.00">
        <walk edges="B3A3 C3B3 D3C3 D3top3" />
    </person>
    <vehicle id="car1275" type="car" depart="1785.00" departLane="best" departSpeed="max">
        <route edges="right3D3 D3D2 D2D1 D1C1 C1B1 B1A1 A1A2" />
    </vehicle>
    <vehicle id="bus51" type="bus_bus" depart="1785.00" departLane="best" departSpeed="max">
        <route edges="left1A1 A1A2 A2A3 A3left3" />
    </vehicle>
    <vehicle id="truck85" type="truck_truck" depart="1785.00" departLane="best" departSpeed="max">
        <route edges="left0A0 A0B0 B0C0 C0D0 D0D1 D1right1" />
    </vehicle>
    <vehicle id="moto85" type="moto_motorcycle" depart="1785.00" departLane="best" departSpeed="max">
        <route edges="top2C3 C3C2 C2D2 D2right2" />
    </vehicle>
    <person id="ped1785" depart="1785.00">
        <walk edges="D3D2 D2D1 D1D0 C0D0 B0C0 A0B0" />
    </person>
    <person id="ped1786" depart="1786.00">
        <walk edges="B2B1 A1B1" />
    </person>
    <vehicle id="car1276" type="car" depart="1786.40" departLane="best" departSpeed="max">
        <route edges="right0D0 D0C0 C0B0 B0A0 A0A1 A1left1" />
    </vehicle>
    <vehicle id="bike319" type="bike_bicycle" depart="1786.40" departLane="best" departSpeed="max">
        <route edges="B0A0 A0A1 A1A2 A2B2 B2B1 B1A1 A1A0" />
    </vehicle>
    <person id="ped1787" depart="1787.00">
        <walk edges="B2A2 A1A2 A0A1 A0bottom0" />
    </person>
    <vehicle id="car1277" type="car" depart="1787.80" departLane="best" departSpeed="max">
        <route edges="C0C1 C1C2 C2B2 B2A2 A2left2" />
    </vehicle>
    <person id="ped1788" depart="1788.00">
        <walk edges="A3left3 A3A2 A2A1 A1A0 A0left0" />
    </person>
    <person id="ped1789" depart="1789.00">
        <walk edges="A0B0 B1B0 B2B1 B3B2 C3B3 D3C3" />
    </person>
    <vehicle id="car1278" type="car" depart="1789.20" departLane="best" departSpeed="max">
        <route edges="C2C3 C3B3 B3B2 B2B1 B1B0 B0C0 C0D0" />
    </vehicle>
    <person id="ped1790" depart="1790.00">
        <walk edges="B2A2 C2B2 D2C2 D2D3 D3right3" />
    </person>
    <vehicle id="car1279" type="car" depart="1790.60" departLane="best" departSpeed="max">
        <route edges="C3D3 D3D2 D2D1 D1D0 D0C0 C0B0 B0A0 A0bottom0" />
    </vehicle>
    <person id="ped1791" depart="1791.00">
        <walk edges="D3C3 C2C3 C1C2 C1C0 C0B0" />
    </person>
    <vehicle id="car1280" type="car" depart="1792.00" departLane="best" departSpeed="max">
        <route edges="bottom3D0 D0D1 D1D2 D2C2 C2B2 B2A2 A2left2" />
    </vehicle>
    <vehicle id="bike320" type="bike_bicycle" depart="1792.00" departLane="best" departSpeed="max">
        <route edges="B1B0 B0A0 A0A1 A1left1" />
    </vehicle>
    <person id="ped1792" depart="1792.00">
        <walk edges="B0B1 C1B1 C1C2 C2D2" />
    </person>
    <person id="ped1793" depart="1793.00">
        <walk edges="A2A3 A1A2 A0A1 B0A0" />
    </person>
    <vehicle id="car1281" type="car" depart="1793.40" departLane="best" departSpeed="max">
        <route edges="top2C3 C3C2 C2C1 C1B1 B1B0 B0C0" />
    </vehicle>
    <person id="ped1794" depart="1794.00">
        <walk edges="B0C0 C1C0 C2C1 C3C2 C3top2" />
    </person>
    <vehicle id="car1282" type="car" depart="1794.80" departLane="best" departSpeed="max">
        <route edges="A0A1 A1A2 A2A3 A3B3 B3C3 C3top2" />
    </vehicle>
    <person id="ped1795" depart="1795.00">
        <walk edges="A0A1 A1A2 B2A2 C2B2 C3C2" />
    </person>
    <person id="ped1796" depart="1796.00">
        <walk edges="B3C3 C3D3 D2D3 D1D2 D0D1 bottom3D0" />
    </person>
    <vehicle id="car1283" type="car" depart="1796.20" departLane="best" departSpeed="max">
        <route edges="top1B3 B3B2 B2B1 B1C1 C1D1 D1right1" />
    </vehicle>
    <person id="ped1797" depart="1797.00">
        <walk edges="D3top3 D3D2 C2D2 B2C2 A2B2 left2A2" />
    </person>
    <vehicle id="car1284" type="car" depart="1797.60" departLane="best" departSpeed="max">
        <route edges="left3A3 A3A2 A2A1 A1left1" />
    </vehicle>
    <vehicle id="bike321" type="bike_bicycle" depart="1797.60" departLane="best" departSpeed="max">
        <route edges="B3B2 B2C2 C2C3 C3D3 D3right3" />
    </vehicle>
    <person id="ped1798" depart="1798.00">
        <walk edges="C0B0 B0B1 B1B2 B2A2 A3A2 left3A3" />
    </person>
    <vehicle id="car1285" type="car" depart="1799.00" departLane="best" departSpeed="max">
        <route edges="right0D0 D0C0 C0B0 B0B1 B1A1 A1A0" />
    </vehicle>
    <person id="ped1799" depart="1799.00">
        <walk edges="D1D0 D0C0 C0B0 B0A0" />
    </person>
</routes>