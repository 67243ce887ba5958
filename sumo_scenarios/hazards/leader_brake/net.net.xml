<?xml version="1.0" encoding="UTF-8"?>

<net version="1.20" junctionCornerDetail="5" limitTurnSpeed="5.50" xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" xsi:noNamespaceSchemaLocation="http://sumo.dlr.de/xsd/net_file.xsd">

    <location netOffset="0.00,0.00" convBoundary="0.00,0.00,700.00,0.00" origBoundary="0.00,0.00,700.00,0.00" projParameter="!"/>

    <edge id=":M_0" function="internal">
        <lane id=":M_0_0" index="0" speed="13.89" length="0.10" shape="500.00,-1.60 500.00,-1.60"/>
    </edge>

    <edge id="ME" from="M" to="E" priority="-1">
        <lane id="ME_0" index="0" speed="13.89" length="200.00" shape="500.00,-1.60 700.00,-1.60"/>
    </edge>
    <edge id="WM" from="W" to="M" priority="-1">
        <lane id="WM_0" index="0" speed="13.89" length="500.00" shape="0.00,-1.60 500.00,-1.60"/>
    </edge>

    <junction id="E" type="dead_end" x="700.00" y="0.00" incLanes="ME_0" intLanes="" shape="700.00,-3.20 700.00,0.00"/>
    <junction id="M" type="priority" x="500.00" y="0.00" incLanes="WM_0" intLanes=":M_0_0" shape="500.00,0.00 500.00,-3.20 500.00,0.00">
        <request index="0" response="0" foes="0" cont="0"/>
    </junction>
    <junction id="W" type="dead_end" x="0.00" y="0.00" incLanes="" intLanes="" shape="0.00,0.00 0.00,-3.20"/>

    <connection from="WM" to="ME" fromLane="0" toLane="0" via=":M_0_0" dir="s" state="M"/>

    <connection from=":M_0" to="ME" fromLane="0" toLane="0" dir="s" state="M"/>

</net>
