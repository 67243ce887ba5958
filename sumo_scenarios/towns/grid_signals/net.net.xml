<?xml version="1.0" encoding="UTF-8"?>

<net version="1.20" junctionCornerDetail="5" limitTurnSpeed="5.50" xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" xsi:noNamespaceSchemaLocation="http://sumo.dlr.de/xsd/net_file.xsd">

    <location netOffset="0.00,0.00" convBoundary="0.00,0.00,960.00,960.00" origBoundary="0.00,0.00,960.00,960.00" projParameter="!"/>

    <edge id=":A0_0" function="internal">
        <lane id=":A0_0_0" index="0" speed="6.51" length="9.03" shape="118.40,127.20 118.05,124.75 117.00,123.00 115.25,121.95 112.80,121.60"/>
    </edge>
    <edge id=":A0_1" function="internal">
        <lane id=":A0_1_0" index="0" speed="13.89" length="14.40" shape="118.40,127.20 118.40,112.80"/>
    </edge>
    <edge id=":A0_2" function="internal">
        <lane id=":A0_2_0" index="0" speed="8.00" length="4.07" shape="118.40,127.20 118.95,123.35 119.04,123.20"/>
    </edge>
    <edge id=":A0_12" function="internal">
        <lane id=":A0_12_0" index="0" speed="8.00" length="10.13" shape="119.04,123.20 120.60,120.60 123.35,118.95 127.20,118.40"/>
    </edge>
    <edge id=":A0_3" function="internal">
        <lane id=":A0_3_0" index="0" speed="6.51" length="9.03" shape="127.20,121.60 124.75,121.95 123.00,123.00 121.95,124.75 121.60,127.20"/>
    </edge>
    <edge id=":A0_4" function="internal">
        <lane id=":A0_4_0" index="0" speed="13.89" length="14.40" shape="127.20,121.60 112.80,121.60"/>
    </edge>
    <edge id=":A0_5" function="internal">
        <lane id=":A0_5_0" index="0" speed="8.00" length="4.07" shape="127.20,121.60 123.35,121.05 123.20,120.96"/>
    </edge>
    <edge id=":A0_13" function="internal">
        <lane id=":A0_13_0" index="0" speed="8.00" length="10.13" shape="123.20,120.96 120.60,119.40 118.95,116.65 118.40,112.80"/>
    </edge>
    <edge id=":A0_6" function="internal">
        <lane id=":A0_6_0" index="0" speed="6.51" length="9.03" shape="121.60,112.80 121.95,115.25 123.00,117.00 124.75,118.05 127.20,118.40"/>
    </edge>
    <edge id=":A0_7" function="internal">
        <lane id=":A0_7_0" index="0" speed="13.89" length="14.40" shape="121.60,112.80 121.60,127.20"/>
    </edge>
    <edge id=":A0_8" function="internal">
        <lane id=":A0_8_0" index="0" speed="8.00" length="4.07" shape="121.60,112.80 121.05,116.65 120.96,116.80"/>
    </edge>
    <edge id=":A0_14" function="internal">
        <lane id=":A0_14_0" index="0" speed="8.00" length="10.13" shape="120.96,116.80 119.40,119.40 116.65,121.05 112.80,121.60"/>
    </edge>
    <edge id=":A0_9" function="internal">
        <lane id=":A0_9_0" index="0" speed="6.51" length="9.03" shape="112.80,118.40 115.25,118.05 117.00,117.00 118.05,115.25 118.40,112.80"/>
    </edge>
    <edge id=":A0_10" function="internal">
        <lane id=":A0_10_0" index="0" speed="13.89" length="14.40" shape="112.80,118.40 127.20,118.40"/>
    </edge>
    <edge id=":A0_11" function="internal">
        <lane id=":A0_11_0" index="0" speed="8.00" length="4.07" shape="112.80,118.40 116.65,118.95 116.80,119.04"/>
    </edge>
    <edge id=":A0_15" function="internal">
        <lane id=":A0_15_0" index="0" speed="8.00" length="10.13" shape="116.80,119.04 119.40,120.60 121.05,123.35 121.60,127.20"/>
    </edge>
    <edge id=":A1_0" function="internal">
        <lane id=":A1_0_0" index="0" speed="6.51" length="9.03" shape="118.40,307.20 118.05,304.75 117.00,303.00 115.25,301.95 112.80,301.60"/>
    </edge>
    <edge id=":A1_1" function="internal">
        <lane id=":A1_1_0" index="0" speed="13.89" length="14.40" shape="118.40,307.20 118.40,292.80"/>
    </edge>
    <edge id=":A1_2" function="internal">
        <lane id=":A1_2_0" index="0" speed="8.00" length="4.07" shape="118.40,307.20 118.95,303.35 119.04,303.20"/>
    </edge>
    <edge id=":A1_12" function="internal">
        <lane id=":A1_12_0" index="0" speed="8.00" length="10.13" shape="119.04,303.20 120.60,300.60 123.35,298.95 127.20,298.40"/>
    </edge>
    <edge id=":A1_3" function="internal">
        <lane id=":A1_3_0" index="0" speed="6.51" length="9.03" shape="127.20,301.60 124.75,301.95 123.00,303.00 121.95,304.75 121.60,307.20"/>
    </edge>
    <edge id=":A1_4" function="internal">
        <lane id=":A1_4_0" index="0" speed="13.89" length="14.40" shape="127.20,301.60 112.80,301.60"/>
    </edge>
    <edge id=":A1_5" function="internal">
        <lane id=":A1_5_0" index="0" speed="8.00" length="4.07" shape="127.20,301.60 123.35,301.05 123.20,300.96"/>
    </edge>
    <edge id=":A1_13" function="internal">
        <lane id=":A1_13_0" index="0" speed="8.00" length="10.13" shape="123.20,300.96 120.60,299.40 118.95,296.65 118.40,292.80"/>
    </edge>
    <edge id=":A1_6" function="internal">
        <lane id=":A1_6_0" index="0" speed="6.51" length="9.03" shape="121.60,292.80 121.95,295.25 123.00,297.00 124.75,298.05 127.20,298.40"/>
    </edge>
    <edge id=":A1_7" function="internal">
        <lane id=":A1_7_0" index="0" speed="13.89" length="14.40" shape="121.60,292.80 121.60,307.20"/>
    </edge>
    <edge id=":A1_8" function="internal">
        <lane id=":A1_8_0" index="0" speed="8.00" length="4.07" shape="121.60,292.80 121.05,296.65 120.96,296.80"/>
    </edge>
    <edge id=":A1_14" function="internal">
        <lane id=":A1_14_0" index="0" speed="8.00" length="10.13" shape="120.96,296.80 119.40,299.40 116.65,301.05 112.80,301.60"/>
    </edge>
    <edge id=":A1_9" function="internal">
        <lane id=":A1_9_0" index="0" speed="6.51" length="9.03" shape="112.80,298.40 115.25,298.05 117.00,297.00 118.05,295.25 118.40,292.80"/>
    </edge>
    <edge id=":A1_10" function="internal">
        <lane id=":A1_10_0" index="0" speed="13.89" length="14.40" shape="112.80,298.40 127.20,298.40"/>
    </edge>
    <edge id=":A1_11" function="internal">
        <lane id=":A1_11_0" index="0" speed="8.00" length="4.07" shape="112.80,298.40 116.65,298.95 116.80,299.04"/>
    </edge>
    <edge id=":A1_15" function="internal">
        <lane id=":A1_15_0" index="0" speed="8.00" length="10.13" shape="116.80,299.04 119.40,300.60 121.05,303.35 121.60,307.20"/>
    </edge>
    <edge id=":A2_0" function="internal">
        <lane id=":A2_0_0" index="0" speed="6.51" length="9.03" shape="118.40,487.20 118.05,484.75 117.00,483.00 115.25,481.95 112.80,481.60"/>
    </edge>
    <edge id=":A2_1" function="internal">
        <lane id=":A2_1_0" index="0" speed="13.89" length="14.40" shape="118.40,487.20 118.40,472.80"/>
    </edge>
    <edge id=":A2_2" function="internal">
        <lane id=":A2_2_0" index="0" speed="8.00" length="4.07" shape="118.40,487.20 118.95,483.35 119.04,483.20"/>
    </edge>
    <edge id=":A2_12" function="internal">
        <lane id=":A2_12_0" index="0" speed="8.00" length="10.13" shape="119.04,483.20 120.60,480.60 123.35,478.95 127.20,478.40"/>
    </edge>
    <edge id=":A2_3" function="internal">
        <lane id=":A2_3_0" index="0" speed="6.51" length="9.03" shape="127.20,481.60 124.75,481.95 123.00,483.00 121.95,484.75 121.60,487.20"/>
    </edge>
    <edge id=":A2_4" function="internal">
        <lane id=":A2_4_0" index="0" speed="13.89" length="14.40" shape="127.20,481.60 112.80,481.60"/>
    </edge>
    <edge id=":A2_5" function="internal">
        <lane id=":A2_5_0" index="0" speed="8.00" length="4.07" shape="127.20,481.60 123.35,481.05 123.20,480.96"/>
    </edge>
    <edge id=":A2_13" function="internal">
        <lane id=":A2_13_0" index="0" speed="8.00" length="10.13" shape="123.20,480.96 120.60,479.40 118.95,476.65 118.40,472.80"/>
    </edge>
    <edge id=":A2_6" function="internal">
        <lane id=":A2_6_0" index="0" speed="6.51" length="9.03" shape="121.60,472.80 121.95,475.25 123.00,477.00 124.75,478.05 127.20,478.40"/>
    </edge>
    <edge id=":A2_7" function="internal">
        <lane id=":A2_7_0" index="0" speed="13.89" length="14.40" shape="121.60,472.80 121.60,487.20"/>
    </edge>
    <edge id=":A2_8" function="internal">
        <lane id=":A2_8_0" index="0" speed="8.00" length="4.07" shape="121.60,472.80 121.05,476.65 120.96,476.80"/>
    </edge>
    <edge id=":A2_14" function="internal">
        <lane id=":A2_14_0" index="0" speed="8.00" length="10.13" shape="120.96,476.80 119.40,479.40 116.65,481.05 112.80,481.60"/>
    </edge>
    <edge id=":A2_9" function="internal">
        <lane id=":A2_9_0" index="0" speed="6.51" length="9.03" shape="112.80,478.40 115.25,478.05 117.00,477.00 118.05,475.25 118.40,472.80"/>
    </edge>
    <edge id=":A2_10" function="internal">
        <lane id=":A2_10_0" index="0" speed="13.89" length="14.40" shape="112.80,478.40 127.20,478.40"/>
    </edge>
    <edge id=":A2_11" function="internal">
        <lane id=":A2_11_0" index="0" speed="8.00" length="4.07" shape="112.80,478.40 116.65,478.95 116.80,479.04"/>
    </edge>
    <edge id=":A2_15" function="internal">
        <lane id=":A2_15_0" index="0" speed="8.00" length="10.13" shape="116.80,479.04 119.40,480.60 121.05,483.35 121.60,487.20"/>
    </edge>
    <edge id=":A3_0" function="internal">
        <lane id=":A3_0_0" index="0" speed="6.51" length="9.03" shape="118.40,667.20 118.05,664.75 117.00,663.00 115.25,661.95 112.80,661.60"/>
    </edge>
    <edge id=":A3_1" function="internal">
        <lane id=":A3_1_0" index="0" speed="13.89" length="14.40" shape="118.40,667.20 118.40,652.80"/>
    </edge>
    <edge id=":A3_2" function="internal">
        <lane id=":A3_2_0" index="0" speed="8.00" length="4.07" shape="118.40,667.20 118.95,663.35 119.04,663.20"/>
    </edge>
    <edge id=":A3_12" function="internal">
        <lane id=":A3_12_0" index="0" speed="8.00" length="10.13" shape="119.04,663.20 120.60,660.60 123.35,658.95 127.20,658.40"/>
    </edge>
    <edge id=":A3_3" function="internal">
        <lane id=":A3_3_0" index="0" speed="6.51" length="9.03" shape="127.20,661.60 124.75,661.95 123.00,663.00 121.95,664.75 121.60,667.20"/>
    </edge>
    <edge id=":A3_4" function="internal">
        <lane id=":A3_4_0" index="0" speed="13.89" length="14.40" shape="127.20,661.60 112.80,661.60"/>
    </edge>
    <edge id=":A3_5" function="internal">
        <lane id=":A3_5_0" index="0" speed="8.00" length="4.07" shape="127.20,661.60 123.35,661.05 123.20,660.96"/>
    </edge>
    <edge id=":A3_13" function="internal">
        <lane id=":A3_13_0" index="0" speed="8.00" length="10.13" shape="123.20,660.96 120.60,659.40 118.95,656.65 118.40,652.80"/>
    </edge>
    <edge id=":A3_6" function="internal">
        <lane id=":A3_6_0" index="0" speed="6.51" length="9.03" shape="121.60,652.80 121.95,655.25 123.00,657.00 124.75,658.05 127.20,658.40"/>
    </edge>
    <edge id=":A3_7" function="internal">
        <lane id=":A3_7_0" index="0" speed="13.89" length="14.40" shape="121.60,652.80 121.60,667.20"/>
    </edge>
    <edge id=":A3_8" function="internal">
        <lane id=":A3_8_0" index="0" speed="8.00" length="4.07" shape="121.60,652.80 121.05,656.65 120.96,656.80"/>
    </edge>
    <edge id=":A3_14" function="internal">
        <lane id=":A3_14_0" index="0" speed="8.00" length="10.13" shape="120.96,656.80 119.40,659.40 116.65,661.05 112.80,661.60"/>
    </edge>
    <edge id=":A3_9" function="internal">
        <lane id=":A3_9_0" index="0" speed="6.51" length="9.03" shape="112.80,658.40 115.25,658.05 117.00,657.00 118.05,655.25 118.40,652.80"/>
    </edge>
    <edge id=":A3_10" function="internal">
        <lane id=":A3_10_0" index="0" speed="13.89" length="14.40" shape="112.80,658.40 127.20,658.40"/>
    </edge>
    <edge id=":A3_11" function="internal">
        <lane id=":A3_11_0" index="0" speed="8.00" length="4.07" shape="112.80,658.40 116.65,658.95 116.80,659.04"/>
    </edge>
    <edge id=":A3_15" function="internal">
        <lane id=":A3_15_0" index="0" speed="8.00" length="10.13" shape="116.80,659.04 119.40,660.60 121.05,663.35 121.60,667.20"/>
    </edge>
    <edge id=":A4_0" function="internal">
        <lane id=":A4_0_0" index="0" speed="6.51" length="9.03" shape="118.40,847.20 118.05,844.75 117.00,843.00 115.25,841.95 112.80,841.60"/>
    </edge>
    <edge id=":A4_1" function="internal">
        <lane id=":A4_1_0" index="0" speed="13.89" length="14.40" shape="118.40,847.20 118.40,832.80"/>
    </edge>
    <edge id=":A4_2" function="internal">
        <lane id=":A4_2_0" index="0" speed="8.00" length="4.07" shape="118.40,847.20 118.95,843.35 119.04,843.20"/>
    </edge>
    <edge id=":A4_12" function="internal">
        <lane id=":A4_12_0" index="0" speed="8.00" length="10.13" shape="119.04,843.20 120.60,840.60 123.35,838.95 127.20,838.40"/>
    </edge>
    <edge id=":A4_3" function="internal">
        <lane id=":A4_3_0" index="0" speed="6.51" length="9.03" shape="127.20,841.60 124.75,841.95 123.00,843.00 121.95,844.75 121.60,847.20"/>
    </edge>
    <edge id=":A4_4" function="internal">
        <lane id=":A4_4_0" index="0" speed="13.89" length="14.40" shape="127.20,841.60 112.80,841.60"/>
    </edge>
    <edge id=":A4_5" function="internal">
        <lane id=":A4_5_0" index="0" speed="8.00" length="4.07" shape="127.20,841.60 123.35,841.05 123.20,840.96"/>
    </edge>
    <edge id=":A4_13" function="internal">
        <lane id=":A4_13_0" index="0" speed="8.00" length="10.13" shape="123.20,840.96 120.60,839.40 118.95,836.65 118.40,832.80"/>
    </edge>
    <edge id=":A4_6" function="internal">
        <lane id=":A4_6_0" index="0" speed="6.51" length="9.03" shape="121.60,832.80 121.95,835.25 123.00,837.00 124.75,838.05 127.20,838.40"/>
    </edge>
    <edge id=":A4_7" function="internal">
        <lane id=":A4_7_0" index="0" speed="13.89" length="14.40" shape="121.60,832.80 121.60,847.20"/>
    </edge>
    <edge id=":A4_8" function="internal">
        <lane id=":A4_8_0" index="0" speed="8.00" length="4.07" shape="121.60,832.80 121.05,836.65 120.96,836.80"/>
    </edge>
    <edge id=":A4_14" function="internal">
        <lane id=":A4_14_0" index="0" speed="8.00" length="10.13" shape="120.96,836.80 119.40,839.40 116.65,841.05 112.80,841.60"/>
    </edge>
    <edge id=":A4_9" function="internal">
        <lane id=":A4_9_0" index="0" speed="6.51" length="9.03" shape="112.80,838.40 115.25,838.05 117.00,837.00 118.05,835.25 118.40,832.80"/>
    </edge>
    <edge id=":A4_10" function="internal">
        <lane id=":A4_10_0" index="0" speed="13.89" length="14.40" shape="112.80,838.40 127.20,838.40"/>
    </edge>
    <edge id=":A4_11" function="internal">
        <lane id=":A4_11_0" index="0" speed="8.00" length="4.07" shape="112.80,838.40 116.65,838.95 116.80,839.04"/>
    </edge>
    <edge id=":A4_15" function="internal">
        <lane id=":A4_15_0" index="0" speed="8.00" length="10.13" shape="116.80,839.04 119.40,840.60 121.05,843.35 121.60,847.20"/>
    </edge>
    <edge id=":B0_0" function="internal">
        <lane id=":B0_0_0" index="0" speed="6.51" length="9.03" shape="298.40,127.20 298.05,124.75 297.00,123.00 295.25,121.95 292.80,121.60"/>
    </edge>
    <edge id=":B0_1" function="internal">
        <lane id=":B0_1_0" index="0" speed="13.89" length="14.40" shape="298.40,127.20 298.40,112.80"/>
    </edge>
    <edge id=":B0_2" function="internal">
        <lane id=":B0_2_0" index="0" speed="8.00" length="4.07" shape="298.40,127.20 298.95,123.35 299.04,123.20"/>
    </edge>
    <edge id=":B0_12" function="internal">
        <lane id=":B0_12_0" index="0" speed="8.00" length="10.13" shape="299.04,123.20 300.60,120.60 303.35,118.95 307.20,118.40"/>
    </edge>
    <edge id=":B0_3" function="internal">
        <lane id=":B0_3_0" index="0" speed="6.51" length="9.03" shape="307.20,121.60 304.75,121.95 303.00,123.00 301.95,124.75 301.60,127.20"/>
    </edge>
    <edge id=":B0_4" function="internal">
        <lane id=":B0_4_0" index="0" speed="13.89" length="14.40" shape="307.20,121.60 292.80,121.60"/>
    </edge>
    <edge id=":B0_5" function="internal">
        <lane id=":B0_5_0" index="0" speed="8.00" length="4.07" shape="307.20,121.60 303.35,121.05 303.20,120.96"/>
    </edge>
    <edge id=":B0_13" function="internal">
        <lane id=":B0_13_0" index="0" speed="8.00" length="10.13" shape="303.20,120.96 300.60,119.40 298.95,116.65 298.40,112.80"/>
    </edge>
    <edge id=":B0_6" function="internal">
        <lane id=":B0_6_0" index="0" speed="6.51" length="9.03" shape="301.60,112.80 301.95,115.25 303.00,117.00 304.75,118.05 307.20,118.40"/>
    </edge>
    <edge id=":B0_7" function="internal">
        <lane id=":B0_7_0" index="0" speed="13.89" length="14.40" shape="301.60,112.80 301.60,127.20"/>
    </edge>
    <edge id=":B0_8" function="internal">
        <lane id=":B0_8_0" index="0" speed="8.00" length="4.07" shape="301.60,112.80 301.05,116.65 300.96,116.80"/>
    </edge>
    <edge id=":B0_14" function="internal">
        <lane id=":B0_14_0" index="0" speed="8.00" length="10.13" shape="300.96,116.80 299.40,119.40 296.65,121.05 292.80,121.60"/>
    </edge>
    <edge id=":B0_9" function="internal">
        <lane id=":B0_9_0" index="0" speed="6.51" length="9.03" shape="292.80,118.40 295.25,118.05 297.00,117.00 298.05,115.25 298.40,112.80"/>
    </edge>
    <edge id=":B0_10" function="internal">
        <lane id=":B0_10_0" index="0" speed="13.89" length="14.40" shape="292.80,118.40 307.20,118.40"/>
    </edge>
    <edge id=":B0_11" function="internal">
        <lane id=":B0_11_0" index="0" speed="8.00" length="4.07" shape="292.80,118.40 296.65,118.95 296.80,119.04"/>
    </edge>
    <edge id=":B0_15" function="internal">
        <lane id=":B0_15_0" index="0" speed="8.00" length="10.13" shape="296.80,119.04 299.40,120.60 301.05,123.35 301.60,127.20"/>
    </edge>
    <edge id=":B1_0" function="internal">
        <lane id=":B1_0_0" index="0" speed="6.51" length="9.03" shape="298.40,307.20 298.05,304.75 297.00,303.00 295.25,301.95 292.80,301.60"/>
    </edge>
    <edge id=":B1_1" function="internal">
        <lane id=":B1_1_0" index="0" speed="13.89" length="14.40" shape="298.40,307.20 298.40,292.80"/>
    </edge>
    <edge id=":B1_2" function="internal">
        <lane id=":B1_2_0" index="0" speed="8.00" length="4.07" shape="298.40,307.20 298.95,303.35 299.04,303.20"/>
    </edge>
    <edge id=":B1_12" function="internal">
        <lane id=":B1_12_0" index="0" speed="8.00" length="10.13" shape="299.04,303.20 300.60,300.60 303.35,298.95 307.20,298.40"/>
    </edge>
    <edge id=":B1_3" function="internal">
        <lane id=":B1_3_0" index="0" speed="6.51" length="9.03" shape="307.20,301.60 304.75,301.95 303.00,303.00 301.95,304.75 301.60,307.20"/>
    </edge>
    <edge id=":B1_4" function="internal">
        <lane id=":B1_4_0" index="0" speed="13.89" length="14.40" shape="307.20,301.60 292.80,301.60"/>
    </edge>
    <edge id=":B1_5" function="internal">
        <lane id=":B1_5_0" index="0" speed="8.00" length="4.07" shape="307.20,301.60 303.35,301.05 303.20,300.96"/>
    </edge>
    <edge id=":B1_13" function="internal">
        <lane id=":B1_13_0" index="0" speed="8.00" length="10.13" shape="303.20,300.96 300.60,299.40 298.95,296.65 298.40,292.80"/>
    </edge>
    <edge id=":B1_6" function="internal">
        <lane id=":B1_6_0" index="0" speed="6.51" length="9.03" shape="301.60,292.80 301.95,295.25 303.00,297.00 304.75,298.05 307.20,298.40"/>
    </edge>
    <edge id=":B1_7" function="internal">
        <lane id=":B1_7_0" index="0" speed="13.89" length="14.40" shape="301.60,292.80 301.60,307.20"/>
    </edge>
    <edge id=":B1_8" function="internal">
        <lane id=":B1_8_0" index="0" speed="8.00" length="4.07" shape="301.60,292.80 301.05,296.65 300.96,296.80"/>
    </edge>
    <edge id=":B1_14" function="internal">
        <lane id=":B1_14_0" index="0" speed="8.00" length="10.13" shape="300.96,296.80 299.40,299.40 296.65,301.05 292.80,301.60"/>
    </edge>
    <edge id=":B1_9" function="internal">
        <lane id=":B1_9_0" index="0" speed="6.51" length="9.03" shape="292.80,298.40 295.25,298.05 297.00,297.00 298.05,295.25 298.40,292.80"/>
    </edge>
    <edge id=":B1_10" function="internal">
        <lane id=":B1_10_0" index="0" speed="13.89" length="14.40" shape="292.80,298.40 307.20,298.40"/>
    </edge>
    <edge id=":B1_11" function="internal">
        <lane id=":B1_11_0" index="0" speed="8.00" length="4.07" shape="292.80,298.40 296.65,298.95 296.80,299.04"/>
    </edge>
    <edge id=":B1_15" function="internal">
        <lane id=":B1_15_0" index="0" speed="8.00" length="10.13" shape="296.80,299.04 299.40,300.60 301.05,303.35 301.60,307.20"/>
    </edge>
    <edge id=":B2_0" function="internal">
        <lane id=":B2_0_0" index="0" speed="6.51" length="9.03" shape="298.40,487.20 298.05,484.75 297.00,483.00 295.25,481.95 292.80,481.60"/>
    </edge>
    <edge id=":B2_1" function="internal">
        <lane id=":B2_1_0" index="0" speed="13.89" length="14.40" shape="298.40,487.20 298.40,472.80"/>
    </edge>
    <edge id=":B2_2" function="internal">
        <lane id=":B2_2_0" index="0" speed="8.00" length="4.07" shape="298.40,487.20 298.95,483.35 299.04,483.20"/>
    </edge>
    <edge id=":B2_12" function="internal">
        <lane id=":B2_12_0" index="0" speed="8.00" length="10.13" shape="299.04,483.20 300.60,480.60 303.35,478.95 307.20,478.40"/>
    </edge>
    <edge id=":B2_3" function="internal">
        <lane id=":B2_3_0" index="0" speed="6.51" length="9.03" shape="307.20,481.60 304.75,481.95 303.00,483.00 301.95,484.75 301.60,487.20"/>
    </edge>
    <edge id=":B2_4" function="internal">
        <lane id=":B2_4_0" index="0" speed="13.89" length="14.40" shape="307.20,481.60 292.80,481.60"/>
    </edge>
    <edge id=":B2_5" function="internal">
        <lane id=":B2_5_0" index="0" speed="8.00" length="4.07" shape="307.20,481.60 303.35,481.05 303.20,480.96"/>
    </edge>
    <edge id=":B2_13" function="internal">
        <lane id=":B2_13_0" index="0" speed="8.00" length="10.13" shape="303.20,480.96 300.60,479.40 298.95,476.65 298.40,472.80"/>
    </edge>
    <edge id=":B2_6" function="internal">
        <lane id=":B2_6_0" index="0" speed="6.51" length="9.03" shape="301.60,472.80 301.95,475.25 303.00,477.00 304.75,478.05 307.20,478.40"/>
    </edge>
    <edge id=":B2_7" function="internal">
        <lane id=":B2_7_0" index="0" speed="13.89" length="14.40" shape="301.60,472.80 301.60,487.20"/>
    </edge>
    <edge id=":B2_8" function="internal">
        <lane id=":B2_8_0" index="0" speed="8.00" length="4.07" shape="301.60,472.80 301.05,476.65 300.96,476.80"/>
    </edge>
    <edge id=":B2_14" function="internal">
        <lane id=":B2_14_0" index="0" speed="8.00" length="10.13" shape="300.96,476.80 299.40,479.40 296.65,481.05 292.80,481.60"/>
    </edge>
    <edge id=":B2_9" function="internal">
        <lane id=":B2_9_0" index="0" speed="6.51" length="9.03" shape="292.80,478.40 295.25,478.05 297.00,477.00 298.05,475.25 298.40,472.80"/>
    </edge>
    <edge id=":B2_10" function="internal">
        <lane id=":B2_10_0" index="0" speed="13.89" length="14.40" shape="292.80,478.40 307.20,478.40"/>
    </edge>
    <edge id=":B2_11" function="internal">
        <lane id=":B2_11_0" index="0" speed="8.00" length="4.07" shape="292.80,478.40 296.65,478.95 296.80,479.04"/>
    </edge>
    <edge id=":B2_15" function="internal">
        <lane id=":B2_15_0" index="0" speed="8.00" length="10.13" shape="296.80,479.04 299.40,480.60 301.05,483.35 301.60,487.20"/>
    </edge>
    <edge id=":B3_0" function="internal">
        <lane id=":B3_0_0" index="0" speed="6.51" length="9.03" shape="298.40,667.20 298.05,664.75 297.00,663.00 295.25,661.95 292.80,661.60"/>
    </edge>
    <edge id=":B3_1" function="internal">
        <lane id=":B3_1_0" index="0" speed="13.89" length="14.40" shape="298.40,667.20 298.40,652.80"/>
    </edge>
    <edge id=":B3_2" function="internal">
        <lane id=":B3_2_0" index="0" speed="8.00" length="4.07" shape="298.40,667.20 298.95,663.35 299.04,663.20"/>
    </edge>
    <edge id=":B3_12" function="internal">
        <lane id=":B3_12_0" index="0" speed="8.00" length="10.13" shape="299.04,663.20 300.60,660.60 303.35,658.95 307.20,658.40"/>
    </edge>
    <edge id=":B3_3" function="internal">
        <lane id=":B3_3_0" index="0" speed="6.51" length="9.03" shape="307.20,661.60 304.75,661.95 303.00,663.00 301.95,664.75 301.60,667.20"/>
    </edge>
    <edge id=":B3_4" function="internal">
        <lane id=":B3_4_0" index="0" speed="13.89" length="14.40" shape="307.20,661.60 292.80,661.60"/>
    </edge>
    <edge id=":B3_5" function="internal">
        <lane id=":B3_5_0" index="0" speed="8.00" length="4.07" shape="307.20,661.60 303.35,661.05 303.20,660.96"/>
    </edge>
    <edge id=":B3_13" function="internal">
        <lane id=":B3_13_0" index="0" speed="8.00" length="10.13" shape="303.20,660.96 300.60,659.40 298.95,656.65 298.40,652.80"/>
    </edge>
    <edge id=":B3_6" function="internal">
        <lane id=":B3_6_0" index="0" speed="6.51" length="9.03" shape="301.60,652.80 301.95,655.25 303.00,657.00 304.75,658.05 307.20,658.40"/>
    </edge>
    <edge id=":B3_7" function="internal">
        <lane id=":B3_7_0" index="0" speed="13.89" length="14.40" shape="301.60,652.80 301.60,667.20"/>
    </edge>
    <edge id=":B3_8" function="internal">
        <lane id=":B3_8_0" index="0" speed="8.00" length="4.07" shape="301.60,652.80 301.05,656.65 300.96,656.80"/>
    </edge>
    <edge id=":B3_14" function="internal">
        <lane id=":B3_14_0" index="0" speed="8.00" length="10.13" shape="300.96,656.80 299.40,659.40 296.65,661.05 292.80,661.60"/>
    </edge>
    <edge id=":B3_9" function="internal">
        <lane id=":B3_9_0" index="0" speed="6.51" length="9.03" shape="292.80,658.40 295.25,658.05 297.00,657.00 298.05,655.25 298.40,652.80"/>
    </edge>
    <edge id=":B3_10" function="internal">
        <lane id=":B3_10_0" index="0" speed="13.89" length="14.40" shape="292.80,658.40 307.20,658.40"/>
    </edge>
    <edge id=":B3_11" function="internal">
        <lane id=":B3_11_0" index="0" speed="8.00" length="4.07" shape="292.80,658.40 296.65,658.95 296.80,659.04"/>
    </edge>
    <edge id=":B3_15" function="internal">
        <lane id=":B3_15_0" index="0" speed="8.00" length="10.13" shape="296.80,659.04 299.40,660.60 301.05,663.35 301.60,667.20"/>
    </edge>
    <edge id=":B4_0" function="internal">
        <lane id=":B4_0_0" index="0" speed="6.51" length="9.03" shape="298.40,847.20 298.05,844.75 297.00,843.00 295.25,841.95 292.80,841.60"/>
    </edge>
    <edge id=":B4_1" function="internal">
        <lane id=":B4_1_0" index="0" speed="13.89" length="14.40" shape="298.40,847.20 298.40,832.80"/>
    </edge>
    <edge id=":B4_2" function="internal">
        <lane id=":B4_2_0" index="0" speed="8.00" length="4.07" shape="298.40,847.20 298.95,843.35 299.04,843.20"/>
    </edge>
    <edge id=":B4_12" function="internal">
        <lane id=":B4_12_0" index="0" speed="8.00" length="10.13" shape="299.04,843.20 300.60,840.60 303.35,838.95 307.20,838.40"/>
    </edge>
    <edge id=":B4_3" function="internal">
        <lane id=":B4_3_0" index="0" speed="6.51" length="9.03" shape="307.20,841.60 304.75,841.95 303.00,843.00 301.95,844.75 301.60,847.20"/>
    </edge>
    <edge id=":B4_4" function="internal">
        <lane id=":B4_4_0" index="0" speed="13.89" length="14.40" shape="307.20,841.60 292.80,841.60"/>
    </edge>
    <edge id=":B4_5" function="internal">
        <lane id=":B4_5_0" index="0" speed="8.00" length="4.07" shape="307.20,841.60 303.35,841.05 303.20,840.96"/>
    </edge>
    <edge id=":B4_13" function="internal">
        <lane id=":B4_13_0" index="0" speed="8.00" length="10.13" shape="303.20,840.96 300.60,839.40 298.95,836.65 298.40,832.80"/>
    </edge>
    <edge id=":B4_6" function="internal">
        <lane id=":B4_6_0" index="0" speed="6.51" length="9.03" shape="301.60,832.80 301.95,835.25 303.00,837.00 304.75,838.05 307.20,838.40"/>
    </edge>
    <edge id=":B4_7" function="internal">
        <lane id=":B4_7_0" index="0" speed="13.89" length="14.40" shape="301.60,832.80 301.60,847.20"/>
    </edge>
    <edge id=":B4_8" function="internal">
        <lane id=":B4_8_0" index="0" speed="8.00" length="4.07" shape="301.60,832.80 301.05,836.65 300.96,836.80"/>
    </edge>
    <edge id=":B4_14" function="internal">
        <lane id=":B4_14_0" index="0" speed="8.00" length="10.13" shape="300.96,836.80 299.40,839.40 296.65,841.05 292.80,841.60"/>
    </edge>
    <edge id=":B4_9" function="internal">
        <lane id=":B4_9_0" index="0" speed="6.51" length="9.03" shape="292.80,838.40 295.25,838.05 297.00,837.00 298.05,835.25 298.40,832.80"/>
    </edge>
    <edge id=":B4_10" function="internal">
        <lane id=":B4_10_0" index="0" speed="13.89" length="14.40" shape="292.80,838.40 307.20,838.40"/>
    </edge>
    <edge id=":B4_11" function="internal">
        <lane id=":B4_11_0" index="0" speed="8.00" length="4.07" shape="292.80,838.40 296.65,838.95 296.80,839.04"/>
    </edge>
    <edge id=":B4_15" function="internal">
        <lane id=":B4_15_0" index="0" speed="8.00" length="10.13" shape="296.80,839.04 299.40,840.60 301.05,843.35 301.60,847.20"/>
    </edge>
    <edge id=":C0_0" function="internal">
        <lane id=":C0_0_0" index="0" speed="6.51" length="9.03" shape="478.40,127.20 478.05,124.75 477.00,123.00 475.25,121.95 472.80,121.60"/>
    </edge>
    <edge id=":C0_1" function="internal">
        <lane id=":C0_1_0" index="0" speed="13.89" length="14.40" shape="478.40,127.20 478.40,112.80"/>
    </edge>
    <edge id=":C0_2" function="internal">
        <lane id=":C0_2_0" index="0" speed="8.00" length="4.07" shape="478.40,127.20 478.95,123.35 479.04,123.20"/>
    </edge>
    <edge id=":C0_12" function="internal">
        <lane id=":C0_12_0" index="0" speed="8.00" length="10.13" shape="479.04,123.20 480.60,120.60 483.35,118.95 487.20,118.40"/>
    </edge>
    <edge id=":C0_3" function="internal">
        <lane id=":C0_3_0" index="0" speed="6.51" length="9.03" shape="487.20,121.60 484.75,121.95 483.00,123.00 481.95,124.75 481.60,127.20"/>
    </edge>
    <edge id=":C0_4" function="internal">
        <lane id=":C0_4_0" index="0" speed="13.89" length="14.40" shape="487.20,121.60 472.80,121.60"/>
    </edge>
    <edge id=":C0_5" function="internal">
        <lane id=":C0_5_0" index="0" speed="8.00" length="4.07" shape="487.20,121.60 483.35,121.05 483.20,120.96"/>
    </edge>
    <edge id=":C0_13" function="internal">
        <lane id=":C0_13_0" index="0" speed="8.00" length="10.13" shape="483.20,120.96 480.60,119.40 478.95,116.65 478.40,112.80"/>
    </edge>
    <edge id=":C0_6" function="internal">
        <lane id=":C0_6_0" index="0" speed="6.51" length="9.03" shape="481.60,112.80 481.95,115.25 483.00,117.00 484.75,118.05 487.20,118.40"/>
    </edge>
    <edge id=":C0_7" function="internal">
        <lane id=":C0_7_0" index="0" speed="13.89" length="14.40" shape="481.60,112.80 481.60,127.20"/>
    </edge>
    <edge id=":C0_8" function="internal">
        <lane id=":C0_8_0" index="0" speed="8.00" length="4.07" shape="481.60,112.80 481.05,116.65 480.96,116.80"/>
    </edge>
    <edge id=":C0_14" function="internal">
        <lane id=":C0_14_0" index="0" speed="8.00" length="10.13" shape="480.96,116.80 479.40,119.40 476.65,121.05 472.80,121.60"/>
    </edge>
    <edge id=":C0_9" function="internal">
        <lane id=":C0_9_0" index="0" speed="6.51" length="9.03" shape="472.80,118.40 475.25,118.05 477.00,117.00 478.05,115.25 478.40,112.80"/>
    </edge>
    <edge id=":C0_10" function="internal">
        <lane id=":C0_10_0" index="0" speed="13.89" length="14.40" shape="472.80,118.40 487.20,118.40"/>
    </edge>
    <edge id=":C0_11" function="internal">
        <lane id=":C0_11_0" index="0" speed="8.00" length="4.07" shape="472.80,118.40 476.65,118.95 476.80,119.04"/>
    </edge>
    <edge id=":C0_15" function="internal">
        <lane id=":C0_15_0" index="0" speed="8.00" length="10.13" shape="476.80,119.04 479.40,120.60 481.05,123.35 481.60,127.20"/>
    </edge>
    <edge id=":C1_0" function="internal">
        <lane id=":C1_0_0" index="0" speed="6.51" length="9.03" shape="478.40,307.20 478.05,304.75 477.00,303.00 475.25,301.95 472.80,301.60"/>
    </edge>
    <edge id=":C1_1" function="internal">
        <lane id=":C1_1_0" index="0" speed="13.89" length="14.40" shape="478.40,307.20 478.40,292.80"/>
    </edge>
    <edge id=":C1_2" function="internal">
        <lane id=":C1_2_0" index="0" speed="8.00" length="4.07" shape="478.40,307.20 478.95,303.35 479.04,303.20"/>
    </edge>
    <edge id=":C1_12" function="internal">
        <lane id=":C1_12_0" index="0" speed="8.00" length="10.13" shape="479.04,303.20 480.60,300.60 483.35,298.95 487.20,298.40"/>
    </edge>
    <edge id=":C1_3" function="internal">
        <lane id=":C1_3_0" index="0" speed="6.51" length="9.03" shape="487.20,301.60 484.75,301.95 483.00,303.00 481.95,304.75 481.60,307.20"/>
    </edge>
    <edge id=":C1_4" function="internal">
        <lane id=":C1_4_0" index="0" speed="13.89" length="14.40" shape="487.20,301.60 472.80,301.60"/>
    </edge>
    <edge id=":C1_5" function="internal">
        <lane id=":C1_5_0" index="0" speed="8.00" length="4.07" shape="487.20,301.60 483.35,301.05 483.20,300.96"/>
    </edge>
    <edge id=":C1_13" function="internal">
        <lane id=":C1_13_0" index="0" speed="8.00" length="10.13" shape="483.20,300.96 480.60,299.40 478.95,296.65 478.40,292.80"/>
    </edge>
    <edge id=":C1_6" function="internal">
        <lane id=":C1_6_0" index="0" speed="6.51" length="9.03" shape="481.60,292.80 481.95,295.25 483.00,297.00 484.75,298.05 487.20,298.40"/>
    </edge>
    <edge id=":C1_7" function="internal">
        <lane id=":C1_7_0" index="0" speed="13.89" length="14.40" shape="481.60,292.80 481.60,307.20"/>
    </edge>
    <edge id=":C1_8" function="internal">
        <lane id=":C1_8_0" index="0" speed="8.00" length="4.07" shape="481.60,292.80 481.05,296.65 480.96,296.80"/>
    </edge>
    <edge id=":C1_14" function="internal">
        <lane id=":C1_14_0" index="0" speed="8.00" length="10.13" shape="480.96,296.80 479.40,299.40 476.65,301.05 472.80,301.60"/>
    </edge>
    <edge id=":C1_9" function="internal">
        <lane id=":C1_9_0" index="0" speed="6.51" length="9.03" shape="472.80,298.40 475.25,298.05 477.00,297.00 478.05,295.25 478.40,292.80"/>
    </edge>
    <edge id=":C1_10" function="internal">
        <lane id=":C1_10_0" index="0" speed="13.89" length="14.40" shape="472.80,298.40 487.20,298.40"/>
    </edge>
    <edge id=":C1_11" function="internal">
        <lane id=":C1_11_0" index="0" speed="8.00" length="4.07" shape="472.80,298.40 476.65,298.95 476.80,299.04"/>
    </edge>
    <edge id=":C1_15" function="internal">
        <lane id=":C1_15_0" index="0" speed="8.00" length="10.13" shape="476.80,299.04 479.40,300.60 481.05,303.35 481.60,307.20"/>
    </edge>
    <edge id=":C2_0" function="internal">
        <lane id=":C2_0_0" index="0" speed="6.51" length="9.03" shape="478.40,487.20 478.05,484.75 477.00,483.00 475.25,481.95 472.80,481.60"/>
    </edge>
    <edge id=":C2_1" function="internal">
        <lane id=":C2_1_0" index="0" speed="13.89" length="14.40" shape="478.40,487.20 478.40,472.80"/>
    </edge>
    <edge id=":C2_2" function="internal">
        <lane id=":C2_2_0" index="0" speed="8.00" length="4.07" shape="478.40,487.20 478.95,483.35 479.04,483.20"/>
    </edge>
    <edge id=":C2_12" function="internal">
        <lane id=":C2_12_0" index="0" speed="8.00" length="10.13" shape="479.04,483.20 480.60,480.60 483.35,478.95 487.20,478.40"/>
    </edge>
    <edge id=":C2_3" function="internal">
        <lane id=":C2_3_0" index="0" speed="6.51" length="9.03" shape="487.20,481.60 484.75,481.95 483.00,483.00 481.95,484.75 481.60,487.20"/>
    </edge>
    <edge id=":C2_4" function="internal">
        <lane id=":C2_4_0" index="0" speed="13.89" length="14.40" shape="487.20,481.60 472.80,481.60"/>
    </edge>
    <edge id=":C2_5" function="internal">
        <lane id=":C2_5_0" index="0" speed="8.00" length="4.07" shape="487.20,481.60 483.35,481.05 483.20,480.96"/>
    </edge>
    <edge id=":C2_13" function="internal">
        <lane id=":C2_13_0" index="0" speed="8.00" length="10.13" shape="483.20,480.96 480.60,479.40 478.95,476.65 478.40,472.80"/>
    </edge>
    <edge id=":C2_6" function="internal">
        <lane id=":C2_6_0" index="0" speed="6.51" length="9.03" shape="481.60,472.80 481.95,475.25 483.00,477.00 484.75,478.05 487.20,478.40"/>
    </edge>
    <edge id=":C2_7" function="internal">
        <lane id=":C2_7_0" index="0" speed="13.89" length="14.40" shape="481.60,472.80 481.60,487.20"/>
    </edge>
    <edge id=":C2_8" function="internal">
        <lane id=":C2_8_0" index="0" speed="8.00" length="4.07" shape="481.60,472.80 481.05,476.65 480.96,476.80"/>
    </edge>
    <edge id=":C2_14" function="internal">
        <lane id=":C2_14_0" index="0" speed="8.00" length="10.13" shape="480.96,476.80 479.40,479.40 476.65,481.05 472.80,481.60"/>
    </edge>
    <edge id=":C2_9" function="internal">
        <lane id=":C2_9_0" index="0" speed="6.51" length="9.03" shape="472.80,478.40 475.25,478.05 477.00,477.00 478.05,475.25 478.40,472.80"/>
    </edge>
    <edge id=":C2_10" function="internal">
        <lane id=":C2_10_0" index="0" speed="13.89" length="14.40" shape="472.80,478.40 487.20,478.40"/>
    </edge>
    <edge id=":C2_11" function="internal">
        <lane id=":C2_11_0" index="0" speed="8.00" length="4.07" shape="472.80,478.40 476.65,478.95 476.80,479.04"/>
    </edge>
    <edge id=":C2_15" function="internal">
        <lane id=":C2_15_0" index="0" speed="8.00" length="10.13" shape="476.80,479.04 479.40,480.60 481.05,483.35 481.60,487.20"/>
    </edge>
    <edge id=":C3_0" function="internal">
        <lane id=":C3_0_0" index="0" speed="6.51" length="9.03" shape="478.40,667.20 478.05,664.75 477.00,663.00 475.25,661.95 472.80,661.60"/>
    </edge>
    <edge id=":C3_1" function="internal">
        <lane id=":C3_1_0" index="0" speed="13.89" length="14.40" shape="478.40,667.20 478.40,652.80"/>
    </edge>
    <edge id=":C3_2" function="internal">
        <lane id=":C3_2_0" index="0" speed="8.00" length="4.07" shape="478.40,667.20 478.95,663.35 479.04,663.20"/>
    </edge>
    <edge id=":C3_12" function="internal">
        <lane id=":C3_12_0" index="0" speed="8.00" length="10.13" shape="479.04,663.20 480.60,660.60 483.35,658.95 487.20,658.40"/>
    </edge>
    <edge id=":C3_3" function="internal">
        <lane id=":C3_3_0" index="0" speed="6.51" length="9.03" shape="487.20,661.60 484.75,661.95 483.00,663.00 481.95,664.75 481.60,667.20"/>
    </edge>
    <edge id=":C3_4" function="internal">
        <lane id=":C3_4_0" index="0" speed="13.89" length="14.40" shape="487.20,661.60 472.80,661.60"/>
    </edge>
    <edge id=":C3_5" function="internal">
        <lane id=":C3_5_0" index="0" speed="8.00" length="4.07" shape="487.20,661.60 483.35,661.05 483.20,660.96"/>
    </edge>
    <edge id=":C3_13" function="internal">
        <lane id=":C3_13_0" index="0" speed="8.00" length="10.13" shape="483.20,660.96 480.60,659.40 478.95,656.65 478.40,652.80"/>
    </edge>
    <edge id=":C3_6" function="internal">
        <lane id=":C3_6_0" index="0" speed="6.51" length="9.03" shape="481.60,652.80 481.95,655.25 483.00,657.00 484.75,658.05 487.20,658.40"/>
    </edge>
    <edge id=":C3_7" function="internal">
        <lane id=":C3_7_0" index="0" speed="13.89" length="14.40" shape="481.60,652.80 481.60,667.20"/>
    </edge>
    <edge id=":C3_8" function="internal">
        <lane id=":C3_8_0" index="0" speed="8.00" length="4.07" shape="481.60,652.80 481.05,656.65 480.96,656.80"/>
    </edge>
    <edge id=":C3_14" function="internal">
        <lane id=":C3_14_0" index="0" speed="8.00" length="10.13" shape="480.96,656.80 479.40,659.40 476.65,661.05 472.80,661.60"/>
    </edge>
    <edge id=":C3_9" function="internal">
        <lane id=":C3_9_0" index="0" speed="6.51" length="9.03" shape="472.80,658.40 475.25,658.05 477.00,657.00 478.05,655.25 478.40,652.80"/>
    </edge>
    <edge id=":C3_10" function="internal">
        <lane id=":C3_10_0" index="0" speed="13.89" length="14.40" shape="472.80,658.40 487.20,658.40"/>
    </edge>
    <edge id=":C3_11" function="internal">
        <lane id=":C3_11_0" index="0" speed="8.00" length="4.07" shape="472.80,658.40 476.65,658.95 476.80,659.04"/>
    </edge>
    <edge id=":C3_15" function="internal">
        <lane id=":C3_15_0" index="0" speed="8.00" length="10.13" shape="476.80,659.04 479.40,660.60 481.05,663.35 481.60,667.20"/>
    </edge>
    <edge id=":C4_0" function="internal">
        <lane id=":C4_0_0" index="0" speed="6.51" length="9.03" shape="478.40,847.20 478.05,844.75 477.00,843.00 475.25,841.95 472.80,841.60"/>
    </edge>
    <edge id=":C4_1" function="internal">
        <lane id=":C4_1_0" index="0" speed="13.89" length="14.40" shape="478.40,847.20 478.40,832.80"/>
    </edge>
    <edge id=":C4_2" function="internal">
        <lane id=":C4_2_0" index="0" speed="8.00" length="4.07" shape="478.40,847.20 478.95,843.35 479.04,843.20"/>
    </edge>
    <edge id=":C4_12" function="internal">
        <lane id=":C4_12_0" index="0" speed="8.00" length="10.13" shape="479.04,843.20 480.60,840.60 483.35,838.95 487.20,838.40"/>
    </edge>
    <edge id=":C4_3" function="internal">
        <lane id=":C4_3_0" index="0" speed="6.51" length="9.03" shape="487.20,841.60 484.75,841.95 483.00,843.00 481.95,844.75 481.60,847.20"/>
    </edge>
    <edge id=":C4_4" function="internal">
        <lane id=":C4_4_0" index="0" speed="13.89" length="14.40" shape="487.20,841.60 472.80,841.60"/>
    </edge>
    <edge id=":C4_5" function="internal">
        <lane id=":C4_5_0" index="0" speed="8.00" length="4.07" shape="487.20,841.60 483.35,841.05 483.20,840.96"/>
    </edge>
    <edge id=":C4_13" function="internal">
        <lane id=":C4_13_0" index="0" speed="8.00" length="10.13" shape="483.20,840.96 480.60,839.40 478.95,836.65 478.40,832.80"/>
    </edge>
    <edge id=":C4_6" function="internal">
        <lane id=":C4_6_0" index="0" speed="6.51" length="9.03" shape="481.60,832.80 481.95,835.25 483.00,837.00 484.75,838.05 487.20,838.40"/>
    </edge>
    <edge id=":C4_7" function="internal">
        <lane id=":C4_7_0" index="0" speed="13.89" length="14.40" shape="481.60,832.80 481.60,847.20"/>
    </edge>
    <edge id=":C4_8" function="internal">
        <lane id=":C4_8_0" index="0" speed="8.00" length="4.07" shape="481.60,832.80 481.05,836.65 480.96,836.80"/>
    </edge>
    <edge id=":C4_14" function="internal">
        <lane id=":C4_14_0" index="0" speed="8.00" length="10.13" shape="480.96,836.80 479.40,839.40 476.65,841.05 472.80,841.60"/>
    </edge>
    <edge id=":C4_9" function="internal">
        <lane id=":C4_9_0" index="0" speed="6.51" length="9.03" shape="472.80,838.40 475.25,838.05 477.00,837.00 478.05,835.25 478.40,832.80"/>
    </edge>
    <edge id=":C4_10" function="internal">
        <lane id=":C4_10_0" index="0" speed="13.89" length="14.40" shape="472.80,838.40 487.20,838.40"/>
    </edge>
    <edge id=":C4_11" function="internal">
        <lane id=":C4_11_0" index="0" speed="8.00" length="4.07" shape="472.80,838.40 476.65,838.95 476.80,839.04"/>
    </edge>
    <edge id=":C4_15" function="internal">
        <lane id=":C4_15_0" index="0" speed="8.00" length="10.13" shape="476.80,839.04 479.40,840.60 481.05,843.35 481.60,847.20"/>
    </edge>
    <edge id=":D0_0" function="internal">
        <lane id=":D0_0_0" index="0" speed="6.51" length="9.03" shape="658.40,127.20 658.05,124.75 657.00,123.00 655.25,121.95 652.80,121.60"/>
    </edge>
    <edge id=":D0_1" function="internal">
        <lane id=":D0_1_0" index="0" speed="13.89" length="14.40" shape="658.40,127.20 658.40,112.80"/>
    </edge>
    <edge id=":D0_2" function="internal">
        <lane id=":D0_2_0" index="0" speed="8.00" length="4.07" shape="658.40,127.20 658.95,123.35 659.04,123.20"/>
    </edge>
    <edge id=":D0_12" function="internal">
        <lane id=":D0_12_0" index="0" speed="8.00" length="10.13" shape="659.04,123.20 660.60,120.60 663.35,118.95 667.20,118.40"/>
    </edge>
    <edge id=":D0_3" function="internal">
        <lane id=":D0_3_0" index="0" speed="6.51" length="9.03" shape="667.20,121.60 664.75,121.95 663.00,123.00 661.95,124.75 661.60,127.20"/>
    </edge>
    <edge id=":D0_4" function="internal">
        <lane id=":D0_4_0" index="0" speed="13.89" length="14.40" shape="667.20,121.60 652.80,121.60"/>
    </edge>
    <edge id=":D0_5" function="internal">
        <lane id=":D0_5_0" index="0" speed="8.00" length="4.07" shape="667.20,121.60 663.35,121.05 663.20,120.96"/>
    </edge>
    <edge id=":D0_13" function="internal">
        <lane id=":D0_13_0" index="0" speed="8.00" length="10.13" shape="663.20,120.96 660.60,119.40 658.95,116.65 658.40,112.80"/>
    </edge>
    <edge id=":D0_6" function="internal">
        <lane id=":D0_6_0" index="0" speed="6.51" length="9.03" shape="661.60,112.80 661.95,115.25 663.00,117.00 664.75,118.05 667.20,118.40"/>
    </edge>
    <edge id=":D0_7" function="internal">
        <lane id=":D0_7_0" index="0" speed="13.89" length="14.40" shape="661.60,112.80 661.60,127.20"/>
    </edge>
    <edge id=":D0_8" function="internal">
        <lane id=":D0_8_0" index="0" speed="8.00" length="4.07" shape="661.60,112.80 661.05,116.65 660.96,116.80"/>
    </edge>
    <edge id=":D0_14" function="internal">
        <lane id=":D0_14_0" index="0" speed="8.00" length="10.13" shape="660.96,116.80 659.40,119.40 656.65,121.05 652.80,121.60"/>
    </edge>
    <edge id=":D0_9" function="internal">
        <lane id=":D0_9_0" index="0" speed="6.51" length="9.03" shape="652.80,118.40 655.25,118.05 657.00,117.00 658.05,115.25 658.40,112.80"/>
    </edge>
    <edge id=":D0_10" function="internal">
        <lane id=":D0_10_0" index="0" speed="13.89" length="14.40" shape="652.80,118.40 667.20,118.40"/>
    </edge>
    <edge id=":D0_11" function="internal">
        <lane id=":D0_11_0" index="0" speed="8.00" length="4.07" shape="652.80,118.40 656.65,118.95 656.80,119.04"/>
    </edge>
    <edge id=":D0_15" function="internal">
        <lane id=":D0_15_0" index="0" speed="8.00" length="10.13" shape="656.80,119.04 659.40,120.60 661.05,123.35 661.60,127.20"/>
    </edge>
    <edge id=":D1_0" function="internal">
        <lane id=":D1_0_0" index="0" speed="6.51" length="9.03" shape="658.40,307.20 658.05,304.75 657.00,303.00 655.25,301.95 652.80,301.60"/>
    </edge>
    <edge id=":D1_1" function="internal">
        <lane id=":D1_1_0" index="0" speed="13.89" length="14.40" shape="658.40,307.20 658.40,292.80"/>
    </edge>
    <edge id=":D1_2" function="internal">
        <lane id=":D1_2_0" index="0" speed="8.00" length="4.07" shape="658.40,307.20 658.95,303.35 659.04,303.20"/>
    </edge>
    <edge id=":D1_12" function="internal">
        <lane id=":D1_12_0" index="0" speed="8.00" length="10.13" shape="659.04,303.20 660.60,300.60 663.35,298.95 667.20,298.40"/>
    </edge>
    <edge id=":D1_3" function="internal">
        <lane id=":D1_3_0" index="0" speed="6.51" length="9.03" shape="667.20,301.60 664.75,301.95 663.00,303.00 661.95,304.75 661.60,307.20"/>
    </edge>
    <edge id=":D1_4" function="internal">
        <lane id=":D1_4_0" index="0" speed="13.89" length="14.40" shape="667.20,301.60 652.80,301.60"/>
    </edge>
    <edge id=":D1_5" function="internal">
        <lane id=":D1_5_0" index="0" speed="8.00" length="4.07" shape="667.20,301.60 663.35,301.05 663.20,300.96"/>
    </edge>
    <edge id=":D1_13" function="internal">
        <lane id=":D1_13_0" index="0" speed="8.00" length="10.13" shape="663.20,300.96 660.60,299.40 658.95,296.65 658.40,292.80"/>
    </edge>
    <edge id=":D1_6" function="internal">
        <lane id=":D1_6_0" index="0" speed="6.51" length="9.03" shape="661.60,292.80 661.95,295.25 663.00,297.00 664.75,298.05 667.20,298.40"/>
    </edge>
    <edge id=":D1_7" function="internal">
        <lane id=":D1_7_0" index="0" speed="13.89" length="14.40" shape="661.60,292.80 661.60,307.20"/>
    </edge>
    <edge id=":D1_8" function="internal">
        <lane id=":D1_8_0" index="0" speed="8.00" length="4.07" shape="661.60,292.80 661.05,296.65 660.96,296.80"/>
    </edge>
    <edge id=":D1_14" function="internal">
        <lane id=":D1_14_0" index="0" speed="8.00" length="10.13" shape="660.96,296.80 659.40,299.40 656.65,301.05 652.80,301.60"/>
    </edge>
    <edge id=":D1_9" function="internal">
        <lane id=":D1_9_0" index="0" speed="6.51" length="9.03" shape="652.80,298.40 655.25,298.05 657.00,297.00 658.05,295.25 658.40,292.80"/>
    </edge>
    <edge id=":D1_10" function="internal">
        <lane id=":D1_10_0" index="0" speed="13.89" length="14.40" shape="652.80,298.40 667.20,298.40"/>
    </edge>
    <edge id=":D1_11" function="internal">
        <lane id=":D1_11_0" index="0" speed="8.00" length="4.07" shape="652.80,298.40 656.65,298.95 656.80,299.04"/>
    </edge>
    <edge id=":D1_15" function="internal">
        <lane id=":D1_15_0" index="0" speed="8.00" length="10.13" shape="656.80,299.04 659.40,300.60 661.05,303.35 661.60,307.20"/>
    </edge>
    <edge id=":D2_0" function="internal">
        <lane id=":D2_0_0" index="0" speed="6.51" length="9.03" shape="658.40,487.20 658.05,484.75 657.00,483.00 655.25,481.95 652.80,481.60"/>
    </edge>
    <edge id=":D2_1" function="internal">
        <lane id=":D2_1_0" index="0" speed="13.89" length="14.40" shape="658.40,487.20 658.40,472.80"/>
    </edge>
    <edge id=":D2_2" function="internal">
        <lane id=":D2_2_0" index="0" speed="8.00" length="4.07" shape="658.40,487.20 658.95,483.35 659.04,483.20"/>
    </edge>
    <edge id=":D2_12" function="internal">
        <lane id=":D2_12_0" index="0" speed="8.00" length="10.13" shape="659.04,483.20 660.60,480.60 663.35,478.95 667.20,478.40"/>
    </edge>
    <edge id=":D2_3" function="internal">
        <lane id=":D2_3_0" index="0" speed="6.51" length="9.03" shape="667.20,481.60 664.75,481.95 663.00,483.00 661.95,484.75 661.60,487.20"/>
    </edge>
    <edge id=":D2_4" function="internal">
        <lane id=":D2_4_0" index="0" speed="13.89" length="14.40" shape="667.20,481.60 652.80,481.60"/>
    </edge>
    <edge id=":D2_5" function="internal">
        <lane id=":D2_5_0" index="0" speed="8.00" length="4.07" shape="667.20,481.60 663.35,481.05 663.20,480.96"/>
    </edge>
    <edge id=":D2_13" function="internal">
        <lane id=":D2_13_0" index="0" speed="8.00" length="10.13" shape="663.20,480.96 660.60,479.40 658.95,476.65 658.40,472.80"/>
    </edge>
    <edge id=":D2_6" function="internal">
        <lane id=":D2_6_0" index="0" speed="6.51" length="9.03" shape="661.60,472.80 661.95,475.25 663.00,477.00 664.75,478.05 667.20,478.40"/>
    </edge>
    <edge id=":D2_7" function="internal">
        <lane id=":D2_7_0" index="0" speed="13.89" length="14.40" shape="661.60,472.80 661.60,487.20"/>
    </edge>
    <edge id=":D2_8" function="internal">
        <lane id=":D2_8_0" index="0" speed="8.00" length="4.07" shape="661.60,472.80 661.05,476.65 660.96,476.80"/>
    </edge>
    <edge id=":D2_14" function="internal">
        <lane id=":D2_14_0" index="0" speed="8.00" length="10.13" shape="660.96,476.80 659.40,479.40 656.65,481.05 652.80,481.60"/>
    </edge>
    <edge id=":D2_9" function="internal">
        <lane id=":D2_9_0" index="0" speed="6.51" length="9.03" shape="652.80,478.40 655.25,478.05 657.00,477.00 658.05,475.25 658.40,472.80"/>
    </edge>
    <edge id=":D2_10" function="internal">
        <lane id=":D2_10_0" index="0" speed="13.89" length="14.40" shape="652.80,478.40 667.20,478.40"/>
    </edge>
    <edge id=":D2_11" function="internal">
        <lane id=":D2_11_0" index="0" speed="8.00" length="4.07" shape="652.80,478.40 656.65,478.95 656.80,479.04"/>
    </edge>
    <edge id=":D2_15" function="internal">
        <lane id=":D2_15_0" index="0" speed="8.00" length="10.13" shape="656.80,479.04 659.40,480.60 661.05,483.35 661.60,487.20"/>
    </edge>
    <edge id=":D3_0" function="internal">
        <lane id=":D3_0_0" index="0" speed="6.51" length="9.03" shape="658.40,667.20 658.05,664.75 657.00,663.00 655.25,661.95 652.80,661.60"/>
    </edge>
    <edge id=":D3_1" function="internal">
        <lane id=":D3_1_0" index="0" speed="13.89" length="14.40" shape="658.40,667.20 658.40,652.80"/>
    </edge>
    <edge id=":D3_2" function="internal">
        <lane id=":D3_2_0" index="0" speed="8.00" length="4.07" shape="658.40,667.20 658.95,663.35 659.04,663.20"/>
    </edge>
    <edge id=":D3_12" function="internal">
        <lane id=":D3_12_0" index="0" speed="8.00" length="10.13" shape="659.04,663.20 660.60,660.60 663.35,658.95 667.20,658.40"/>
    </edge>
    <edge id=":D3_3" function="internal">
        <lane id=":D3_3_0" index="0" speed="6.51" length="9.03" shape="667.20,661.60 664.75,661.95 663.00,663.00 661.95,664.75 661.60,667.20"/>
    </edge>
    <edge id=":D3_4" function="internal">
        <lane id=":D3_4_0" index="0" speed="13.89" length="14.40" shape="667.20,661.60 652.80,661.60"/>
    </edge>
    <edge id=":D3_5" function="internal">
        <lane id=":D3_5_0" index="0" speed="8.00" length="4.07" shape="667.20,661.60 663.35,661.05 663.20,660.96"/>
    </edge>
    <edge id=":D3_13" function="internal">
        <lane id=":D3_13_0" index="0" speed="8.00" length="10.13" shape="663.20,660.96 660.60,659.40 658.95,656.65 658.40,652.80"/>
    </edge>
    <edge id=":D3_6" function="internal">
        <lane id=":D3_6_0" index="0" speed="6.51" length="9.03" shape="661.60,652.80 661.95,655.25 663.00,657.00 664.75,658.05 667.20,658.40"/>
    </edge>
    <edge id=":D3_7" function="internal">
        <lane id=":D3_7_0" index="0" speed="13.89" length="14.40" shape="661.60,652.80 661.60,667.20"/>
    </edge>
    <edge id=":D3_8" function="internal">
        <lane id=":D3_8_0" index="0" speed="8.00" length="4.07" shape="661.60,652.80 661.05,656.65 660.96,656.80"/>
    </edge>
    <edge id=":D3_14" function="internal">
        <lane id=":D3_14_0" index="0" speed="8.00" length="10.13" shape="660.96,656.80 659.40,659.40 656.65,661.05 652.80,661.60"/>
    </edge>
    <edge id=":D3_9" function="internal">
        <lane id=":D3_9_0" index="0" speed="6.51" length="9.03" shape="652.80,658.40 655.25,658.05 657.00,657.00 658.05,655.25 658.40,652.80"/>
    </edge>
    <edge id=":D3_10" function="internal">
        <lane id=":D3_10_0" index="0" speed="13.89" length="14.40" shape="652.80,658.40 667.20,658.40"/>
    </edge>
    <edge id=":D3_11" function="internal">
        <lane id=":D3_11_0" index="0" speed="8.00" length="4.07" shape="652.80,658.40 656.65,658.95 656.80,659.04"/>
    </edge>
    <edge id=":D3_15" function="internal">
        <lane id=":D3_15_0" index="0" speed="8.00" length="10.13" shape="656.80,659.04 659.40,660.60 661.05,663.35 661.60,667.20"/>
    </edge>
    <edge id=":D4_0" function="internal">
        <lane id=":D4_0_0" index="0" speed="6.51" length="9.03" shape="658.40,847.20 658.05,844.75 657.00,843.00 655.25,841.95 652.80,841.60"/>
    </edge>
    <edge id=":D4_1" function="internal">
        <lane id=":D4_1_0" index="0" speed="13.89" length="14.40" shape="658.40,847.20 658.40,832.80"/>
    </edge>
    <edge id=":D4_2" function="internal">
        <lane id=":D4_2_0" index="0" speed="8.00" length="4.07" shape="658.40,847.20 658.95,843.35 659.04,843.20"/>
    </edge>
    <edge id=":D4_12" function="internal">
        <lane id=":D4_12_0" index="0" speed="8.00" length="10.13" shape="659.04,843.20 660.60,840.60 663.35,838.95 667.20,838.40"/>
    </edge>
    <edge id=":D4_3" function="internal">
        <lane id=":D4_3_0" index="0" speed="6.51" length="9.03" shape="667.20,841.60 664.75,841.95 663.00,843.00 661.95,844.75 661.60,847.20"/>
    </edge>
    <edge id=":D4_4" function="internal">
        <lane id=":D4_4_0" index="0" speed="13.89" length="14.40" shape="667.20,841.60 652.80,841.60"/>
    </edge>
    <edge id=":D4_5" function="internal">
        <lane id=":D4_5_0" index="0" speed="8.00" length="4.07" shape="667.20,841.60 663.35,841.05 663.20,840.96"/>
    </edge>
    <edge id=":D4_13" function="internal">
        <lane id=":D4_13_0" index="0" speed="8.00" length="10.13" shape="663.20,840.96 660.60,839.40 658.95,836.65 658.40,832.80"/>
    </edge>
    <edge id=":D4_6" function="internal">
        <lane id=":D4_6_0" index="0" speed="6.51" length="9.03" shape="661.60,832.80 661.95,835.25 663.00,837.00 664.75,838.05 667.20,838.40"/>
    </edge>
    <edge id=":D4_7" function="internal">
        <lane id=":D4_7_0" index="0" speed="13.89" length="14.40" shape="661.60,832.80 661.60,847.20"/>
    </edge>
    <edge id=":D4_8" function="internal">
        <lane id=":D4_8_0" index="0" speed="8.00" length="4.07" shape="661.60,832.80 661.05,836.65 660.96,836.80"/>
    </edge>
    <edge id=":D4_14" function="internal">
        <lane id=":D4_14_0" index="0" speed="8.00" length="10.13" shape="660.96,836.80 659.40,839.40 656.65,841.05 652.80,841.60"/>
    </edge>
    <edge id=":D4_9" function="internal">
        <lane id=":D4_9_0" index="0" speed="6.51" length="9.03" shape="652.80,838.40 655.25,838.05 657.00,837.00 658.05,835.25 658.40,832.80"/>
    </edge>
    <edge id=":D4_10" function="internal">
        <lane id=":D4_10_0" index="0" speed="13.89" length="14.40" shape="652.80,838.40 667.20,838.40"/>
    </edge>
    <edge id=":D4_11" function="internal">
        <lane id=":D4_11_0" index="0" speed="8.00" length="4.07" shape="652.80,838.40 656.65,838.95 656.80,839.04"/>
    </edge>
    <edge id=":D4_15" function="internal">
        <lane id=":D4_15_0" index="0" speed="8.00" length="10.13" shape="656.80,839.04 659.40,840.60 661.05,843.35 661.60,847.20"/>
    </edge>
    <edge id=":E0_0" function="internal">
        <lane id=":E0_0_0" index="0" speed="6.51" length="9.03" shape="838.40,127.20 838.05,124.75 837.00,123.00 835.25,121.95 832.80,121.60"/>
    </edge>
    <edge id=":E0_1" function="internal">
        <lane id=":E0_1_0" index="0" speed="13.89" length="14.40" shape="838.40,127.20 838.40,112.80"/>
    </edge>
    <edge id=":E0_2" function="internal">
        <lane id=":E0_2_0" index="0" speed="8.00" length="4.07" shape="838.40,127.20 838.95,123.35 839.04,123.20"/>
    </edge>
    <edge id=":E0_12" function="internal">
        <lane id=":E0_12_0" index="0" speed="8.00" length="10.13" shape="839.04,123.20 840.60,120.60 843.35,118.95 847.20,118.40"/>
    </edge>
    <edge id=":E0_3" function="internal">
        <lane id=":E0_3_0" index="0" speed="6.51" length="9.03" shape="847.20,121.60 844.75,121.95 843.00,123.00 841.95,124.75 841.60,127.20"/>
    </edge>
    <edge id=":E0_4" function="internal">
        <lane id=":E0_4_0" index="0" speed="13.89" length="14.40" shape="847.20,121.60 832.80,121.60"/>
    </edge>
    <edge id=":E0_5" function="internal">
        <lane id=":E0_5_0" index="0" speed="8.00" length="4.07" shape="847.20,121.60 843.35,121.05 843.20,120.96"/>
    </edge>
    <edge id=":E0_13" function="internal">
        <lane id=":E0_13_0" index="0" speed="8.00" length="10.13" shape="843.20,120.96 840.60,119.40 838.95,116.65 838.40,112.80"/>
    </edge>
    <edge id=":E0_6" function="internal">
        <lane id=":E0_6_0" index="0" speed="6.51" length="9.03" shape="841.60,112.80 841.95,115.25 843.00,117.00 844.75,118.05 847.20,118.40"/>
    </edge>
    <edge id=":E0_7" function="internal">
        <lane id=":E0_7_0" index="0" speed="13.89" length="14.40" shape="841.60,112.80 841.60,127.20"/>
    </edge>
    <edge id=":E0_8" function="internal">
        <lane id=":E0_8_0" index="0" speed="8.00" length="4.07" shape="841.60,112.80 841.05,116.65 840.96,116.80"/>
    </edge>
    <edge id=":E0_14" function="internal">
        <lane id=":E0_14_0" index="0" speed="8.00" length="10.13" shape="840.96,116.80 839.40,119.40 836.65,121.05 832.80,121.60"/>
    </edge>
    <edge id=":E0_9" function="internal">
        <lane id=":E0_9_0" index="0" speed="6.51" length="9.03" shape="832.80,118.40 835.25,118.05 837.00,117.00 838.05,115.25 838.40,112.80"/>
    </edge>
    <edge id=":E0_10" function="internal">
        <lane id=":E0_10_0" index="0" speed="13.89" length="14.40" shape="832.80,118.40 847.20,118.40"/>
    </edge>
    <edge id=":E0_11" function="internal">
        <lane id=":E0_11_0" index="0" speed="8.00" length="4.07" shape="832.80,118.40 836.65,118.95 836.80,119.04"/>
    </edge>
    <edge id=":E0_15" function="internal">
        <lane id=":E0_15_0" index="0" speed="8.00" length="10.13" shape="836.80,119.04 839.40,120.60 841.05,123.35 841.60,127.20"/>
    </edge>
    <edge id=":E1_0" function="internal">
        <lane id=":E1_0_0" index="0" speed="6.51" length="9.03" shape="838.40,307.20 838.05,304.75 837.00,303.00 835.25,301.95 832.80,301.60"/>
    </edge>
    <edge id=":E1_1" function="internal">
        <lane id=":E1_1_0" index="0" speed="13.89" length="14.40" shape="838.40,307.20 838.40,292.80"/>
    </edge>
    <edge id=":E1_2" function="internal">
        <lane id=":E1_2_0" index="0" speed="8.00" length="4.07" shape="838.40,307.20 838.95,303.35 839.04,303.20"/>
    </edge>
    <edge id=":E1_12" function="internal">
        <lane id=":E1_12_0" index="0" speed="8.00" length="10.13" shape="839.04,303.20 840.60,300.60 843.35,298.95 847.20,298.40"/>
    </edge>
    <edge id=":E1_3" function="internal">
        <lane id=":E1_3_0" index="0" speed="6.51" length="9.03" shape="847.20,301.60 844.75,301.95 843.00,303.00 841.95,304.75 841.60,307.20"/>
    </edge>
    <edge id=":E1_4" function="internal">
        <lane id=":E1_4_0" index="0" speed="13.89" length="14.40" shape="847.20,301.60 832.80,301.60"/>
    </edge>
    <edge id=":E1_5" function="internal">
        <lane id=":E1_5_0" index="0" speed="8.00" length="4.07" shape="847.20,301.60 843.35,301.05 843.20,300.96"/>
    </edge>
    <edge id=":E1_13" function="internal">
        <lane id=":E1_13_0" index="0" speed="8.00" length="10.13" shape="843.20,300.96 840.60,299.40 838.95,296.65 838.40,292.80"/>
    </edge>
    <edge id=":E1_6" function="internal">
        <lane id=":E1_6_0" index="0" speed="6.51" length="9.03" shape="841.60,292.80 841.95,295.25 843.00,297.00 844.75,298.05 847.20,298.40"/>
    </edge>
    <edge id=":E1_7" function="internal">
        <lane id=":E1_7_0" index="0" speed="13.89" length="14.40" shape="841.60,292.80 841.60,307.20"/>
    </edge>
    <edge id=":E1_8" function="internal">
        <lane id=":E1_8_0" index="0" speed="8.00" length="4.07" shape="841.60,292.80 841.05,296.65 840.96,296.80"/>
    </edge>
    <edge id=":E1_14" function="internal">
        <lane id=":E1_14_0" index="0" speed="8.00" length="10.13" shape="840.96,296.80 839.40,299.40 836.65,301.05 832.80,301.60"/>
    </edge>
    <edge id=":E1_9" function="internal">
        <lane id=":E1_9_0" index="0" speed="6.51" length="9.03" shape="832.80,298.40 835.25,298.05 837.00,297.00 838.05,295.25 838.40,292.80"/>
    </edge>
    <edge id=":E1_10" function="internal">
        <lane id=":E1_10_0" index="0" speed="13.89" length="14.40" shape="832.80,298.40 847.20,298.40"/>
    </edge>
    <edge id=":E1_11" function="internal">
        <lane id=":E1_11_0" index="0" speed="8.00" length="4.07" shape="832.80,298.40 836.65,298.95 836.80,299.04"/>
    </edge>
    <edge id=":E1_15" function="internal">
        <lane id=":E1_15_0" index="0" speed="8.00" length="10.13" shape="836.80,299.04 839.40,300.60 841.05,303.35 841.60,307.20"/>
    </edge>
    <edge id=":E2_0" function="internal">
        <lane id=":E2_0_0" index="0" speed="6.51" length="9.03" shape="838.40,487.20 838.05,484.75 837.00,483.00 835.25,481.95 832.80,481.60"/>
    </edge>
    <edge id=":E2_1" function="internal">
        <lane id=":E2_1_0" index="0" speed="13.89" length="14.40" shape="838.40,487.20 838.40,472.80"/>
    </edge>
    <edge id=":E2_2" function="internal">
        <lane id=":E2_2_0" index="0" speed="8.00" length="4.07" shape="838.40,487.20 838.95,483.35 839.04,483.20"/>
    </edge>
    <edge id=":E2_12" function="internal">
        <lane id=":E2_12_0" index="0" speed="8.00" length="10.13" shape="839.04,483.20 840.60,480.60 843.35,478.95 847.20,478.40"/>
    </edge>
    <edge id=":E2_3" function="internal">
        <lane id=":E2_3_0" index="0" speed="6.51" length="9.03" shape="847.20,481.60 844.75,481.95 843.00,483.00 841.95,484.75 841.60,487.20"/>
    </edge>
    <edge id=":E2_4" function="internal">
        <lane id=":E2_4_0" index="0" speed="13.89" length="14.40" shape="847.20,481.60 832.80,481.60"/>
    </edge>
    <edge id=":E2_5" function="internal">
        <lane id=":E2_5_0" index="0" speed="8.00" length="4.07" shape="847.20,481.60 843.35,481.05 843.20,480.96"/>
    </edge>
    <edge id=":E2_13" function="internal">
        <lane id=":E2_13_0" index="0" speed="8.00" length="10.13" shape="843.20,480.96 840.60,479.40 838.95,476.65 838.40,472.80"/>
    </edge>
    <edge id=":E2_6" function="internal">
        <lane id=":E2_6_0" index="0" speed="6.51" length="9.03" shape="841.60,472.80 841.95,475.25 843.00,477.00 844.75,478.05 847.20,478.40"/>
    </edge>
    <edge id=":E2_7" function="internal">
        <lane id=":E2_7_0" index="0" speed="13.89" length="14.40" shape="841.60,472.80 841.60,487.20"/>
    </edge>
    <edge id=":E2_8" function="internal">
        <lane id=":E2_8_0" index="0" speed="8.00" length="4.07" shape="841.60,472.80 841.05,476.65 840.96,476.80"/>
    </edge>
    <edge id=":E2_14" function="internal">
        <lane id=":E2_14_0" index="0" speed="8.00" length="10.13" shape="840.96,476.80 839.40,479.40 836.65,481.05 832.80,481.60"/>
    </edge>
    <edge id=":E2_9" function="internal">
        <lane id=":E2_9_0" index="0" speed="6.51" length="9.03" shape="832.80,478.40 835.25,478.05 837.00,477.00 838.05,475.25 838.40,472.80"/>
    </edge>
    <edge id=":E2_10" function="internal">
        <lane id=":E2_10_0" index="0" speed="13.89" length="14.40" shape="832.80,478.40 847.20,478.40"/>
    </edge>
    <edge id=":E2_11" function="internal">
        <lane id=":E2_11_0" index="0" speed="8.00" length="4.07" shape="832.80,478.40 836.65,478.95 836.80,479.04"/>
    </edge>
    <edge id=":E2_15" function="internal">
        <lane id=":E2_15_0" index="0" speed="8.00" length="10.13" shape="836.80,479.04 839.40,480.60 841.05,483.35 841.60,487.20"/>
    </edge>
    <edge id=":E3_0" function="internal">
        <lane id=":E3_0_0" index="0" speed="6.51" length="9.03" shape="838.40,667.20 838.05,664.75 837.00,663.00 835.25,661.95 832.80,661.60"/>
    </edge>
    <edge id=":E3_1" function="internal">
        <lane id=":E3_1_0" index="0" speed="13.89" length="14.40" shape="838.40,667.20 838.40,652.80"/>
    </edge>
    <edge id=":E3_2" function="internal">
        <lane id=":E3_2_0" index="0" speed="8.00" length="4.07" shape="838.40,667.20 838.95,663.35 839.04,663.20"/>
    </edge>
    <edge id=":E3_12" function="internal">
        <lane id=":E3_12_0" index="0" speed="8.00" length="10.13" shape="839.04,663.20 840.60,660.60 843.35,658.95 847.20,658.40"/>
    </edge>
    <edge id=":E3_3" function="internal">
        <lane id=":E3_3_0" index="0" speed="6.51" length="9.03" shape="847.20,661.60 844.75,661.95 843.00,663.00 841.95,664.75 841.60,667.20"/>
    </edge>
    <edge id=":E3_4" function="internal">
        <lane id=":E3_4_0" index="0" speed="13.89" length="14.40" shape="847.20,661.60 832.80,661.60"/>
    </edge>
    <edge id=":E3_5" function="internal">
        <lane id=":E3_5_0" index="0" speed="8.00" length="4.07" shape="847.20,661.60 843.35,661.05 843.20,660.96"/>
    </edge>
    <edge id=":E3_13" function="internal">
        <lane id=":E3_13_0" index="0" speed="8.00" length="10.13" shape="843.20,660.96 840.60,659.40 838.95,656.65 838.40,652.80"/>
    </edge>
    <edge id=":E3_6" function="internal">
        <lane id=":E3_6_0" index="0" speed="6.51" length="9.03" shape="841.60,652.80 841.95,655.25 843.00,657.00 844.75,658.05 847.20,658.40"/>
    </edge>
    <edge id=":E3_7" function="internal">
        <lane id=":E3_7_0" index="0" speed="13.89" length="14.40" shape="841.60,652.80 841.60,667.20"/>
    </edge>
    <edge id=":E3_8" function="internal">
        <lane id=":E3_8_0" index="0" speed="8.00" length="4.07" shape="841.60,652.80 841.05,656.65 840.96,656.80"/>
    </edge>
    <edge id=":E3_14" function="internal">
        <lane id=":E3_14_0" index="0" speed="8.00" length="10.13" shape="840.96,656.80 839.40,659.40 836.65,661.05 832.80,661.60"/>
    </edge>
    <edge id=":E3_9" function="internal">
        <lane id=":E3_9_0" index="0" speed="6.51" length="9.03" shape="832.80,658.40 835.25,658.05 837.00,657.00 838.05,655.25 838.40,652.80"/>
    </edge>
    <edge id=":E3_10" function="internal">
        <lane id=":E3_10_0" index="0" speed="13.89" length="14.40" shape="832.80,658.40 847.20,658.40"/>
    </edge>
    <edge id=":E3_11" function="internal">
        <lane id=":E3_11_0" index="0" speed="8.00" length="4.07" shape="832.80,658.40 836.65,658.95 836.80,659.04"/>
    </edge>
    <edge id=":E3_15" function="internal">
        <lane id=":E3_15_0" index="0" speed="8.00" length="10.13" shape="836.80,659.04 839.40,660.60 841.05,663.35 841.60,667.20"/>
    </edge>
    <edge id=":E4_0" function="internal">
        <lane id=":E4_0_0" index="0" speed="6.51" length="9.03" shape="838.40,847.20 838.05,844.75 837.00,843.00 835.25,841.95 832.80,841.60"/>
    </edge>
    <edge id=":E4_1" function="internal">
        <lane id=":E4_1_0" index="0" speed="13.89" length="14.40" shape="838.40,847.20 838.40,832.80"/>
    </edge>
    <edge id=":E4_2" function="internal">
        <lane id=":E4_2_0" index="0" speed="8.00" length="4.07" shape="838.40,847.20 838.95,843.35 839.04,843.20"/>
    </edge>
    <edge id=":E4_12" function="internal">
        <lane id=":E4_12_0" index="0" speed="8.00" length="10.13" shape="839.04,843.20 840.60,840.60 843.35,838.95 847.20,838.40"/>
    </edge>
    <edge id=":E4_3" function="internal">
        <lane id=":E4_3_0" index="0" speed="6.51" length="9.03" shape="847.20,841.60 844.75,841.95 843.00,843.00 841.95,844.75 841.60,847.20"/>
    </edge>
    <edge id=":E4_4" function="internal">
        <lane id=":E4_4_0" index="0" speed="13.89" length="14.40" shape="847.20,841.60 832.80,841.60"/>
    </edge>
    <edge id=":E4_5" function="internal">
        <lane id=":E4_5_0" index="0" speed="8.00" length="4.07" shape="847.20,841.60 843.35,841.05 843.20,840.96"/>
    </edge>
    <edge id=":E4_13" function="internal">
        <lane id=":E4_13_0" index="0" speed="8.00" length="10.13" shape="843.20,840.96 840.60,839.40 838.95,836.65 838.40,832.80"/>
    </edge>
    <edge id=":E4_6" function="internal">
        <lane id=":E4_6_0" index="0" speed="6.51" length="9.03" shape="841.60,832.80 841.95,835.25 843.00,837.00 844.75,838.05 847.20,838.40"/>
    </edge>
    <edge id=":E4_7" function="internal">
        <lane id=":E4_7_0" index="0" speed="13.89" length="14.40" shape="841.60,832.80 841.60,847.20"/>
    </edge>
    <edge id=":E4_8" function="internal">
        <lane id=":E4_8_0" index="0" speed="8.00" length="4.07" shape="841.60,832.80 841.05,836.65 840.96,836.80"/>
    </edge>
    <edge id=":E4_14" function="internal">
        <lane id=":E4_14_0" index="0" speed="8.00" length="10.13" shape="840.96,836.80 839.40,839.40 836.65,841.05 832.80,841.60"/>
    </edge>
    <edge id=":E4_9" function="internal">
        <lane id=":E4_9_0" index="0" speed="6.51" length="9.03" shape="832.80,838.40 835.25,838.05 837.00,837.00 838.05,835.25 838.40,832.80"/>
    </edge>
    <edge id=":E4_10" function="internal">
        <lane id=":E4_10_0" index="0" speed="13.89" length="14.40" shape="832.80,838.40 847.20,838.40"/>
    </edge>
    <edge id=":E4_11" function="internal">
        <lane id=":E4_11_0" index="0" speed="8.00" length="4.07" shape="832.80,838.40 836.65,838.95 836.80,839.04"/>
    </edge>
    <edge id=":E4_15" function="internal">
        <lane id=":E4_15_0" index="0" speed="8.00" length="10.13" shape="836.80,839.04 839.40,840.60 841.05,843.35 841.60,847.20"/>
    </edge>

    <edge id="A0A1" from="A0" to="A1" priority="-1">
        <lane id="A0A1_0" index="0" speed="13.89" length="165.60" shape="121.60,127.20 121.60,292.80"/>
    </edge>
    <edge id="A0B0" from="A0" to="B0" priority="-1">
        <lane id="A0B0_0" index="0" speed="13.89" length="165.60" shape="127.20,118.40 292.80,118.40"/>
    </edge>
    <edge id="A0bottom0" from="A0" to="bottom0" priority="-1">
        <lane id="A0bottom0_0" index="0" speed="13.89" length="112.80" shape="118.40,112.80 118.40,0.00"/>
    </edge>
    <edge id="A0left0" from="A0" to="left0" priority="-1">
        <lane id="A0left0_0" index="0" speed="13.89" length="112.80" shape="112.80,121.60 0.00,121.60"/>
    </edge>
    <edge id="A1A0" from="A1" to="A0" priority="-1">
        <lane id="A1A0_0" index="0" speed="13.89" length="165.60" shape="118.40,292.80 118.40,127.20"/>
    </edge>
    <edge id="A1A2" from="A1" to="A2" priority="-1">
        <lane id="A1A2_0" index="0" speed="13.89" length="165.60" shape="121.60,307.20 121.60,472.80"/>
    </edge>
    <edge id="A1B1" from="A1" to="B1" priority="-1">
        <lane id="A1B1_0" index="0" speed="13.89" length="165.60" shape="127.20,298.40 292.80,298.40"/>
    </edge>
    <edge id="A1left1" from="A1" to="left1" priority="-1">
        <lane id="A1left1_0" index="0" speed="13.89" length="112.80" shape="112.80,301.60 0.00,301.60"/>
    </edge>
    <edge id="A2A1" from="A2" to="A1" priority="-1">
        <lane id="A2A1_0" index="0" speed="13.89" length="165.60" shape="118.40,472.80 118.40,307.20"/>
    </edge>
    <edge id="A2A3" from="A2" to="A3" priority="-1">
        <lane id="A2A3_0" index="0" speed="13.89" length="165.60" shape="121.60,487.20 121.60,652.80"/>
    </edge>
    <edge id="A2B2" from="A2" to="B2" priority="-1">
        <lane id="A2B2_0" index="0" speed="13.89" length="165.60" shape="127.20,478.40 292.80,478.40"/>
    </edge>
    <edge id="A2left2" from="A2" to="left2" priority="-1">
        <lane id="A2left2_0" index="0" speed="13.89" length="112.80" shape="112.80,481.60 0.00,481.60"/>
    </edge>
    <edge id="A3A2" from="A3" to="A2" priority="-1">
        <lane id="A3A2_0" index="0" speed="13.89" length="165.60" shape="118.40,652.80 118.40,487.20"/>
    </edge>
    <edge id="A3A4" from="A3" to="A4" priority="-1">
        <lane id="A3A4_0" index="0" speed="13.89" length="165.60" shape="121.60,667.20 121.60,832.80"/>
    </edge>
    <edge id="A3B3" from="A3" to="B3" priority="-1">
        <lane id="A3B3_0" index="0" speed="13.89" length="165.60" shape="127.20,658.40 292.80,658.40"/>
    </edge>
    <edge id="A3left3" from="A3" to="left3" priority="-1">
        <lane id="A3left3_0" index="0" speed="13.89" length="112.80" shape="112.80,661.60 0.00,661.60"/>
    </edge>
    <edge id="A4A3" from="A4" to="A3" priority="-1">
        <lane id="A4A3_0" index="0" speed="13.89" length="165.60" shape="118.40,832.80 118.40,667.20"/>
    </edge>
    <edge id="A4B4" from="A4" to="B4" priority="-1">
        <lane id="A4B4_0" index="0" speed="13.89" length="165.60" shape="127.20,838.40 292.80,838.40"/>
    </edge>
    <edge id="A4left4" from="A4" to="left4" priority="-1">
        <lane id="A4left4_0" index="0" speed="13.89" length="112.80" shape="112.80,841.60 0.00,841.60"/>
    </edge>
    <edge id="A4top0" from="A4" to="top0" priority="-1">
        <lane id="A4top0_0" index="0" speed="13.89" length="112.80" shape="121.60,847.20 121.60,960.00"/>
    </edge>
    <edge id="B0A0" from="B0" to="A0" priority="-1">
        <lane id="B0A0_0" index="0" speed="13.89" length="165.60" shape="292.80,121.60 127.20,121.60"/>
    </edge>
    <edge id="B0B1" from="B0" to="B1" priority="-1">
        <lane id="B0B1_0" index="0" speed="13.89" length="165.60" shape="301.60,127.20 301.60,292.80"/>
    </edge>
    <edge id="B0C0" from="B0" to="C0" priority="-1">
        <lane id="B0C0_0" index="0" speed="13.89" length="165.60" shape="307.20,118.40 472.80,118.40"/>
    </edge>
    <edge id="B0bottom1" from="B0" to="bottom1" priority="-1">
        <lane id="B0bottom1_0" index="0" speed="13.89" length="112.80" shape="298.40,112.80 298.40,0.00"/>
    </edge>
    <edge id="B1A1" from="B1" to="A1" priority="-1">
        <lane id="B1A1_0" index="0" speed="13.89" length="165.60" shape="292.80,301.60 127.20,301.60"/>
    </edge>
    <edge id="B1B0" from="B1" to="B0" priority="-1">
        <lane id="B1B0_0" index="0" speed="13.89" length="165.60" shape="298.40,292.80 298.40,127.20"/>
    </edge>
    <edge id="B1B2" from="B1" to="B2" priority="-1">
        <lane id="B1B2_0" index="0" speed="13.89" length="165.60" shape="301.60,307.20 301.60,472.80"/>
    </edge>
    <edge id="B1C1" from="B1" to="C1" priority="-1">
        <lane id="B1C1_0" index="0" speed="13.89" length="165.60" shape="307.20,298.40 472.80,298.40"/>
    </edge>
    <edge id="B2A2" from="B2" to="A2" priority="-1">
        <lane id="B2A2_0" index="0" speed="13.89" length="165.60" shape="292.80,481.60 127.20,481.60"/>
    </edge>
    <edge id="B2B1" from="B2" to="B1" priority="-1">
        <lane id="B2B1_0" index="0" speed="13.89" length="165.60" shape="298.40,472.80 298.40,307.20"/>
    </edge>
    <edge id="B2B3" from="B2" to="B3" priority="-1">
        <lane id="B2B3_0" index="0" speed="13.89" length="165.60" shape="301.60,487.20 301.60,652.80"/>
    </edge>
    <edge id="B2C2" from="B2" to="C2" priority="-1">
        <lane id="B2C2_0" index="0" speed="13.89" length="165.60" shape="307.20,478.40 472.80,478.40"/>
    </edge>
    <edge id="B3A3" from="B3" to="A3" priority="-1">
        <lane id="B3A3_0" index="0" speed="13.89" length="165.60" shape="292.80,661.60 127.20,661.60"/>
    </edge>
    <edge id="B3B2" from="B3" to="B2" priority="-1">
        <lane id="B3B2_0" index="0" speed="13.89" length="165.60" shape="298.40,652.80 298.40,487.20"/>
    </edge>
    <edge id="B3B4" from="B3" to="B4" priority="-1">
        <lane id="B3B4_0" index="0" speed="13.89" length="165.60" shape="301.60,667.20 301.60,832.80"/>
    </edge>
    <edge id="B3C3" from="B3" to="C3" priority="-1">
        <lane id="B3C3_0" index="0" speed="13.89" length="165.60" shape="307.20,658.40 472.80,658.40"/>
    </edge>
    <edge id="B4A4" from="B4" to="A4" priority="-1">
        <lane id="B4A4_0" index="0" speed="13.89" length="165.60" shape="292.80,841.60 127.20,841.60"/>
    </edge>
    <edge id="B4B3" from="B4" to="B3" priority="-1">
        <lane id="B4B3_0" index="0" speed="13.89" length="165.60" shape="298.40,832.80 298.40,667.20"/>
    </edge>
    <edge id="B4C4" from="B4" to="C4" priority="-1">
        <lane id="B4C4_0" index="0" speed="13.89" length="165.60" shape="307.20,838.40 472.80,838.40"/>
    </edge>
    <edge id="B4top1" from="B4" to="top1" priority="-1">
        <lane id="B4top1_0" index="0" speed="13.89" length="112.80" shape="301.60,847.20 301.60,960.00"/>
    </edge>
    <edge id="C0B0" from="C0" to="B0" priority="-1">
        <lane id="C0B0_0" index="0" speed="13.89" length="165.60" shape="472.80,121.60 307.20,121.60"/>
    </edge>
    <edge id="C0C1" from="C0" to="C1" priority="-1">
        <lane id="C0C1_0" index="0" speed="13.89" length="165.60" shape="481.60,127.20 481.60,292.80"/>
    </edge>
    <edge id="C0D0" from="C0" to="D0" priority="-1">
        <lane id="C0D0_0" index="0" speed="13.89" length="165.60" shape="487.20,118.40 652.80,118.40"/>
    </edge>
    <edge id="C0bottom2" from="C0" to="bottom2" priority="-1">
        <lane id="C0bottom2_0" index="0" speed="13.89" length="112.80" shape="478.40,112.80 478.40,0.00"/>
    </edge>
    <edge id="C1B1" from="C1" to="B1" priority="-1">
        <lane id="C1B1_0" index="0" speed="13.89" length="165.60" shape="472.80,301.60 307.20,301.60"/>
    </edge>
    <edge id="C1C0" from="C1" to="C0" priority="-1">
        <lane id="C1C0_0" index="0" speed="13.89" length="165.60" shape="478.40,292.80 478.40,127.20"/>
    </edge>
    <edge id="C1C2" from="C1" to="C2" priority="-1">
        <lane id="C1C2_0" index="0" speed="13.89" length="165.60" shape="481.60,307.20 481.60,472.80"/>
    </edge>
    <edge id="C1D1" from="C1" to="D1" priority="-1">
        <lane id="C1D1_0" index="0" speed="13.89" length="165.60" shape="487.20,298.40 652.80,298.40"/>
    </edge>
    <edge id="C2B2" from="C2" to="B2" priority="-1">
        <lane id="C2B2_0" index="0" speed="13.89" length="165.60" shape="472.80,481.60 307.20,481.60"/>
    </edge>
    <edge id="C2C1" from="C2" to="C1" priority="-1">
        <lane id="C2C1_0" index="0" speed="13.89" length="165.60" shape="478.40,472.80 478.40,307.20"/>
    </edge>
    <edge id="C2C3" from="C2" to="C3" priority="-1">
        <lane id="C2C3_0" index="0" speed="13.89" length="165.60" shape="481.60,487.20 481.60,652.80"/>
    </edge>
    <edge id="C2D2" from="C2" to="D2" priority="-1">
        <lane id="C2D2_0" index="0" speed="13.89" length="165.60" shape="487.20,478.40 652.80,478.40"/>
    </edge>
    <edge id="C3B3" from="C3" to="B3" priority="-1">
        <lane id="C3B3_0" index="0" speed="13.89" length="165.60" shape="472.80,661.60 307.20,661.60"/>
    </edge>
    <edge id="C3C2" from="C3" to="C2" priority="-1">
        <lane id="C3C2_0" index="0" speed="13.89" length="165.60" shape="478.40,652.80 478.40,487.20"/>
    </edge>
    <edge id="C3C4" from="C3" to="C4" priority="-1">
        <lane id="C3C4_0" index="0" speed="13.89" length="165.60" shape="481.60,667.20 481.60,832.80"/>
    </edge>
    <edge id="C3D3" from="C3" to="D3" priority="-1">
        <lane id="C3D3_0" index="0" speed="13.89" length="165.60" shape="487.20,658.40 652.80,658.40"/>
    </edge>
    <edge id="C4B4" from="C4" to="B4" priority="-1">
        <lane id="C4B4_0" index="0" speed="13.89" length="165.60" shape="472.80,841.60 307.20,841.60"/>
    </edge>
    <edge id="C4C3" from="C4" to="C3" priority="-1">
        <lane id="C4C3_0" index="0" speed="13.89" length="165.60" shape="478.40,832.80 478.40,667.20"/>
    </edge>
    <edge id="C4D4" from="C4" to="D4" priority="-1">
        <lane id="C4D4_0" index="0" speed="13.89" length="165.60" shape="487.20,838.40 652.80,838.40"/>
    </edge>
    <edge id="C4top2" from="C4" to="top2" priority="-1">
        <lane id="C4top2_0" index="0" speed="13.89" length="112.80" shape="481.60,847.20 481.60,960.00"/>
    </edge>
    <edge id="D0C0" from="D0" to="C0" priority="-1">
        <lane id="D0C0_0" index="0" speed="13.89" length="165.60" shape="652.80,121.60 487.20,121.60"/>
    </edge>
    <edge id="D0D1" from="D0" to="D1" priority="-1">
        <lane id="D0D1_0" index="0" speed="13.89" length="165.60" shape="661.60,127.20 661.60,292.80"/>
    </edge>
    <edge id="D0E0" from="D0" to="E0" priority="-1">
        <lane id="D0E0_0" index="0" speed="13.89" length="165.60" shape="667.20,118.40 832.80,118.40"/>
    </edge>
    <edge id="D0bottom3" from="D0" to="bottom3" priority="-1">
        <lane id="D0bottom3_0" index="0" speed="13.89" length="112.80" shape="658.40,112.80 658.40,0.00"/>
    </edge>
    <edge id="D1C1" from="D1" to="C1" priority="-1">
        <lane id="D1C1_0" index="0" speed="13.89" length="165.60" shape="652.80,301.60 487.20,301.60"/>
    </edge>
    <edge id="D1D0" from="D1" to="D0" priority="-1">
        <lane id="D1D0_0" index="0" speed="13.89" length="165.60" shape="658.40,292.80 658.40,127.20"/>
    </edge>
    <edge id="D1D2" from="D1" to="D2" priority="-1">
        <lane id="D1D2_0" index="0" speed="13.89" length="165.60" shape="661.60,307.20 661.60,472.80"/>
    </edge>
    <edge id="D1E1" from="D1" to="E1" priority="-1">
        <lane id="D1E1_0" index="0" speed="13.89" length="165.60" shape="667.20,298.40 832.80,298.40"/>
    </edge>
    <edge id="D2C2" from="D2" to="C2" priority="-1">
        <lane id="D2C2_0" index="0" speed="13.89" length="165.60" shape="652.80,481.60 487.20,481.60"/>
    </edge>
    <edge id="D2D1" from="D2" to="D1" priority="-1">
        <lane id="D2D1_0" index="0" speed="13.89" length="165.60" shape="658.40,472.80 658.40,307.20"/>
    </edge>
    <edge id="D2D3" from="D2" to="D3" priority="-1">
        <lane id="D2D3_0" index="0" speed="13.89" length="165.60" shape="661.60,487.20 661.60,652.80"/>
    </edge>
    <edge id="D2E2" from="D2" to="E2" priority="-1">
        <lane id="D2E2_0" index="0" speed="13.89" length="165.60" shape="667.20,478.40 832.80,478.40"/>
    </edge>
    <edge id="D3C3" from="D3" to="C3" priority="-1">
        <lane id="D3C3_0" index="0" speed="13.89" length="165.60" shape="652.80,661.60 487.20,661.60"/>
    </edge>
    <edge id="D3D2" from="D3" to="D2" priority="-1">
        <lane id="D3D2_0" index="0" speed="13.89" length="165.60" shape="658.40,652.80 658.40,487.20"/>
    </edge>
    <edge id="D3D4" from="D3" to="D4" priority="-1">
        <lane id="D3D4_0" index="0" speed="13.89" length="165.60" shape="661.60,667.20 661.60,832.80"/>
    </edge>
    <edge id="D3E3" from="D3" to="E3" priority="-1">
        <lane id="D3E3_0" index="0" speed="13.89" length="165.60" shape="667.20,658.40 832.80,658.40"/>
    </edge>
    <edge id="D4C4" from="D4" to="C4" priority="-1">
        <lane id="D4C4_0" index="0" speed="13.89" length="165.60" shape="652.80,841.60 487.20,841.60"/>
    </edge>
    <edge id="D4D3" from="D4" to="D3" priority="-1">
        <lane id="D4D3_0" index="0" speed="13.89" length="165.60" shape="658.40,832.80 658.40,667.20"/>
    </edge>
    <edge id="D4E4" from="D4" to="E4" priority="-1">
        <lane id="D4E4_0" index="0" speed="13.89" length="165.60" shape="667.20,838.40 832.80,838.40"/>
    </edge>
    <edge id="D4top3" from="D4" to="top3" priority="-1">
        <lane id="D4top3_0" index="0" speed="13.89" length="112.80" shape="661.60,847.20 661.60,960.00"/>
    </edge>
    <edge id="E0D0" from="E0" to="D0" priority="-1">
        <lane id="E0D0_0" index="0" speed="13.89" length="165.60" shape="832.80,121.60 667.20,121.60"/>
    </edge>
    <edge id="E0E1" from="E0" to="E1" priority="-1">
        <lane id="E0E1_0" index="0" speed="13.89" length="165.60" shape="841.60,127.20 841.60,292.80"/>
    </edge>
    <edge id="E0bottom4" from="E0" to="bottom4" priority="-1">
        <lane id="E0bottom4_0" index="0" speed="13.89" length="112.80" shape="838.40,112.80 838.40,0.00"/>
    </edge>
    <edge id="E0right0" from="E0" to="right0" priority="-1">
        <lane id="E0right0_0" index="0" speed="13.89" length="112.80" shape="847.20,118.40 960.00,118.40"/>
    </edge>
    <edge id="E1D1" from="E1" to="D1" priority="-1">
        <lane id="E1D1_0" index="0" speed="13.89" length="165.60" shape="832.80,301.60 667.20,301.60"/>
    </edge>
    <edge id="E1E0" from="E1" to="E0" priority="-1">
        <lane id="E1E0_0" index="0" speed="13.89" length="165.60" shape="838.40,292.80 838.40,127.20"/>
    </edge>
    <edge id="E1E2" from="E1" to="E2" priority="-1">
        <lane id="E1E2_0" index="0" speed="13.89" length="165.60" shape="841.60,307.20 841.60,472.80"/>
    </edge>
    <edge id="E1right1" from="E1" to="right1" priority="-1">
        <lane id="E1right1_0" index="0" speed="13.89" length="112.80" shape="847.20,298.40 960.00,298.40"/>
    </edge>
    <edge id="E2D2" from="E2" to="D2" priority="-1">
        <lane id="E2D2_0" index="0" speed="13.89" length="165.60" shape="832.80,481.60 667.20,481.60"/>
    </edge>
    <edge id="E2E1" from="E2" to="E1" priority="-1">
        <lane id="E2E1_0" index="0" speed="13.89" length="165.60" shape="838.40,472.80 838.40,307.20"/>
    </edge>
    <edge id="E2E3" from="E2" to="E3" priority="-1">
        <lane id="E2E3_0" index="0" speed="13.89" length="165.60" shape="841.60,487.20 841.60,652.80"/>
    </edge>
    <edge id="E2right2" from="E2" to="right2" priority="-1">
        <lane id="E2right2_0" index="0" speed="13.89" length="112.80" shape="847.20,478.40 960.00,478.40"/>
    </edge>
    <edge id="E3D3" from="E3" to="D3" priority="-1">
        <lane id="E3D3_0" index="0" speed="13.89" length="165.60" shape="832.80,661.60 667.20,661.60"/>
    </edge>
    <edge id="E3E2" from="E3" to="E2" priority="-1">
        <lane id="E3E2_0" index="0" speed="13.89" length="165.60" shape="838.40,652.80 838.40,487.20"/>
    </edge>
    <edge id="E3E4" from="E3" to="E4" priority="-1">
        <lane id="E3E4_0" index="0" speed="13.89" length="165.60" shape="841.60,667.20 841.60,832.80"/>
    </edge>
    <edge id="E3right3" from="E3" to="right3" priority="-1">
        <lane id="E3right3_0" index="0" speed="13.89" length="112.80" shape="847.20,658.40 960.00,658.40"/>
    </edge>
    <edge id="E4D4" from="E4" to="D4" priority="-1">
        <lane id="E4D4_0" index="0" speed="13.89" length="165.60" shape="832.80,841.60 667.20,841.60"/>
    </edge>
    <edge id="E4E3" from="E4" to="E3" priority="-1">
        <lane id="E4E3_0" index="0" speed="13.89" length="165.60" shape="838.40,832.80 838.40,667.20"/>
    </edge>
    <edge id="E4right4" from="E4" to="right4" priority="-1">
        <lane id="E4right4_0" index="0" speed="13.89" length="112.80" shape="847.20,838.40 960.00,838.40"/>
    </edge>
    <edge id="E4top4" from="E4" to="top4" priority="-1">
        <lane id="E4top4_0" index="0" speed="13.89" length="112.80" shape="841.60,847.20 841.60,960.00"/>
    </edge>
    <edge id="bottom0A0" from="bottom0" to="A0" priority="-1">
        <lane id="bottom0A0_0" index="0" speed="13.89" length="112.80" shape="121.60,0.00 121.60,112.80"/>
    </edge>
    <edge id="bottom1B0" from="bottom1" to="B0" priority="-1">
        <lane id="bottom1B0_0" index="0" speed="13.89" length="112.80" shape="301.60,0.00 301.60,112.80"/>
    </edge>
    <edge id="bottom2C0" from="bottom2" to="C0" priority="-1">
        <lane id="bottom2C0_0" index="0" speed="13.89" length="112.80" shape="481.60,0.00 481.60,112.80"/>
    </edge>
    <edge id="bottom3D0" from="bottom3" to="D0" priority="-1">
        <lane id="bottom3D0_0" index="0" speed="13.89" length="112.80" shape="661.60,0.00 661.60,112.80"/>
    </edge>
    <edge id="bottom4E0" from="bottom4" to="E0" priority="-1">
        <lane id="bottom4E0_0" index="0" speed="13.89" length="112.80" shape="841.60,0.00 841.60,112.80"/>
    </edge>
    <edge id="left0A0" from="left0" to="A0" priority="-1">
        <lane id="left0A0_0" index="0" speed="13.89" length="112.80" shape="0.00,118.40 112.80,118.40"/>
    </edge>
    <edge id="left1A1" from="left1" to="A1" priority="-1">
        <lane id="left1A1_0" index="0" speed="13.89" length="112.80" shape="0.00,298.40 112.80,298.40"/>
    </edge>
    <edge id="left2A2" from="left2" to="A2" priority="-1">
        <lane id="left2A2_0" index="0" speed="13.89" length="112.80" shape="0.00,478.40 112.80,478.40"/>
    </edge>
    <edge id="left3A3" from="left3" to="A3" priority="-1">
        <lane id="left3A3_0" index="0" speed="13.89" length="112.80" shape="0.00,658.40 112.80,658.40"/>
    </edge>
    <edge id="left4A4" from="left4" to="A4" priority="-1">
        <lane id="left4A4_0" index="0" speed="13.89" length="112.80" shape="0.00,838.40 112.80,838.40"/>
    </edge>
    <edge id="right0E0" from="right0" to="E0" priority="-1">
        <lane id="right0E0_0" index="0" speed="13.89" length="112.80" shape="960.00,121.60 847.20,121.60"/>
    </edge>
    <edge id="right1E1" from="right1" to="E1" priority="-1">
        <lane id="right1E1_0" index="0" speed="13.89" length="112.80" shape="960.00,301.60 847.20,301.60"/>
    </edge>
    <edge id="right2E2" from="right2" to="E2" priority="-1">
        <lane id="right2E2_0" index="0" speed="13.89" length="112.80" shape="960.00,481.60 847.20,481.60"/>
    </edge>
    <edge id="right3E3" from="right3" to="E3" priority="-1">
        <lane id="right3E3_0" index="0" speed="13.89" length="112.80" shape="960.00,661.60 847.20,661.60"/>
    </edge>
    <edge id="right4E4" from="right4" to="E4" priority="-1">
        <lane id="right4E4_0" index="0" speed="13.89" length="112.80" shape="960.00,841.60 847.20,841.60"/>
    </edge>
    <edge id="top0A4" from="top0" to="A4" priority="-1">
        <lane id="top0A4_0" index="0" speed="13.89" length="112.80" shape="118.40,960.00 118.40,847.20"/>
    </edge>
    <edge id="top1B4" from="top1" to="B4" priority="-1">
        <lane id="top1B4_0" index="0" speed="13.89" length="112.80" shape="298.40,960.00 298.40,847.20"/>
    </edge>
    <edge id="top2C4" from="top2" to="C4" priority="-1">
        <lane id="top2C4_0" index="0" speed="13.89" length="112.80" shape="478.40,960.00 478.40,847.20"/>
    </edge>
    <edge id="top3D4" from="top3" to="D4" priority="-1">
        <lane id="top3D4_0" index="0" speed="13.89" length="112.80" shape="658.40,960.00 658.40,847.20"/>
    </edge>
    <edge id="top4E4" from="top4" to="E4" priority="-1">
        <lane id="top4E4_0" index="0" speed="13.89" length="112.80" shape="838.40,960.00 838.40,847.20"/>
    </edge>

    <tlLogic id="A0" type="static" programID="0" offset="0">
        <phase duration="25" state="GGgrrrGGgrrr"/>
        <phase duration="3"  state="yyyrrryyyrrr"/>
        <phase duration="25" state="rrrGGgrrrGGg"/>
        <phase duration="3"  state="rrryyyrrryyy"/>
    </tlLogic>
    <tlLogic id="A1" type="static" programID="0" offset="0">
        <phase duration="25" state="GGgrrrGGgrrr"/>
        <phase duration="3"  state="yyyrrryyyrrr"/>
        <phase duration="25" state="rrrGGgrrrGGg"/>
        <phase duration="3"  state="rrryyyrrryyy"/>
    </tlLogic>
    <tlLogic id="A2" type="static" programID="0" offset="0">
        <phase duration="25" state="GGgrrrGGgrrr"/>
        <phase duration="3"  state="yyyrrryyyrrr"/>
        <phase duration="25" state="rrrGGgrrrGGg"/>
        <phase duration="3"  state="rrryyyrrryyy"/>
    </tlLogic>
    <tlLogic id="A3" type="static" programID="0" offset="0">
        <phase duration="25" state="GGgrrrGGgrrr"/>
        <phase duration="3"  state="yyyrrryyyrrr"/>
        <phase duration="25" state="rrrGGgrrrGGg"/>
        <phase duration="3"  state="rrryyyrrryyy"/>
    </tlLogic>
    <tlLogic id="A4" type="static" programID="0" offset="0">
        <phase duration="25" state="GGgrrrGGgrrr"/>
        <phase duration="3"  state="yyyrrryyyrrr"/>
        <phase duration="25" state="rrrGGgrrrGGg"/>
        <phase duration="3"  state="rrryyyrrryyy"/>
    </tlLogic>
    <tlLogic id="B0" type="static" programID="0" offset="0">
        <phase duration="25" state="GGgrrrGGgrrr"/>
        <phase duration="3"  state="yyyrrryyyrrr"/>
        <phase duration="25" state="rrrGGgrrrGGg"/>
        <phase duration="3"  state="rrryyyrrryyy"/>
    </tlLogic>
    <tlLogic id="B1" type="static" programID="0" offset="0">
        <phase duration="25" state="GGgrrrGGgrrr"/>
        <phase duration="3"  state="yyyrrryyyrrr"/>
        <phase duration="25" state="rrrGGgrrrGGg"/>
        <phase duration="3"  state="rrryyyrrryyy"/>
    </tlLogic>
    <tlLogic id="B2" type="static" programID="0" offset="0">
        <phase duration="25" state="GGgrrrGGgrrr"/>
        <phase duration="3"  state="yyyrrryyyrrr"/>
        <phase duration="25" state="rrrGGgrrrGGg"/>
        <phase duration="3"  state="rrryyyrrryyy"/>
    </tlLogic>
    <tlLogic id="B3" type="static" programID="0" offset="0">
        <phase duration="25" state="GGgrrrGGgrrr"/>
        <phase duration="3"  state="yyyrrryyyrrr"/>
        <phase duration="25" state="rrrGGgrrrGGg"/>
        <phase duration="3"  state="rrryyyrrryyy"/>
    </tlLogic>
    <tlLogic id="B4" type="static" programID="0" offset="0">
        <phase duration="25" state="GGgrrrGGgrrr"/>
        <phase duration="3"  state="yyyrrryyyrrr"/>
        <phase duration="25" state="rrrGGgrrrGGg"/>
        <phase duration="3"  state="rrryyyrrryyy"/>
    </tlLogic>
    <tlLogic id="C0" type="static" programID="0" offset="0">
        <phase duration="25" state="GGgrrrGGgrrr"/>
        <phase duration="3"  state="yyyrrryyyrrr"/>
        <phase duration="25" state="rrrGGgrrrGGg"/>
        <phase duration="3"  state="rrryyyrrryyy"/>
    </tlLogic>
    <tlLogic id="C1" type="static" programID="0" offset="0">
        <phase duration="25" state="GGgrrrGGgrrr"/>
        <phase duration="3"  state="yyyrrryyyrrr"/>
        <phase duration="25" state="rrrGGgrrrGGg"/>
        <phase duration="3"  state="rrryyyrrryyy"/>
    </tlLogic>
    <tlLogic id="C2" type="static" programID="0" offset="0">
        <phase duration="25" state="GGgrrrGGgrrr"/>
        <phase duration="3"  state="yyyrrryyyrrr"/>
        <phase duration="25" state="rrrGGgrrrGGg"/>
        <phase duration="3"  state="rrryyyrrryyy"/>
    </tlLogic>
    <tlLogic id="C3" type="static" programID="0" offset="0">
        <phase duration="25" state="GGgrrrGGgrrr"/>
        <phase duration="3"  state="yyyrrryyyrrr"/>
        <phase duration="25" state="rrrGGgrrrGGg"/>
        <phase duration="3"  state="rrryyyrrryyy"/>
    </tlLogic>
    <tlLogic id="C4" type="static" programID="0" offset="0">
        <phase duration="25" state="GGgrrrGGgrrr"/>
        <phase duration="3"  state="yyyrrryyyrrr"/>
        <phase duration="25" state="rrrGGgrrrGGg"/>
        <phase duration="3"  state="rrryyyrrryyy"/>
    </tlLogic>
    <tlLogic id="D0" type="static" programID="0" offset="0">
        <phase duration="25" state="GGgrrrGGgrrr"/>
        <phase duration="3"  state="yyyrrryyyrrr"/>
        <phase duration="25" state="rrrGGgrrrGGg"/>
        <phase duration="3"  state="rrryyyrrryyy"/>
    </tlLogic>
    <tlLogic id="D1" type="static" programID="0" offset="0">
        <phase duration="25" state="GGgrrrGGgrrr"/>
        <phase duration="3"  state="yyyrrryyyrrr"/>
        <phase duration="25" state="rrrGGgrrrGGg"/>
        <phase duration="3"  state="rrryyyrrryyy"/>
    </tlLogic>
    <tlLogic id="D2" type="static" programID="0" offset="0">
        <phase duration="25" state="GGgrrrGGgrrr"/>
        <phase duration="3"  state="yyyrrryyyrrr"/>
        <phase duration="25" state="rrrGGgrrrGGg"/>
        <phase duration="3"  state="rrryyyrrryyy"/>
    </tlLogic>
    <tlLogic id="D3" type="static" programID="0" offset="0">
        <phase duration="25" state="GGgrrrGGgrrr"/>
        <phase duration="3"  state="yyyrrryyyrrr"/>
        <phase duration="25" state="rrrGGgrrrGGg"/>
        <phase duration="3"  state="rrryyyrrryyy"/>
    </tlLogic>
    <tlLogic id="D4" type="static" programID="0" offset="0">
        <phase duration="25" state="GGgrrrGGgrrr"/>
        <phase duration="3"  state="yyyrrryyyrrr"/>
        <phase duration="25" state="rrrGGgrrrGGg"/>
        <phase duration="3"  state="rrryyyrrryyy"/>
    </tlLogic>
    <tlLogic id="E0" type="static" programID="0" offset="0">
        <phase duration="25" state="GGgrrrGGgrrr"/>
        <phase duration="3"  state="yyyrrryyyrrr"/>
        <phase duration="25" state="rrrGGgrrrGGg"/>
        <phase duration="3"  state="rrryyyrrryyy"/>
    </tlLogic>
    <tlLogic id="E1" type="static" programID="0" offset="0">
        <phase duration="25" state="GGgrrrGGgrrr"/>
        <phase duration="3"  state="yyyrrryyyrrr"/>
        <phase duration="25" state="rrrGGgrrrGGg"/>
        <phase duration="3"  state="rrryyyrrryyy"/>
    </tlLogic>
    <tlLogic id="E2" type="static" programID="0" offset="0">
        <phase duration="25" state="GGgrrrGGgrrr"/>
        <phase duration="3"  state="yyyrrryyyrrr"/>
        <phase duration="25" state="rrrGGgrrrGGg"/>
        <phase duration="3"  state="rrryyyrrryyy"/>
    </tlLogic>
    <tlLogic id="E3" type="static" programID="0" offset="0">
        <phase duration="25" state="GGgrrrGGgrrr"/>
        <phase duration="3"  state="yyyrrryyyrrr"/>
        <phase duration="25" state="rrrGGgrrrGGg"/>
        <phase duration="3"  state="rrryyyrrryyy"/>
    </tlLogic>
    <tlLogic id="E4" type="static" programID="0" offset="0">
        <phase duration="25" state="GGgrrrGGgrrr"/>
        <phase duration="3"  state="yyyrrryyyrrr"/>
        <phase duration="25" state="rrrGGgrrrGGg"/>
        <phase duration="3"  state="rrryyyrrryyy"/>
    </tlLogic>

    <junction id="A0" type="traffic_light" x="120.00" y="120.00" incLanes="A1A0_0 B0A0_0 bottom0A0_0 left0A0_0" intLanes=":A0_0_0 :A0_1_0 :A0_12_0 :A0_3_0 :A0_4_0 :A0_13_0 :A0_6_0 :A0_7_0 :A0_14_0 :A0_9_0 :A0_10_0 :A0_15_0" shape="116.80,127.20 123.20,127.20 123.64,124.98 124.20,124.20 124.98,123.64 125.98,123.31 127.20,123.20 127.20,116.80 124.98,116.36 124.20,115.80 123.64,115.02 123.31,114.02 123.20,112.80 116.80,112.80 116.36,115.02 115.80,115.80 115.02,116.36 114.02,116.69 112.80,116.80 112.80,123.20 115.02,123.64 115.80,124.20 116.36,124.98 116.69,125.98">
        <request index="0"  response="000000000000" foes="000100010000" cont="0"/>
        <request index="1"  response="100000100000" foes="111100110000" cont="0"/>
        <request index="2"  response="100111100000" foes="110111110000" cont="1"/>
        <request index="3"  response="000010000000" foes="100010000000" cont="0"/>
        <request index="4"  response="000110000111" foes="100110000111" cont="0"/>
        <request index="5"  response="111110000110" foes="111110000110" cont="1"/>
        <request index="6"  response="000000000000" foes="010000000100" cont="0"/>
        <request index="7"  response="100000100000" foes="110000111100" cont="0"/>
        <request index="8"  response="100000100011" foes="110000110111" cont="1"/>
        <request index="9"  response="000000000010" foes="000000100010" cont="0"/>
        <request index="10" response="000111000110" foes="000111100110" cont="0"/>
        <request index="11" response="000110011110" foes="000110111110" cont="1"/>
    </junction>
    <junction id="A1" type="traffic_light" x="120.00" y="300.00" incLanes="A2A1_0 B1A1_0 A0A1_0 left1A1_0" intLanes=":A1_0_0 :A1_1_0 :A1_12_0 :A1_3_0 :A1_4_0 :A1_13_0 :A1_6_0 :A1_7_0 :A1_14_0 :A1_9_0 :A1_10_0 :A1_15_0" shape="116.80,307.20 123.20,307.20 123.64,304.98 124.20,304.20 124.98,303.64 125.98,303.31 127.20,303.20 127.20,296.80 124.98,296.36 124.20,295.80 123.64,295.02 123.31,294.02 123.20,292.80 116.80,292.80 116.36,295.02 115.80,295.80 115.02,296.36 114.02,296.69 112.80,296.80 112.80,303.20 115.02,303.64 115.80,304.20 116.36,304.98 116.69,305.98">
        <request index="0"  response="000000000000" foes="000100010000" cont="0"/>
        <request index="1"  response="100000100000" foes="111100110000" cont="0"/>
        <request index="2"  response="100011100000" foes="110111110000" cont="1"/>
        <request index="3"  response="000010000000" foes="100010000000" cont="0"/>
        <request index="4"  response="000110000111" foes="100110000111" cont="0"/>
        <request index="5"  response="111110000110" foes="111110000110" cont="1"/>
        <request index="6"  response="000000000000" foes="010000000100" cont="0"/>
        <request index="7"  response="100000100000" foes="110000111100" cont="0"/>
        <request index="8"  response="100000100111" foes="110000110111" cont="1"/>
        <request index="9"  response="000000000010" foes="000000100010" cont="0"/>
        <request index="10" response="000111000110" foes="000111100110" cont="0"/>
        <request index="11" response="000110011110" foes="000110111110" cont="1"/>
    </junction>
    <junction id="A2" type="traffic_light" x="120.00" y="480.00" incLanes="A3A2_0 B2A2_0 A1A2_0 left2A2_0" intLanes=":A2_0_0 :A2_1_0 :A2_12_0 :A2_3_0 :A2_4_0 :A2_13_0 :A2_6_0 :A2_7_0 :A2_14_0 :A2_9_0 :A2_10_0 :A2_15_0" shape="116.80,487.20 123.20,487.20 123.64,484.98 124.20,484.20 124.98,483.64 125.98,483.31 127.20,483.20 127.20,476.80 124.98,476.36 124.20,475.80 123.64,475.02 123.31,474.02 123.20,472.80 116.80,472.80 116.36,475.02 115.80,475.80 115.02,476.36 114.02,476.69 112.80,476.80 112.80,483.20 115.02,483.64 115.80,484.20 116.36,484.98 116.69,485.98">
        <request index="0"  response="000000000000" foes="000100010000" cont="0"/>
        <request index="1"  response="100000100000" foes="111100110000" cont="0"/>
        <request index="2"  response="100011100000" foes="110111110000" cont="1"/>
        <request index="3"  response="000010000000" foes="100010000000" cont="0"/>
        <request index="4"  response="000110000111" foes="100110000111" cont="0"/>
        <request index="5"  response="111110000110" foes="111110000110" cont="1"/>
        <request index="6"  response="000000000000" foes="010000000100" cont="0"/>
        <request index="7"  response="100000100000" foes="110000111100" cont="0"/>
        <request index="8"  response="100000100111" foes="110000110111" cont="1"/>
        <request index="9"  response="000000000010" foes="000000100010" cont="0"/>
        <request index="10" response="000111000110" foes="000111100110" cont="0"/>
        <request index="11" response="000110011110" foes="000110111110" cont="1"/>
    </junction>
    <junction id="A3" type="traffic_light" x="120.00" y="660.00" incLanes="A4A3_0 B3A3_0 A2A3_0 left3A3_0" intLanes=":A3_0_0 :A3_1_0 :A3_12_0 :A3_3_0 :A3_4_0 :A3_13_0 :A3_6_0 :A3_7_0 :A3_14_0 :A3_9_0 :A3_10_0 :A3_15_0" shape="116.80,667.20 123.20,667.20 123.64,664.98 124.20,664.20 124.98,663.64 125.98,663.31 127.20,663.20 127.20,656.80 124.98,656.36 124.20,655.80 123.64,655.02 123.31,654.02 123.20,652.80 116.80,652.80 116.36,655.02 115.80,655.80 115.02,656.36 114.02,656.69 112.80,656.80 112.80,663.20 115.02,663.64 115.80,664.20 116.36,664.98 116.69,665.98">
        <request index="0"  response="000000000000" foes="000100010000" cont="0"/>
        <request index="1"  response="100000100000" foes="111100110000" cont="0"/>
        <request index="2"  response="100011100000" foes="110111110000" cont="1"/>
        <request index="3"  response="000010000000" foes="100010000000" cont="0"/>
        <request index="4"  response="000110000111" foes="100110000111" cont="0"/>
        <request index="5"  response="111110000110" foes="111110000110" cont="1"/>
        <request index="6"  response="000000000000" foes="010000000100" cont="0"/>
        <request index="7"  response="100000100000" foes="110000111100" cont="0"/>
        <request index="8"  response="100000100111" foes="110000110111" cont="1"/>
        <request index="9"  response="000000000010" foes="000000100010" cont="0"/>
        <request index="10" response="000111000110" foes="000111100110" cont="0"/>
        <request index="11" response="000110011110" foes="000110111110" cont="1"/>
    </junction>
    <junction id="A4" type="traffic_light" x="120.00" y="840.00" incLanes="top0A4_0 B4A4_0 A3A4_0 left4A4_0" intLanes=":A4_0_0 :A4_1_0 :A4_12_0 :A4_3_0 :A4_4_0 :A4_13_0 :A4_6_0 :A4_7_0 :A4_14_0 :A4_9_0 :A4_10_0 :A4_15_0" shape="116.80,847.20 123.20,847.20 123.64,844.98 124.20,844.20 124.98,843.64 125.98,843.31 127.20,843.20 127.20,836.80 124.98,836.36 124.20,835.80 123.64,835.02 123.31,834.02 123.20,832.80 116.80,832.80 116.36,835.02 115.80,835.80 115.02,836.36 114.02,836.69 112.80,836.80 112.80,843.20 115.02,843.64 115.80,844.20 116.36,844.98 116.69,845.98">
        <request index="0"  response="000000000000" foes="000100010000" cont="0"/>
        <request index="1"  response="100000100000" foes="111100110000" cont="0"/>
        <request index="2"  response="100011100000" foes="110111110000" cont="1"/>
        <request index="3"  response="000010000000" foes="100010000000" cont="0"/>
        <request index="4"  response="000110000111" foes="100110000111" cont="0"/>
        <request index="5"  response="111110000110" foes="111110000110" cont="1"/>
        <request index="6"  response="000000000000" foes="010000000100" cont="0"/>
        <request index="7"  response="100000100000" foes="110000111100" cont="0"/>
        <request index="8"  response="100000100111" foes="110000110111" cont="1"/>
        <request index="9"  response="000000000010" foes="000000100010" cont="0"/>
        <request index="10" response="000111000110" foes="000111100110" cont="0"/>
        <request index="11" response="000110011110" foes="000110111110" cont="1"/>
    </junction>
    <junction id="B0" type="traffic_light" x="300.00" y="120.00" incLanes="B1B0_0 C0B0_0 bottom1B0_0 A0B0_0" intLanes=":B0_0_0 :B0_1_0 :B0_12_0 :B0_3_0 :B0_4_0 :B0_13_0 :B0_6_0 :B0_7_0 :B0_14_0 :B0_9_0 :B0_10_0 :B0_15_0" shape="296.80,127.20 303.20,127.20 303.64,124.98 304.20,124.20 304.98,123.64 305.98,123.31 307.20,123.20 307.20,116.80 304.98,116.36 304.20,115.80 303.64,115.02 303.31,114.02 303.20,112.80 296.80,112.80 296.36,115.02 295.80,115.80 295.02,116.36 294.02,116.69 292.80,116.80 292.80,123.20 295.02,123.64 295.80,124.20 296.36,124.98 296.69,125.98">
        <request index="0"  response="000000000000" foes="000100010000" cont="0"/>
        <request index="1"  response="100000100000" foes="111100110000" cont="0"/>
        <request index="2"  response="100111100000" foes="110111110000" cont="1"/>
        <request index="3"  response="000010000000" foes="100010000000" cont="0"/>
        <request index="4"  response="000110000111" foes="100110000111" cont="0"/>
        <request index="5"  response="011110000110" foes="111110000110" cont="1"/>
        <request index="6"  response="000000000000" foes="010000000100" cont="0"/>
        <request index="7"  response="100000100000" foes="110000111100" cont="0"/>
        <request index="8"  response="100000100011" foes="110000110111" cont="1"/>
        <request index="9"  response="000000000010" foes="000000100010" cont="0"/>
        <request index="10" response="000111000110" foes="000111100110" cont="0"/>
        <request index="11" response="000110111110" foes="000110111110" cont="1"/>
    </junction>
    <junction id="B1" type="traffic_light" x="300.00" y="300.00" incLanes="B2B1_0 C1B1_0 B0B1_0 A1B1_0" intLanes=":B1_0_0 :B1_1_0 :B1_12_0 :B1_3_0 :B1_4_0 :B1_13_0 :B1_6_0 :B1_7_0 :B1_14_0 :B1_9_0 :B1_10_0 :B1_15_0" shape="296.80,307.20 303.20,307.20 303.64,304.98 304.20,304.20 304.98,303.64 305.98,303.31 307.20,303.20 307.20,296.80 304.98,296.36 304.20,295.80 303.64,295.02 303.31,294.02 303.20,292.80 296.80,292.80 296.36,295.02 295.80,295.80 295.02,296.36 294.02,296.69 292.80,296.80 292.80,303.20 295.02,303.64 295.80,304.20 296.36,304.98 296.69,305.98">
        <request index="0"  response="000000000000" foes="000100010000" cont="0"/>
        <request index="1"  response="100000100000" foes="111100110000" cont="0"/>
        <request index="2"  response="100011100000" foes="110111110000" cont="1"/>
        <request index="3"  response="000010000000" foes="100010000000" cont="0"/>
        <request index="4"  response="000110000111" foes="100110000111" cont="0"/>
        <request index="5"  response="011110000110" foes="111110000110" cont="1"/>
        <request index="6"  response="000000000000" foes="010000000100" cont="0"/>
        <request index="7"  response="100000100000" foes="110000111100" cont="0"/>
        <request index="8"  response="100000100111" foes="110000110111" cont="1"/>
        <request index="9"  response="000000000010" foes="000000100010" cont="0"/>
        <request index="10" response="000111000110" foes="000111100110" cont="0"/>
        <request index="11" response="000110111110" foes="000110111110" cont="1"/>
    </junction>
    <junction id="B2" type="traffic_light" x="300.00" y="480.00" incLanes="B3B2_0 C2B2_0 B1B2_0 A2B2_0" intLanes=":B2_0_0 :B2_1_0 :B2_12_0 :B2_3_0 :B2_4_0 :B2_13_0 :B2_6_0 :B2_7_0 :B2_14_0 :B2_9_0 :B2_10_0 :B2_15_0" shape="296.80,487.20 303.20,487.20 303.64,484.98 304.20,484.20 304.98,483.64 305.98,483.31 307.20,483.20 307.20,476.80 304.98,476.36 304.20,475.80 303.64,475.02 303.31,474.02 303.20,472.80 296.80,472.80 296.36,475.02 295.80,475.80 295.02,476.36 294.02,476.69 292.80,476.80 292.80,483.20 295.02,483.64 295.80,484.20 296.36,484.98 296.69,485.98">
        <request index="0"  response="000000000000" foes="000100010000" cont="0"/>
        <request index="1"  response="100000100000" foes="111100110000" cont="0"/>
        <request index="2"  response="100011100000" foes="110111110000" cont="1"/>
        <request index="3"  response="000010000000" foes="100010000000" cont="0"/>
        <request index="4"  response="000110000111" foes="100110000111" cont="0"/>
        <request index="5"  response="011110000110" foes="111110000110" cont="1"/>
        <request index="6"  response="000000000000" foes="010000000100" cont="0"/>
        <request index="7"  response="100000100000" foes="110000111100" cont="0"/>
        <request index="8"  response="100000100111" foes="110000110111" cont="1"/>
        <request index="9"  response="000000000010" foes="000000100010" cont="0"/>
        <request index="10" response="000111000110" foes="000111100110" cont="0"/>
        <request index="11" response="000110111110" foes="000110111110" cont="1"/>
    </junction>
    <junction id="B3" type="traffic_light" x="300.00" y="660.00" incLanes="B4B3_0 C3B3_0 B2B3_0 A3B3_0" intLanes=":B3_0_0 :B3_1_0 :B3_12_0 :B3_3_0 :B3_4_0 :B3_13_0 :B3_6_0 :B3_7_0 :B3_14_0 :B3_9_0 :B3_10_0 :B3_15_0" shape="296.80,667.20 303.20,667.20 303.64,664.98 304.20,664.20 304.98,663.64 305.98,663.31 307.20,663.20 307.20,656.80 304.98,656.36 304.20,655.80 303.64,655.02 303.31,654.02 303.20,652.80 296.80,652.80 296.36,655.02 295.80,655.80 295.02,656.36 294.02,656.69 292.80,656.80 292.80,663.20 295.02,663.64 295.80,664.20 296.36,664.98 296.69,665.98">
        <request index="0"  response="000000000000" foes="000100010000" cont="0"/>
        <request index="1"  response="100000100000" foes="111100110000" cont="0"/>
        <request index="2"  response="100011100000" foes="110111110000" cont="1"/>
        <request index="3"  response="000010000000" foes="100010000000" cont="0"/>
        <request index="4"  response="000110000111" foes="100110000111" cont="0"/>
        <request index="5"  response="011110000110" foes="111110000110" cont="1"/>
        <request index="6"  response="000000000000" foes="010000000100" cont="0"/>
        <request index="7"  response="100000100000" foes="110000111100" cont="0"/>
        <request index="8"  response="100000100111" foes="110000110111" cont="1"/>
        <request index="9"  response="000000000010" foes="000000100010" cont="0"/>
        <request index="10" response="000111000110" foes="000111100110" cont="0"/>
        <request index="11" response="000110111110" foes="000110111110" cont="1"/>
    </junction>
    <junction id="B4" type="traffic_light" x="300.00" y="840.00" incLanes="top1B4_0 C4B4_0 B3B4_0 A4B4_0" intLanes=":B4_0_0 :B4_1_0 :B4_12_0 :B4_3_0 :B4_4_0 :B4_13_0 :B4_6_0 :B4_7_0 :B4_14_0 :B4_9_0 :B4_10_0 :B4_15_0" shape="296.80,847.20 303.20,847.20 303.64,844.98 304.20,844.20 304.98,843.64 305.98,843.31 307.20,843.20 307.20,836.80 304.98,836.36 304.20,835.80 303.64,835.02 303.31,834.02 303.20,832.80 296.80,832.80 296.36,835.02 295.80,835.80 295.02,836.36 294.02,836.69 292.80,836.80 292.80,843.20 295.02,843.64 295.80,844.20 296.36,844.98 296.69,845.98">
        <request index="0"  response="000000000000" foes="000100010000" cont="0"/>
        <request index="1"  response="100000100000" foes="111100110000" cont="0"/>
        <request index="2"  response="100011100000" foes="110111110000" cont="1"/>
        <request index="3"  response="000010000000" foes="100010000000" cont="0"/>
        <request index="4"  response="000110000111" foes="100110000111" cont="0"/>
        <request index="5"  response="011110000110" foes="111110000110" cont="1"/>
        <request index="6"  response="000000000000" foes="010000000100" cont="0"/>
        <request index="7"  response="100000100000" foes="110000111100" cont="0"/>
        <request index="8"  response="100000100111" foes="110000110111" cont="1"/>
        <request index="9"  response="000000000010" foes="000000100010" cont="0"/>
        <request index="10" response="000111000110" foes="000111100110" cont="0"/>
        <request index="11" response="000110111110" foes="000110111110" cont="1"/>
    </junction>
    <junction id="C0" type="traffic_light" x="480.00" y="120.00" incLanes="C1C0_0 D0C0_0 bottom2C0_0 B0C0_0" intLanes=":C0_0_0 :C0_1_0 :C0_12_0 :C0_3_0 :C0_4_0 :C0_13_0 :C0_6_0 :C0_7_0 :C0_14_0 :C0_9_0 :C0_10_0 :C0_15_0" shape="476.80,127.20 483.20,127.20 483.64,124.98 484.20,124.20 484.98,123.64 485.98,123.31 487.20,123.20 487.20,116.80 484.98,116.36 484.20,115.80 483.64,115.02 483.31,114.02 483.20,112.80 476.80,112.80 476.36,115.02 475.80,115.80 475.02,116.36 474.02,116.69 472.80,116.80 472.80,123.20 475.02,123.64 475.80,124.20 476.36,124.98 476.69,125.98">
        <request index="0"  response="000000000000" foes="000100010000" cont="0"/>
        <request index="1"  response="100000100000" foes="111100110000" cont="0"/>
        <request index="2"  response="100111100000" foes="110111110000" cont="1"/>
        <request index="3"  response="000010000000" foes="100010000000" cont="0"/>
        <request index="4"  response="000110000111" foes="100110000111" cont="0"/>
        <request index="5"  response="011110000110" foes="111110000110" cont="1"/>
        <request index="6"  response="000000000000" foes="010000000100" cont="0"/>
        <request index="7"  response="100000100000" foes="110000111100" cont="0"/>
        <request index="8"  response="100000100011" foes="110000110111" cont="1"/>
        <request index="9"  response="000000000010" foes="000000100010" cont="0"/>
        <request index="10" response="000111000110" foes="000111100110" cont="0"/>
        <request index="11" response="000110111110" foes="000110111110" cont="1"/>
    </junction>
    <junction id="C1" type="traffic_light" x="480.00" y="300.00" incLanes="C2C1_0 D1C1_0 C0C1_0 B1C1_0" intLanes=":C1_0_0 :C1_1_0 :C1_12_0 :C1_3_0 :C1_4_0 :C1_13_0 :C1_6_0 :C1_7_0 :C1_14_0 :C1_9_0 :C1_10_0 :C1_15_0" shape="476.80,307.20 483.20,307.20 483.64,304.98 484.20,304.20 484.98,303.64 485.98,303.31 487.20,303.20 487.20,296.80 484.98,296.36 484.20,295.80 483.64,295.02 483.31,294.02 483.20,292.80 476.80,292.80 476.36,295.02 475.80,295.80 475.02,296.36 474.02,296.69 472.80,296.80 472.80,303.20 475.02,303.64 475.80,304.20 476.36,304.98 476.69,305.98">
        <request index="0"  response="000000000000" foes="000100010000" cont="0"/>
        <request index="1"  response="100000100000" foes="111100110000" cont="0"/>
        <request index="2"  response="100011100000" foes="110111110000" cont="1"/>
        <request index="3"  response="000010000000" foes="100010000000" cont="0"/>
        <request index="4"  response="000110000111" foes="100110000111" cont="0"/>
        <request index="5"  response="011110000110" foes="111110000110" cont="1"/>
        <request index="6"  response="000000000000" foes="010000000100" cont="0"/>
        <request index="7"  response="100000100000" foes="110000111100" cont="0"/>
        <request index="8"  response="100000100111" foes="110000110111" cont="1"/>
        <request index="9"  response="000000000010" foes="000000100010" cont="0"/>
        <request index="10" response="000111000110" foes="000111100110" cont="0"/>
        <request index="11" response="000110111110" foes="000110111110" cont="1"/>
    </junction>
    <junction id="C2" type="traffic_light" x="480.00" y="480.00" incLanes="C3C2_0 D2C2_0 C1C2_0 B2C2_0" intLanes=":C2_0_0 :C2_1_0 :C2_12_0 :C2_3_0 :C2_4_0 :C2_13_0 :C2_6_0 :C2_7_0 :C2_14_0 :C2_9_0 :C2_10_0 :C2_15_0" shape="476.80,487.20 483.20,487.20 483.64,484.98 484.20,484.20 484.98,483.64 485.98,483.31 487.20,483.20 487.20,476.80 484.98,476.36 484.20,475.80 483.64,475.02 483.31,474.02 483.20,472.80 476.80,472.80 476.36,475.02 475.80,475.80 475.02,476.36 474.02,476.69 472.80,476.80 472.80,483.20 475.02,483.64 475.80,484.20 476.36,484.98 476.69,485.98">
        <request index="0"  response="000000000000" foes="000100010000" cont="0"/>
        <request index="1"  response="100000100000" foes="111100110000" cont="0"/>
        <request index="2"  response="100011100000" foes="110111110000" cont="1"/>
        <request index="3"  response="000010000000" foes="100010000000" cont="0"/>
        <request index="4"  response="000110000111" foes="100110000111" cont="0"/>
        <request index="5"  response="011110000110" foes="111110000110" cont="1"/>
        <request index="6"  response="000000000000" foes="010000000100" cont="0"/>
        <request index="7"  response="100000100000" foes="110000111100" cont="0"/>
        <request index="8"  response="100000100111" foes="110000110111" cont="1"/>
        <request index="9"  response="000000000010" foes="000000100010" cont="0"/>
        <request index="10" response="000111000110" foes="000111100110" cont="0"/>
        <request index="11" response="000110111110" foes="000110111110" cont="1"/>
    </junction>
    <junction id="C3" type="traffic_light" x="480.00" y="660.00" incLanes="C4C3_0 D3C3_0 C2C3_0 B3C3_0" intLanes=":C3_0_0 :C3_1_0 :C3_12_0 :C3_3_0 :C3_4_0 :C3_13_0 :C3_6_0 :C3_7_0 :C3_14_0 :C3_9_0 :C3_10_0 :C3_15_0" shape="476.80,667.20 483.20,667.20 483.64,664.98 484.20,664.20 484.98,663.64 485.98,663.31 487.20,663.20 487.20,656.80 484.98,656.36 484.20,655.80 483.64,655.02 483.31,654.02 483.20,652.80 476.80,652.80 476.36,655.02 475.80,655.80 475.02,656.36 474.02,656.69 472.80,656.80 472.80,663.20 475.02,663.64 475.80,664.20 476.36,664.98 476.69,665.98">
        <request index="0"  response="000000000000" foes="000100010000" cont="0"/>
        <request index="1"  response="100000100000" foes="111100110000" cont="0"/>
        <request index="2"  response="100011100000" foes="110111110000" cont="1"/>
        <request index="3"  response="000010000000" foes="100010000000" cont="0"/>
        <request index="4"  response="000110000111" foes="100110000111" cont="0"/>
        <request index="5"  response="011110000110" foes="111110000110" cont="1"/>
        <request index="6"  response="000000000000" foes="010000000100" cont="0"/>
        <request index="7"  response="100000100000" foes="110000111100" cont="0"/>
        <request index="8"  response="100000100111" foes="110000110111" cont="1"/>
        <request index="9"  response="000000000010" foes="000000100010" cont="0"/>
        <request index="10" response="000111000110" foes="000111100110" cont="0"/>
        <request index="11" response="000110111110" foes="000110111110" cont="1"/>
    </junction>
    <junction id="C4" type="traffic_light" x="480.00" y="840.00" incLanes="top2C4_0 D4C4_0 C3C4_0 B4C4_0" intLanes=":C4_0_0 :C4_1_0 :C4_12_0 :C4_3_0 :C4_4_0 :C4_13_0 :C4_6_0 :C4_7_0 :C4_14_0 :C4_9_0 :C4_10_0 :C4_15_0" shape="476.80,847.20 483.20,847.20 483.64,844.98 484.20,844.20 484.98,843.64 485.98,843.31 487.20,843.20 487.20,836.80 484.98,836.36 484.20,835.80 483.64,835.02 483.31,834.02 483.20,832.80 476.80,832.80 476.36,835.02 475.80,835.80 475.02,836.36 474.02,836.69 472.80,836.80 472.80,843.20 475.02,843.64 475.80,844.20 476.36,844.98 476.69,845.98">
        <request index="0"  response="000000000000" foes="000100010000" cont="0"/>
        <request index="1"  response="100000100000" foes="111100110000" cont="0"/>
        <request index="2"  response="100011100000" foes="110111110000" cont="1"/>
        <request index="3"  response="000010000000" foes="100010000000" cont="0"/>
        <request index="4"  response="000110000111" foes="100110000111" cont="0"/>
        <request index="5"  response="011110000110" foes="111110000110" cont="1"/>
        <request index="6"  response="000000000000" foes="010000000100" cont="0"/>
        <request index="7"  response="100000100000" foes="110000111100" cont="0"/>
        <request index="8"  response="100000100111" foes="110000110111" cont="1"/>
        <request index="9"  response="000000000010" foes="000000100010" cont="0"/>
        <request index="10" response="000111000110" foes="000111100110" cont="0"/>
        <request index="11" response="000110111110" foes="000110111110" cont="1"/>
    </junction>
    <junction id="D0" type="traffic_light" x="660.00" y="120.00" incLanes="D1D0_0 E0D0_0 bottom3D0_0 C0D0_0" intLanes=":D0_0_0 :D0_1_0 :D0_12_0 :D0_3_0 :D0_4_0 :D0_13_0 :D0_6_0 :D0_7_0 :D0_14_0 :D0_9_0 :D0_10_0 :D0_15_0" shape="656.80,127.20 663.20,127.20 663.64,124.98 664.20,124.20 664.98,123.64 665.98,123.31 667.20,123.20 667.20,116.80 664.98,116.36 664.20,115.80 663.64,115.02 663.31,114.02 663.20,112.80 656.80,112.80 656.36,115.02 655.80,115.80 655.02,116.36 654.02,116.69 652.80,116.80 652.80,123.20 655.02,123.64 655.80,124.20 656.36,124.98 656.69,125.98">
        <request index="0"  response="000000000000" foes="000100010000" cont="0"/>
        <request index="1"  response="100000100000" foes="111100110000" cont="0"/>
        <request index="2"  response="100111100000" foes="110111110000" cont="1"/>
        <request index="3"  response="000010000000" foes="100010000000" cont="0"/>
        <request index="4"  response="000110000111" foes="100110000111" cont="0"/>
        <request index="5"  response="011110000110" foes="111110000110" cont="1"/>
        <request index="6"  response="000000000000" foes="010000000100" cont="0"/>
        <request index="7"  response="100000100000" foes="110000111100" cont="0"/>
        <request index="8"  response="100000100011" foes="110000110111" cont="1"/>
        <request index="9"  response="000000000010" foes="000000100010" cont="0"/>
        <request index="10" response="000111000110" foes="000111100110" cont="0"/>
        <request index="11" response="000110111110" foes="000110111110" cont="1"/>
    </junction>
    <junction id="D1" type="traffic_light" x="660.00" y="300.00" incLanes="D2D1_0 E1D1_0 D0D1_0 C1D1_0" intLanes=":D1_0_0 :D1_1_0 :D1_12_0 :D1_3_0 :D1_4_0 :D1_13_0 :D1_6_0 :D1_7_0 :D1_14_0 :D1_9_0 :D1_10_0 :D1_15_0" shape="656.80,307.20 663.20,307.20 663.64,304.98 664.20,304.20 664.98,303.64 665.98,303.31 667.20,303.20 667.20,296.80 664.98,296.36 664.20,295.80 663.64,295.02 663.31,294.02 663.20,292.80 656.80,292.80 656.36,295.02 655.80,295.80 655.02,296.36 654.02,296.69 652.80,296.80 652.80,303.20 655.02,303.64 655.80,304.20 656.36,304.98 656.69,305.98">
        <request index="0"  response="000000000000" foes="000100010000" cont="0"/>
        <request index="1"  response="100000100000" foes="111100110000" cont="0"/>
        <request index="2"  response="100011100000" foes="110111110000" cont="1"/>
        <request index="3"  response="000010000000" foes="100010000000" cont="0"/>
        <request index="4"  response="000110000111" foes="100110000111" cont="0"/>
        <request index="5"  response="011110000110" foes="111110000110" cont="1"/>
        <request index="6"  response="000000000000" foes="010000000100" cont="0"/>
        <request index="7"  response="100000100000" foes="110000111100" cont="0"/>
        <request index="8"  response="100000100111" foes="110000110111" cont="1"/>
        <request index="9"  response="000000000010" foes="000000100010" cont="0"/>
        <request index="10" response="000111000110" foes="000111100110" cont="0"/>
        <request index="11" response="000110111110" foes="000110111110" cont="1"/>
    </junction>
    <junction id="D2" type="traffic_light" x="660.00" y="480.00" incLanes="D3D2_0 E2D2_0 D1D2_0 C2D2_0" intLanes=":D2_0_0 :D2_1_0 :D2_12_0 :D2_3_0 :D2_4_0 :D2_13_0 :D2_6_0 :D2_7_0 :D2_14_0 :D2_9_0 :D2_10_0 :D2_15_0" shape="656.80,487.20 663.20,487.20 663.64,484.98 664.20,484.20 664.98,483.64 665.98,483.31 667.20,483.20 667.20,476.80 664.98,476.36 664.20,475.80 663.64,475.02 663.31,474.02 663.20,472.80 656.80,472.80 656.36,475.02 655.80,475.80 655.02,476.36 654.02,476.69 652.80,476.80 652.80,483.20 655.02,483.64 655.80,484.20 656.36,484.98 656.69,485.98">
        <request index="0"  response="000000000000" foes="000100010000" cont="0"/>
        <request index="1"  response="100000100000" foes="111100110000" cont="0"/>
        <request index="2"  response="100011100000" foes="110111110000" cont="1"/>
        <request index="3"  response="000010000000" foes="100010000000" cont="0"/>
        <request index="4"  response="000110000111" foes="100110000111" cont="0"/>
        <request index="5"  response="011110000110" foes="111110000110" cont="1"/>
        <request index="6"  response="000000000000" foes="010000000100" cont="0"/>
        <request index="7"  response="100000100000" foes="110000111100" cont="0"/>
        <request index="8"  response="100000100111" foes="110000110111" cont="1"/>
        <request index="9"  response="000000000010" foes="000000100010" cont="0"/>
        <request index="10" response="000111000110" foes="000111100110" cont="0"/>
        <request index="11" response="000110111110" foes="000110111110" cont="1"/>
    </junction>
    <junction id="D3" type="traffic_light" x="660.00" y="660.00" incLanes="D4D3_0 E3D3_0 D2D3_0 C3D3_0" intLanes=":D3_0_0 :D3_1_0 :D3_12_0 :D3_3_0 :D3_4_0 :D3_13_0 :D3_6_0 :D3_7_0 :D3_14_0 :D3_9_0 :D3_10_0 :D3_15_0" shape="656.80,667.20 663.20,667.20 663.64,664.98 664.20,664.20 664.98,663.64 665.98,663.31 667.20,663.20 667.20,656.80 664.98,656.36 664.20,655.80 663.64,655.02 663.31,654.02 663.20,652.80 656.80,652.80 656.36,655.02 655.80,655.80 655.02,656.36 654.02,656.69 652.80,656.80 652.80,663.20 655.02,663.64 655.80,664.20 656.36,664.98 656.69,665.98">
        <request index="0"  response="000000000000" foes="000100010000" cont="0"/>
        <request index="1"  response="100000100000" foes="111100110000" cont="0"/>
        <request index="2"  response="100011100000" foes="110111110000" cont="1"/>
        <request index="3"  response="000010000000" foes="100010000000" cont="0"/>
        <request index="4"  response="000110000111" foes="100110000111" cont="0"/>
        <request index="5"  response="011110000110" foes="111110000110" cont="1"/>
        <request index="6"  response="000000000000" foes="010000000100" cont="0"/>
        <request index="7"  response="100000100000" foes="110000111100" cont="0"/>
        <request index="8"  response="100000100111" foes="110000110111" cont="1"/>
        <request index="9"  response="000000000010" foes="000000100010" cont="0"/>
        <request index="10" response="000111000110" foes="000111100110" cont="0"/>
        <request index="11" response="000110111110" foes="000110111110" cont="1"/>
    </junction>
    <junction id="D4" type="traffic_light" x="660.00" y="840.00" incLanes="top3D4_0 E4D4_0 D3D4_0 C4D4_0" intLanes=":D4_0_0 :D4_1_0 :D4_12_0 :D4_3_0 :D4_4_0 :D4_13_0 :D4_6_0 :D4_7_0 :D4_14_0 :D4_9_0 :D4_10_0 :D4_15_0" shape="656.80,847.20 663.20,847.20 663.64,844.98 664.20,844.20 664.98,843.64 665.98,843.31 667.20,843.20 667.20,836.80 664.98,836.36 664.20,835.80 663.64,835.02 663.31,834.02 663.20,832.80 656.80,832.80 656.36,835.02 655.80,835.80 655.02,836.36 654.02,836.69 652.80,836.80 652.80,843.20 655.02,843.64 655.80,844.20 656.36,844.98 656.69,845.98">
        <request index="0"  response="000000000000" foes="000100010000" cont="0"/>
        <request index="1"  response="100000100000" foes="111100110000" cont="0"/>
        <request index="2"  response="100011100000" foes="110111110000" cont="1"/>
        <request index="3"  response="000010000000" foes="100010000000" cont="0"/>
        <request index="4"  response="000110000111" foes="100110000111" cont="0"/>
        <request index="5"  response="011110000110" foes="111110000110" cont="1"/>
        <request index="6"  response="000000000000" foes="010000000100" cont="0"/>
        <request index="7"  response="100000100000" foes="110000111100" cont="0"/>
        <request index="8"  response="100000100111" foes="110000110111" cont="1"/>
        <request index="9"  response="000000000010" foes="000000100010" cont="0"/>
        <request index="10" response="000111000110" foes="000111100110" cont="0"/>
        <request index="11" response="000110111110" foes="000110111110" cont="1"/>
    </junction>
    <junction id="E0" type="traffic_light" x="840.00" y="120.00" incLanes="E1E0_0 right0E0_0 bottom4E0_0 D0E0_0" intLanes=":E0_0_0 :E0_1_0 :E0_12_0 :E0_3_0 :E0_4_0 :E0_13_0 :E0_6_0 :E0_7_0 :E0_14_0 :E0_9_0 :E0_10_0 :E0_15_0" shape="836.80,127.20 843.20,127.20 843.64,124.98 844.20,124.20 844.98,123.64 845.98,123.31 847.20,123.20 847.20,116.80 844.98,116.36 844.20,115.80 843.64,115.02 843.31,114.02 843.20,112.80 836.80,112.80 836.36,115.02 835.80,115.80 835.02,116.36 834.02,116.69 832.80,116.80 832.80,123.20 835.02,123.64 835.80,124.20 836.36,124.98 836.69,125.98">
        <request index="0"  response="000000000000" foes="000100010000" cont="0"/>
        <request index="1"  response="100000100000" foes="111100110000" cont="0"/>
        <request index="2"  response="100111100000" foes="110111110000" cont="1"/>
        <request index="3"  response="000010000000" foes="100010000000" cont="0"/>
        <request index="4"  response="000110000111" foes="100110000111" cont="0"/>
        <request index="5"  response="011110000110" foes="111110000110" cont="1"/>
        <request index="6"  response="000000000000" foes="010000000100" cont="0"/>
        <request index="7"  response="100000100000" foes="110000111100" cont="0"/>
        <request index="8"  response="100000100011" foes="110000110111" cont="1"/>
        <request index="9"  response="000000000010" foes="000000100010" cont="0"/>
        <request index="10" response="000111000110" foes="000111100110" cont="0"/>
        <request index="11" response="000110111110" foes="000110111110" cont="1"/>
    </junction>
    <junction id="E1" type="traffic_light" x="840.00" y="300.00" incLanes="E2E1_0 right1E1_0 E0E1_0 D1E1_0" intLanes=":E1_0_0 :E1_1_0 :E1_12_0 :E1_3_0 :E1_4_0 :E1_13_0 :E1_6_0 :E1_7_0 :E1_14_0 :E1_9_0 :E1_10_0 :E1_15_0" shape="836.80,307.20 843.20,307.20 843.64,304.98 844.20,304.20 844.98,303.64 845.98,303.31 847.20,303.20 847.20,296.80 844.98,296.36 844.20,295.80 843.64,295.02 843.31,294.02 843.20,292.80 836.80,292.80 836.36,295.02 835.80,295.80 835.02,296.36 834.02,296.69 832.80,296.80 832.80,303.20 835.02,303.64 835.80,304.20 836.36,304.98 836.69,305.98">
        <request index="0"  response="000000000000" foes="000100010000" cont="0"/>
        <request index="1"  response="100000100000" foes="111100110000" cont="0"/>
        <request index="2"  response="100011100000" foes="110111110000" cont="1"/>
        <request index="3"  response="000010000000" foes="100010000000" cont="0"/>
        <request index="4"  response="000110000111" foes="100110000111" cont="0"/>
        <request index="5"  response="011110000110" foes="111110000110" cont="1"/>
        <request index="6"  response="000000000000" foes="010000000100" cont="0"/>
        <request index="7"  response="100000100000" foes="110000111100" cont="0"/>
        <request index="8"  response="100000100111" foes="110000110111" cont="1"/>
        <request index="9"  response="000000000010" foes="000000100010" cont="0"/>
        <request index="10" response="000111000110" foes="000111100110" cont="0"/>
        <request index="11" response="000110111110" foes="000110111110" cont="1"/>
    </junction>
    <junction id="E2" type="traffic_light" x="840.00" y="480.00" incLanes="E3E2_0 right2E2_0 E1E2_0 D2E2_0" intLanes=":E2_0_0 :E2_1_0 :E2_12_0 :E2_3_0 :E2_4_0 :E2_13_0 :E2_6_0 :E2_7_0 :E2_14_0 :E2_9_0 :E2_10_0 :E2_15_0" shape="836.80,487.20 843.20,487.20 843.64,484.98 844.20,484.20 844.98,483.64 845.98,483.31 847.20,483.20 847.20,476.80 844.98,476.36 844.20,475.80 843.64,475.02 843.31,474.02 843.20,472.80 836.80,472.80 836.36,475.02 835.80,475.80 835.02,476.36 834.02,476.69 832.80,476.80 832.80,483.20 835.02,483.64 835.80,484.20 836.36,484.98 836.69,485.98">
        <request index="0"  response="000000000000" foes="000100010000" cont="0"/>
        <request index="1"  response="100000100000" foes="111100110000" cont="0"/>
        <request index="2"  response="100011100000" foes="110111110000" cont="1"/>
        <request index="3"  response="000010000000" foes="100010000000" cont="0"/>
        <request index="4"  response="000110000111" foes="100110000111" cont="0"/>
        <request index="5"  response="011110000110" foes="111110000110" cont="1"/>
        <request index="6"  response="000000000000" foes="010000000100" cont="0"/>
        <request index="7"  response="100000100000" foes="110000111100" cont="0"/>
        <request index="8"  response="100000100111" foes="110000110111" cont="1"/>
        <request index="9"  response="000000000010" foes="000000100010" cont="0"/>
        <request index="10" response="000111000110" foes="000111100110" cont="0"/>
        <request index="11" response="000110111110" foes="000110111110" cont="1"/>
    </junction>
    <junction id="E3" type="traffic_light" x="840.00" y="660.00" incLanes="E4E3_0 right3E3_0 E2E3_0 D3E3_0" intLanes=":E3_0_0 :E3_1_0 :E3_12_0 :E3_3_0 :E3_4_0 :E3_13_0 :E3_6_0 :E3_7_0 :E3_14_0 :E3_9_0 :E3_10_0 :E3_15_0" shape="836.80,667.20 843.20,667.20 843.64,664.98 844.20,664.20 844.98,663.64 845.98,663.31 847.20,663.20 847.20,656.80 844.98,656.36 844.20,655.80 843.64,655.02 843.31,654.02 843.20,652.80 836.80,652.80 836.36,655.02 835.80,655.80 835.02,656.36 834.02,656.69 832.80,656.80 832.80,663.20 835.02,663.64 835.80,664.20 836.36,664.98 836.69,665.98">
        <request index="0"  response="000000000000" foes="000100010000" cont="0"/>
        <request index="1"  response="100000100000" foes="111100110000" cont="0"/>
        <request index="2"  response="100011100000" foes="110111110000" cont="1"/>
        <request index="3"  response="000010000000" foes="100010000000" cont="0"/>
        <request index="4"  response="000110000111" foes="100110000111" cont="0"/>
        <request index="5"  response="011110000110" foes="111110000110" cont="1"/>
        <request index="6"  response="000000000000" foes="010000000100" cont="0"/>
        <request index="7"  response="100000100000" foes="110000111100" cont="0"/>
        <request index="8"  response="100000100111" foes="110000110111" cont="1"/>
        <request index="9"  response="000000000010" foes="000000100010" cont="0"/>
        <request index="10" response="000111000110" foes="000111100110" cont="0"/>
        <request index="11" response="000110111110" foes="000110111110" cont="1"/>
    </junction>
    <junction id="E4" type="traffic_light" x="840.00" y="840.00" incLanes="top4E4_0 right4E4_0 E3E4_0 D4E4_0" intLanes=":E4_0_0 :E4_1_0 :E4_12_0 :E4_3_0 :E4_4_0 :E4_13_0 :E4_6_0 :E4_7_0 :E4_14_0 :E4_9_0 :E4_10_0 :E4_15_0" shape="836.80,847.20 843.20,847.20 843.64,844.98 844.20,844.20 844.98,843.64 845.98,843.31 847.20,843.20 847.20,836.80 844.98,836.36 844.20,835.80 843.64,835.02 843.31,834.02 843.20,832.80 836.80,832.80 836.36,835.02 835.80,835.80 835.02,836.36 834.02,836.69 832.80,836.80 832.80,843.20 835.02,843.64 835.80,844.20 836.36,844.98 836.69,845.98">
        <request index="0"  response="000000000000" foes="000100010000" cont="0"/>
        <request index="1"  response="100000100000" foes="111100110000" cont="0"/>
        <request index="2"  response="100011100000" foes="110111110000" cont="1"/>
        <request index="3"  response="000010000000" foes="100010000000" cont="0"/>
        <request index="4"  response="000110000111" foes="100110000111" cont="0"/>
        <request index="5"  response="011110000110" foes="111110000110" cont="1"/>
        <request index="6"  response="000000000000" foes="010000000100" cont="0"/>
        <request index="7"  response="100000100000" foes="110000111100" cont="0"/>
        <request index="8"  response="100000100111" foes="110000110111" cont="1"/>
        <request index="9"  response="000000000010" foes="000000100010" cont="0"/>
        <request index="10" response="000111000110" foes="000111100110" cont="0"/>
        <request index="11" response="000110111110" foes="000110111110" cont="1"/>
    </junction>
    <junction id="bottom0" type="dead_end" x="120.00" y="0.00" incLanes="A0bottom0_0" intLanes="" shape="120.00,0.00 116.80,0.00 120.00,0.00" fringe="outer"/>
    <junction id="bottom1" type="dead_end" x="300.00" y="0.00" incLanes="B0bottom1_0" intLanes="" shape="300.00,0.00 296.80,0.00 300.00,0.00" fringe="outer"/>
    <junction id="bottom2" type="dead_end" x="480.00" y="0.00" incLanes="C0bottom2_0" intLanes="" shape="480.00,0.00 476.80,0.00 480.00,0.00" fringe="outer"/>
    <junction id="bottom3" type="dead_end" x="660.00" y="0.00" incLanes="D0bottom3_0" intLanes="" shape="660.00,0.00 656.80,0.00 660.00,0.00" fringe="outer"/>
    <junction id="bottom4" type="dead_end" x="840.00" y="0.00" incLanes="E0bottom4_0" intLanes="" shape="840.00,0.00 836.80,0.00 840.00,0.00" fringe="outer"/>
    <junction id="left0" type="dead_end" x="0.00" y="120.00" incLanes="A0left0_0" intLanes="" shape="0.00,120.00 0.00,123.20 0.00,120.00" fringe="outer"/>
    <junction id="left1" type="dead_end" x="0.00" y="300.00" incLanes="A1left1_0" intLanes="" shape="0.00,300.00 0.00,303.20 0.00,300.00" fringe="outer"/>
    <junction id="left2" type="dead_end" x="0.00" y="480.00" incLanes="A2left2_0" intLanes="" shape="0.00,480.00 0.00,483.20 0.00,480.00" fringe="outer"/>
    <junction id="left3" type="dead_end" x="0.00" y="660.00" incLanes="A3left3_0" intLanes="" shape="0.00,660.00 0.00,663.20 0.00,660.00" fringe="outer"/>
    <junction id="left4" type="dead_end" x="0.00" y="840.00" incLanes="A4left4_0" intLanes="" shape="0.00,840.00 0.00,843.20 0.00,840.00" fringe="outer"/>
    <junction id="right0" type="dead_end" x="960.00" y="120.00" incLanes="E0right0_0" intLanes="" shape="960.00,120.00 960.00,116.80 960.00,120.00" fringe="outer"/>
    <junction id="right1" type="dead_end" x="960.00" y="300.00" incLanes="E1right1_0" intLanes="" shape="960.00,300.00 960.00,296.80 960.00,300.00" fringe="outer"/>
    <junction id="right2" type="dead_end" x="960.00" y="480.00" incLanes="E2right2_0" intLanes="" shape="960.00,480.00 960.00,476.80 960.00,480.00" fringe="outer"/>
    <junction id="right3" type="dead_end" x="960.00" y="660.00" incLanes="E3right3_0" intLanes="" shape="960.00,660.00 960.00,656.80 960.00,660.00" fringe="outer"/>
    <junction id="right4" type="dead_end" x="960.00" y="840.00" incLanes="E4right4_0" intLanes="" shape="960.00,840.00 960.00,836.80 960.00,840.00" fringe="outer"/>
    <junction id="top0" type="dead_end" x="120.00" y="960.00" incLanes="A4top0_0" intLanes="" shape="120.00,960.00 123.20,960.00 120.00,960.00" fringe="outer"/>
    <junction id="top1" type="dead_end" x="300.00" y="960.00" incLanes="B4top1_0" intLanes="" shape="300.00,960.00 303.20,960.00 300.00,960.00" fringe="outer"/>
    <junction id="top2" type="dead_end" x="480.00" y="960.00" incLanes="C4top2_0" intLanes="" shape="480.00,960.00 483.20,960.00 480.00,960.00" fringe="outer"/>
    <junction id="top3" type="dead_end" x="660.00" y="960.00" incLanes="D4top3_0" intLanes="" shape="660.00,960.00 663.20,960.00 660.00,960.00" fringe="outer"/>
    <junction id="top4" type="dead_end" x="840.00" y="960.00" incLanes="E4top4_0" intLanes="" shape="840.00,960.00 843.20,960.00 840.00,960.00" fringe="outer"/>

    <junction id=":A0_12_0" type="internal" x="119.04" y="123.20" incLanes=":A0_2_0 bottom0A0_0" intLanes=":A0_4_0 :A0_5_0 :A0_6_0 :A0_7_0 :A0_10_0 :A0_11_0"/>
    <junction id=":A0_13_0" type="internal" x="123.20" y="120.96" incLanes=":A0_5_0 left0A0_0" intLanes=":A0_1_0 :A0_2_0 :A0_7_0 :A0_8_0 :A0_9_0 :A0_10_0"/>
    <junction id=":A0_14_0" type="internal" x="120.96" y="116.80" incLanes=":A0_8_0 A1A0_0" intLanes=":A0_0_0 :A0_1_0 :A0_4_0 :A0_5_0 :A0_10_0 :A0_11_0"/>
    <junction id=":A0_15_0" type="internal" x="116.80" y="119.04" incLanes=":A0_11_0 B0A0_0" intLanes=":A0_1_0 :A0_2_0 :A0_3_0 :A0_4_0 :A0_7_0 :A0_8_0"/>
    <junction id=":A1_12_0" type="internal" x="119.04" y="303.20" incLanes=":A1_2_0 A0A1_0" intLanes=":A1_4_0 :A1_5_0 :A1_6_0 :A1_7_0 :A1_10_0 :A1_11_0"/>
    <junction id=":A1_13_0" type="internal" x="123.20" y="300.96" incLanes=":A1_5_0 left1A1_0" intLanes=":A1_1_0 :A1_2_0 :A1_7_0 :A1_8_0 :A1_9_0 :A1_10_0"/>
    <junction id=":A1_14_0" type="internal" x="120.96" y="296.80" incLanes=":A1_8_0 A2A1_0" intLanes=":A1_0_0 :A1_1_0 :A1_4_0 :A1_5_0 :A1_10_0 :A1_11_0"/>
    <junction id=":A1_15_0" type="internal" x="116.80" y="299.04" incLanes=":A1_11_0 B1A1_0" intLanes=":A1_1_0 :A1_2_0 :A1_3_0 :A1_4_0 :A1_7_0 :A1_8_0"/>
    <junction id=":A2_12_0" type="internal" x="119.04" y="483.20" incLanes=":A2_2_0 A1A2_0" intLanes=":A2_4_0 :A2_5_0 :A2_6_0 :A2_7_0 :A2_10_0 :A2_11_0"/>
    <junction id=":A2_13_0" type="internal" x="123.20" y="480.96" incLanes=":A2_5_0 left2A2_0" intLanes=":A2_1_0 :A2_2_0 :A2_7_0 :A2_8_0 :A2_9_0 :A2_10_0"/>
    <junction id=":A2_14_0" type="internal" x="120.96" y="476.80" incLanes=":A2_8_0 A3A2_0" intLanes=":A2_0_0 :A2_1_0 :A2_4_0 :A2_5_0 :A2_10_0 :A2_11_0"/>
    <junction id=":A2_15_0" type="internal" x="116.80" y="479.04" incLanes=":A2_11_0 B2A2_0" intLanes=":A2_1_0 :A2_2_0 :A2_3_0 :A2_4_0 :A2_7_0 :A2_8_0"/>
    <junction id=":A3_12_0" type="internal" x="119.04" y="663.20" incLanes=":A3_2_0 A2A3_0" intLanes=":A3_4_0 :A3_5_0 :A3_6_0 :A3_7_0 :A3_10_0 :A3_11_0"/>
    <junction id=":A3_13_0" type="internal" x="123.20" y="660.96" incLanes=":A3_5_0 left3A3_0" intLanes=":A3_1_0 :A3_2_0 :A3_7_0 :A3_8_0 :A3_9_0 :A3_10_0"/>
    <junction id=":A3_14_0" type="internal" x="120.96" y="656.80" incLanes=":A3_8_0 A4A3_0" intLanes=":A3_0_0 :A3_1_0 :A3_4_0 :A3_5_0 :A3_10_0 :A3_11_0"/>
    <junction id=":A3_15_0" type="internal" x="116.80" y="659.04" incLanes=":A3_11_0 B3A3_0" intLanes=":A3_1_0 :A3_2_0 :A3_3_0 :A3_4_0 :A3_7_0 :A3_8_0"/>
    <junction id=":A4_12_0" type="internal" x="119.04" y="843.20" incLanes=":A4_2_0 A3A4_0" intLanes=":A4_4_0 :A4_5_0 :A4_6_0 :A4_7_0 :A4_10_0 :A4_11_0"/>
    <junction id=":A4_13_0" type="internal" x="123.20" y="840.96" incLanes=":A4_5_0 left4A4_0" intLanes=":A4_1_0 :A4_2_0 :A4_7_0 :A4_8_0 :A4_9_0 :A4_10_0"/>
    <junction id=":A4_14_0" type="internal" x="120.96" y="836.80" incLanes=":A4_8_0 top0A4_0" intLanes=":A4_0_0 :A4_1_0 :A4_4_0 :A4_5_0 :A4_10_0 :A4_11_0"/>
    <junction id=":A4_15_0" type="internal" x="116.80" y="839.04" incLanes=":A4_11_0 B4A4_0" intLanes=":A4_1_0 :A4_2_0 :A4_3_0 :A4_4_0 :A4_7_0 :A4_8_0"/>
    <junction id=":B0_12_0" type="internal" x="299.04" y="123.20" incLanes=":B0_2_0 bottom1B0_0" intLanes=":B0_4_0 :B0_5_0 :B0_6_0 :B0_7_0 :B0_10_0 :B0_11_0"/>
    <junction id=":B0_13_0" type="internal" x="303.20" y="120.96" incLanes=":B0_5_0 A0B0_0" intLanes=":B0_1_0 :B0_2_0 :B0_7_0 :B0_8_0 :B0_9_0 :B0_10_0"/>
    <junction id=":B0_14_0" type="internal" x="300.96" y="116.80" incLanes=":B0_8_0 B1B0_0" intLanes=":B0_0_0 :B0_1_0 :B0_4_0 :B0_5_0 :B0_10_0 :B0_11_0"/>
    <junction id=":B0_15_0" type="internal" x="296.80" y="119.04" incLanes=":B0_11_0 C0B0_0" intLanes=":B0_1_0 :B0_2_0 :B0_3_0 :B0_4_0 :B0_7_0 :B0_8_0"/>
    <junction id=":B1_12_0" type="internal" x="299.04" y="303.20" incLanes=":B1_2_0 B0B1_0" intLanes=":B1_4_0 :B1_5_0 :B1_6_0 :B1_7_0 :B1_10_0 :B1_11_0"/>
    <junction id=":B1_13_0" type="internal" x="303.20" y="300.96" incLanes=":B1_5_0 A1B1_0" intLanes=":B1_1_0 :B1_2_0 :B1_7_0 :B1_8_0 :B1_9_0 :B1_10_0"/>
    <junction id=":B1_14_0" type="internal" x="300.96" y="296.80" incLanes=":B1_8_0 B2B1_0" intLanes=":B1_0_0 :B1_1_0 :B1_4_0 :B1_5_0 :B1_10_0 :B1_11_0"/>
    <junction id=":B1_15_0" type="internal" x="296.80" y="299.04" incLanes=":B1_11_0 C1B1_0" intLanes=":B1_1_0 :B1_2_0 :B1_3_0 :B1_4_0 :B1_7_0 :B1_8_0"/>
    <junction id=":B2_12_0" type="internal" x="299.04" y="483.20" incLanes=":B2_2_0 B1B2_0" intLanes=":B2_4_0 :B2_5_0 :B2_6_0 :B2_7_0 :B2_10_0 :B2_11_0"/>
    <junction id=":B2_13_0" type="internal" x="303.20" y="480.96" incLanes=":B2_5_0 A2B2_0" intLanes=":B2_1_0 :B2_2_0 :B2_7_0 :B2_8_0 :B2_9_0 :B2_10_0"/>
    <junction id=":B2_14_0" type="internal" x="300.96" y="476.80" incLanes=":B2_8_0 B3B2_0" intLanes=":B2_0_0 :B2_1_0 :B2_4_0 :B2_5_0 :B2_10_0 :B2_11_0"/>
    <junction id=":B2_15_0" type="internal" x="296.80" y="479.04" incLanes=":B2_11_0 C2B2_0" intLanes=":B2_1_0 :B2_2_0 :B2_3_0 :B2_4_0 :B2_7_0 :B2_8_0"/>
    <junction id=":B3_12_0" type="internal" x="299.04" y="663.20" incLanes=":B3_2_0 B2B3_0" intLanes=":B3_4_0 :B3_5_0 :B3_6_0 :B3_7_0 :B3_10_0 :B3_11_0"/>
    <junction id=":B3_13_0" type="internal" x="303.20" y="660.96" incLanes=":B3_5_0 A3B3_0" intLanes=":B3_1_0 :B3_2_0 :B3_7_0 :B3_8_0 :B3_9_0 :B3_10_0"/>
    <junction id=":B3_14_0" type="internal" x="300.96" y="656.80" incLanes=":B3_8_0 B4B3_0" intLanes=":B3_0_0 :B3_1_0 :B3_4_0 :B3_5_0 :B3_10_0 :B3_11_0"/>
    <junction id=":B3_15_0" type="internal" x="296.80" y="659.04" incLanes=":B3_11_0 C3B3_0" intLanes=":B3_1_0 :B3_2_0 :B3_3_0 :B3_4_0 :B3_7_0 :B3_8_0"/>
    <junction id=":B4_12_0" type="internal" x="299.04" y="843.20" incLanes=":B4_2_0 B3B4_0" intLanes=":B4_4_0 :B4_5_0 :B4_6_0 :B4_7_0 :B4_10_0 :B4_11_0"/>
    <junction id=":B4_13_0" type="internal" x="303.20" y="840.96" incLanes=":B4_5_0 A4B4_0" intLanes=":B4_1_0 :B4_2_0 :B4_7_0 :B4_8_0 :B4_9_0 :B4_10_0"/>
    <junction id=":B4_14_0" type="internal" x="300.96" y="836.80" incLanes=":B4_8_0 top1B4_0" intLanes=":B4_0_0 :B4_1_0 :B4_4_0 :B4_5_0 :B4_10_0 :B4_11_0"/>
    <junction id=":B4_15_0" type="internal" x="296.80" y="839.04" incLanes=":B4_11_0 C4B4_0" intLanes=":B4_1_0 :B4_2_0 :B4_3_0 :B4_4_0 :B4_7_0 :B4_8_0"/>
    <junction id=":C0_12_0" type="internal" x="479.04" y="123.20" incLanes=":C0_2_0 bottom2C0_0" intLanes=":C0_4_0 :C0_5_0 :C0_6_0 :C0_7_0 :C0_10_0 :C0_11_0"/>
    <junction id=":C0_13_0" type="internal" x="483.20" y="120.96" incLanes=":C0_5_0 B0C0_0" intLanes=":C0_1_0 :C0_2_0 :C0_7_0 :C0_8_0 :C0_9_0 :C0_10_0"/>
    <junction id=":C0_14_0" type="internal" x="480.96" y="116.80" incLanes=":C0_8_0 C1C0_0" intLanes=":C0_0_0 :C0_1_0 :C0_4_0 :C0_5_0 :C0_10_0 :C0_11_0"/>
    <junction id=":C0_15_0" type="internal" x="476.80" y="119.04" incLanes=":C0_11_0 D0C0_0" intLanes=":C0_1_0 :C0_2_0 :C0_3_0 :C0_4_0 :C0_7_0 :C0_8_0"/>
    <junction id=":C1_12_0" type="internal" x="479.04" y="303.20" incLanes=":C1_2_0 C0C1_0" intLanes=":C1_4_0 :C1_5_0 :C1_6_0 :C1_7_0 :C1_10_0 :C1_11_0"/>
    <junction id=":C1_13_0" type="internal" x="483.20" y="300.96" incLanes=":C1_5_0 B1C1_0" intLanes=":C1_1_0 :C1_2_0 :C1_7_0 :C1_8_0 :C1_9_0 :C1_10_0"/>
    <junction id=":C1_14_0" type="internal" x="480.96" y="296.80" incLanes=":C1_8_0 C2C1_0" intLanes=":C1_0_0 :C1_1_0 :C1_4_0 :C1_5_0 :C1_10_0 :C1_11_0"/>
    <junction id=":C1_15_0" type="internal" x="476.80" y="299.04" incLanes=":C1_11_0 D1C1_0" intLanes=":C1_1_0 :C1_2_0 :C1_3_0 :C1_4_0 :C1_7_0 :C1_8_0"/>
    <junction id=":C2_12_0" type="internal" x="479.04" y="483.20" incLanes=":C2_2_0 C1C2_0" intLanes=":C2_4_0 :C2_5_0 :C2_6_0 :C2_7_0 :C2_10_0 :C2_11_0"/>
    <junction id=":C2_13_0" type="internal" x="483.20" y="480.96" incLanes=":C2_5_0 B2C2_0" intLanes=":C2_1_0 :C2_2_0 :C2_7_0 :C2_8_0 :C2_9_0 :C2_10_0"/>
    <junction id=":C2_14_0" type="internal" x="480.96" y="476.80" incLanes=":C2_8_0 C3C2_0" intLanes=":C2_0_0 :C2_1_0 :C2_4_0 :C2_5_0 :C2_10_0 :C2_11_0"/>
    <junction id=":C2_15_0" type="internal" x="476.80" y="479.04" incLanes=":C2_11_0 D2C2_0" intLanes=":C2_1_0 :C2_2_0 :C2_3_0 :C2_4_0 :C2_7_0 :C2_8_0"/>
    <junction id=":C3_12_0" type="internal" x="479.04" y="663.20" incLanes=":C3_2_0 C2C3_0" intLanes=":C3_4_0 :C3_5_0 :C3_6_0 :C3_7_0 :C3_10_0 :C3_11_0"/>
    <junction id=":C3_13_0" type="internal" x="483.20" y="660.96" incLanes=":C3_5_0 B3C3_0" intLanes=":C3_1_0 :C3_2_0 :C3_7_0 :C3_8_0 :C3_9_0 :C3_10_0"/>
    <junction id=":C3_14_0" type="internal" x="480.96" y="656.80" incLanes=":C3_8_0 C4C3_0" intLanes=":C3_0_0 :C3_1_0 :C3_4_0 :C3_5_0 :C3_10_0 :C3_11_0"/>
    <junction id=":C3_15_0" type="internal" x="476.80" y="659.04" incLanes=":C3_11_0 D3C3_0" intLanes=":C3_1_0 :C3_2_0 :C3_3_0 :C3_4_0 :C3_7_0 :C3_8_0"/>
    <junction id=":C4_12_0" type="internal" x="479.04" y="843.20" incLanes=":C4_2_0 C3C4_0" intLanes=":C4_4_0 :C4_5_0 :C4_6_0 :C4_7_0 :C4_10_0 :C4_11_0"/>
    <junction id=":C4_13_0" type="internal" x="483.20" y="840.96" incLanes=":C4_5_0 B4C4_0" intLanes=":C4_1_0 :C4_2_0 :C4_7_0 :C4_8_0 :C4_9_0 :C4_10_0"/>
    <junction id=":C4_14_0" type="internal" x="480.96" y="836.80" incLanes=":C4_8_0 top2C4_0" intLanes=":C4_0_0 :C4_1_0 :C4_4_0 :C4_5_0 :C4_10_0 :C4_11_0"/>
    <junction id=":C4_15_0" type="internal" x="476.80" y="839.04" incLanes=":C4_11_0 D4C4_0" intLanes=":C4_1_0 :C4_2_0 :C4_3_0 :C4_4_0 :C4_7_0 :C4_8_0"/>
    <junction id=":D0_12_0" type="internal" x="659.04" y="123.20" incLanes=":D0_2_0 bottom3D0_0" intLanes=":D0_4_0 :D0_5_0 :D0_6_0 :D0_7_0 :D0_10_0 :D0_11_0"/>
    <junction id=":D0_13_0" type="internal" x="663.20" y="120.96" incLanes=":D0_5_0 C0D0_0" intLanes=":D0_1_0 :D0_2_0 :D0_7_0 :D0_8_0 :D0_9_0 :D0_10_0"/>
    <junction id=":D0_14_0" type="internal" x="660.96" y="116.80" incLanes=":D0_8_0 D1D0_0" intLanes=":D0_0_0 :D0_1_0 :D0_4_0 :D0_5_0 :D0_10_0 :D0_11_0"/>
    <junction id=":D0_15_0" type="internal" x="656.80" y="119.04" incLanes=":D0_11_0 E0D0_0" intLanes=":D0_1_0 :D0_2_0 :D0_3_0 :D0_4_0 :D0_7_0 :D0_8_0"/>
    <junction id=":D1_12_0" type="internal" x="659.04" y="303.20" incLanes=":D1_2_0 D0D1_0" intLanes=":D1_4_0 :D1_5_0 :D1_6_0 :D1_7_0 :D1_10_0 :D1_11_0"/>
    <junction id=":D1_13_0" type="internal" x="663.20" y="300.96" incLanes=":D1_5_0 C1D1_0" intLanes=":D1_1_0 :D1_2_0 :D1_7_0 :D1_8_0 :D1_9_0 :D1_10_0"/>
    <junction id=":D1_14_0" type="internal" x="660.96" y="296.80" incLanes=":D1_8_0 D2D1_0" intLanes=":D1_0_0 :D1_1_0 :D1_4_0 :D1_5_0 :D1_10_0 :D1_11_0"/>
    <junction id=":D1_15_0" type="internal" x="656.80" y="299.04" incLanes=":D1_11_0 E1D1_0" intLanes=":D1_1_0 :D1_2_0 :D1_3_0 :D1_4_0 :D1_7_0 :D1_8_0"/>
    <junction id=":D2_12_0" type="internal" x="659.04" y="483.20" incLanes=":D2_2_0 D1D2_0" intLanes=":D2_4_0 :D2_5_0 :D2_6_0 :D2_7_0 :D2_10_0 :D2_11_0"/>
    <junction id=":D2_13_0" type="internal" x="663.20" y="480.96" incLanes=":D2_5_0 C2D2_0" intLanes=":D2_1_0 :D2_2_0 :D2_7_0 :D2_8_0 :D2_9_0 :D2_10_0"/>
    <junction id=":D2_14_0" type="internal" x="660.96" y="476.80" incLanes=":D2_8_0 D3D2_0" intLanes=":D2_0_0 :D2_1_0 :D2_4_0 :D2_5_0 :D2_10_0 :D2_11_0"/>
    <junction id=":D2_15_0" type="internal" x="656.80" y="479.04" incLanes=":D2_11_0 E2D2_0" intLanes=":D2_1_0 :D2_2_0 :D2_3_0 :D2_4_0 :D2_7_0 :D2_8_0"/>
    <junction id=":D3_12_0" type="internal" x="659.04" y="663.20" incLanes=":D3_2_0 D2D3_0" intLanes=":D3_4_0 :D3_5_0 :D3_6_0 :D3_7_0 :D3_10_0 :D3_11_0"/>
    <junction id=":D3_13_0" type="internal" x="663.20" y="660.96" incLanes=":D3_5_0 C3D3_0" intLanes=":D3_1_0 :D3_2_0 :D3_7_0 :D3_8_0 :D3_9_0 :D3_10_0"/>
    <junction id=":D3_14_0" type="internal" x="660.96" y="656.80" incLanes=":D3_8_0 D4D3_0" intLanes=":D3_0_0 :D3_1_0 :D3_4_0 :D3_5_0 :D3_10_0 :D3_11_0"/>
    <junction id=":D3_15_0" type="internal" x="656.80" y="659.04" incLanes=":D3_11_0 E3D3_0" intLanes=":D3_1_0 :D3_2_0 :D3_3_0 :D3_4_0 :D3_7_0 :D3_8_0"/>
    <junction id=":D4_12_0" type="internal" x="659.04" y="843.20" incLanes=":D4_2_0 D3D4_0" intLanes=":D4_4_0 :D4_5_0 :D4_6_0 :D4_7_0 :D4_10_0 :D4_11_0"/>
    <junction id=":D4_13_0" type="internal" x="663.20" y="840.96" incLanes=":D4_5_0 C4D4_0" intLanes=":D4_1_0 :D4_2_0 :D4_7_0 :D4_8_0 :D4_9_0 :D4_10_0"/>
    <junction id=":D4_14_0" type="internal" x="660.96" y="836.80" incLanes=":D4_8_0 top3D4_0" intLanes=":D4_0_0 :D4_1_0 :D4_4_0 :D4_5_0 :D4_10_0 :D4_11_0"/>
    <junction id=":D4_15_0" type="internal" x="656.80" y="839.04" incLanes=":D4_11_0 E4D4_0" intLanes=":D4_1_0 :D4_2_0 :D4_3_0 :D4_4_0 :D4_7_0 :D4_8_0"/>
    <junction id=":E0_12_0" type="internal" x="839.04" y="123.20" incLanes=":E0_2_0 bottom4E0_0" intLanes=":E0_4_0 :E0_5_0 :E0_6_0 :E0_7_0 :E0_10_0 :E0_11_0"/>
    <junction id=":E0_13_0" type="internal" x="843.20" y="120.96" incLanes=":E0_5_0 D0E0_0" intLanes=":E0_1_0 :E0_2_0 :E0_7_0 :E0_8_0 :E0_9_0 :E0_10_0"/>
    <junction id=":E0_14_0" type="internal" x="840.96" y="116.80" incLanes=":E0_8_0 E1E0_0" intLanes=":E0_0_0 :E0_1_0 :E0_4_0 :E0_5_0 :E0_10_0 :E0_11_0"/>
    <junction id=":E0_15_0" type="internal" x="836.80" y="119.04" incLanes=":E0_11_0 right0E0_0" intLanes=":E0_1_0 :E0_2_0 :E0_3_0 :E0_4_0 :E0_7_0 :E0_8_0"/>
    <junction id=":E1_12_0" type="internal" x="839.04" y="303.20" incLanes=":E1_2_0 E0E1_0" intLanes=":E1_4_0 :E1_5_0 :E1_6_0 :E1_7_0 :E1_10_0 :E1_11_0"/>
    <junction id=":E1_13_0" type="internal" x="843.20" y="300.96" incLanes=":E1_5_0 D1E1_0" intLanes=":E1_1_0 :E1_2_0 :E1_7_0 :E1_8_0 :E1_9_0 :E1_10_0"/>
    <junction id=":E1_14_0" type="internal" x="840.96" y="296.80" incLanes=":E1_8_0 E2E1_0" intLanes=":E1_0_0 :E1_1_0 :E1_4_0 :E1_5_0 :E1_10_0 :E1_11_0"/>
    <junction id=":E1_15_0" type="internal" x="836.80" y="299.04" incLanes=":E1_11_0 right1E1_0" intLanes=":E1_1_0 :E1_2_0 :E1_3_0 :E1_4_0 :E1_7_0 :E1_8_0"/>
    <junction id=":E2_12_0" type="internal" x="839.04" y="483.20" incLanes=":E2_2_0 E1E2_0" intLanes=":E2_4_0 :E2_5_0 :E2_6_0 :E2_7_0 :E2_10_0 :E2_11_0"/>
    <junction id=":E2_13_0" type="internal" x="843.20" y="480.96" incLanes=":E2_5_0 D2E2_0" intLanes=":E2_1_0 :E2_2_0 :E2_7_0 :E2_8_0 :E2_9_0 :E2_10_0"/>
    <junction id=":E2_14_0" type="internal" x="840.96" y="476.80" incLanes=":E2_8_0 E3E2_0" intLanes=":E2_0_0 :E2_1_0 :E2_4_0 :E2_5_0 :E2_10_0 :E2_11_0"/>
    <junction id=":E2_15_0" type="internal" x="836.80" y="479.04" incLanes=":E2_11_0 right2E2_0" intLanes=":E2_1_0 :E2_2_0 :E2_3_0 :E2_4_0 :E2_7_0 :E2_8_0"/>
    <junction id=":E3_12_0" type="internal" x="839.04" y="663.20" incLanes=":E3_2_0 E2E3_0" intLanes=":E3_4_0 :E3_5_0 :E3_6_0 :E3_7_0 :E3_10_0 :E3_11_0"/>
    <junction id=":E3_13_0" type="internal" x="843.20" y="660.96" incLanes=":E3_5_0 D3E3_0" intLanes=":E3_1_0 :E3_2_0 :E3_7_0 :E3_8_0 :E3_9_0 :E3_10_0"/>
    <junction id=":E3_14_0" type="internal" x="840.96" y="656.80" incLanes=":E3_8_0 E4E3_0" intLanes=":E3_0_0 :E3_1_0 :E3_4_0 :E3_5_0 :E3_10_0 :E3_11_0"/>
    <junction id=":E3_15_0" type="internal" x="836.80" y="659.04" incLanes=":E3_11_0 right3E3_0" intLanes=":E3_1_0 :E3_2_0 :E3_3_0 :E3_4_0 :E3_7_0 :E3_8_0"/>
    <junction id=":E4_12_0" type="internal" x="839.04" y="843.20" incLanes=":E4_2_0 E3E4_0" intLanes=":E4_4_0 :E4_5_0 :E4_6_0 :E4_7_0 :E4_10_0 :E4_11_0"/>
    <junction id=":E4_13_0" type="internal" x="843.20" y="840.96" incLanes=":E4_5_0 D4E4_0" intLanes=":E4_1_0 :E4_2_0 :E4_7_0 :E4_8_0 :E4_9_0 :E4_10_0"/>
    <junction id=":E4_14_0" type="internal" x="840.96" y="836.80" incLanes=":E4_8_0 top4E4_0" intLanes=":E4_0_0 :E4_1_0 :E4_4_0 :E4_5_0 :E4_10_0 :E4_11_0"/>
    <junction id=":E4_15_0" type="internal" x="836.80" y="839.04" incLanes=":E4_11_0 right4E4_0" intLanes=":E4_1_0 :E4_2_0 :E4_3_0 :E4_4_0 :E4_7_0 :E4_8_0"/>

    <connection from="A0A1" to="A1B1" fromLane="0" toLane="0" via=":A1_6_0" tl="A1" linkIndex="6" dir="r" state="O"/>
    <connection from="A0A1" to="A1A2" fromLane="0" toLane="0" via=":A1_7_0" tl="A1" linkIndex="7" dir="s" state="O"/>
    <connection from="A0A1" to="A1left1" fromLane="0" toLane="0" via=":A1_8_0" tl="A1" linkIndex="8" dir="l" state="o"/>
    <connection from="A0B0" to="B0bottom1" fromLane="0" toLane="0" via=":B0_9_0" tl="B0" linkIndex="9" dir="r" state="o"/>
    <connection from="A0B0" to="B0C0" fromLane="0" toLane="0" via=":B0_10_0" tl="B0" linkIndex="10" dir="s" state="o"/>
    <connection from="A0B0" to="B0B1" fromLane="0" toLane="0" via=":B0_11_0" tl="B0" linkIndex="11" dir="l" state="o"/>
    <connection from="A1A0" to="A0left0" fromLane="0" toLane="0" via=":A0_0_0" tl="A0" linkIndex="0" dir="r" state="O"/>
    <connection from="A1A0" to="A0bottom0" fromLane="0" toLane="0" via=":A0_1_0" tl="A0" linkIndex="1" dir="s" state="O"/>
    <connection from="A1A0" to="A0B0" fromLane="0" toLane="0" via=":A0_2_0" tl="A0" linkIndex="2" dir="l" state="o"/>
    <connection from="A1A2" to="A2B2" fromLane="0" toLane="0" via=":A2_6_0" tl="A2" linkIndex="6" dir="r" state="O"/>
    <connection from="A1A2" to="A2A3" fromLane="0" toLane="0" via=":A2_7_0" tl="A2" linkIndex="7" dir="s" state="O"/>
    <connection from="A1A2" to="A2left2" fromLane="0" toLane="0" via=":A2_8_0" tl="A2" linkIndex="8" dir="l" state="o"/>
    <connection from="A1B1" to="B1B0" fromLane="0" toLane="0" via=":B1_9_0" tl="B1" linkIndex="9" dir="r" state="o"/>
    <connection from="A1B1" to="B1C1" fromLane="0" toLane="0" via=":B1_10_0" tl="B1" linkIndex="10" dir="s" state="o"/>
    <connection from="A1B1" to="B1B2" fromLane="0" toLane="0" via=":B1_11_0" tl="B1" linkIndex="11" dir="l" state="o"/>
    <connection from="A2A1" to="A1left1" fromLane="0" toLane="0" via=":A1_0_0" tl="A1" linkIndex="0" dir="r" state="O"/>
    <connection from="A2A1" to="A1A0" fromLane="0" toLane="0" via=":A1_1_0" tl="A1" linkIndex="1" dir="s" state="O"/>
    <connection from="A2A1" to="A1B1" fromLane="0" toLane="0" via=":A1_2_0" tl="A1" linkIndex="2" dir="l" state="o"/>
    <connection from="A2A3" to="A3B3" fromLane="0" toLane="0" via=":A3_6_0" tl="A3" linkIndex="6" dir="r" state="O"/>
    <connection from="A2A3" to="A3A4" fromLane="0" toLane="0" via=":A3_7_0" tl="A3" linkIndex="7" dir="s" state="O"/>
    <connection from="A2A3" to="A3left3" fromLane="0" toLane="0" via=":A3_8_0" tl="A3" linkIndex="8" dir="l" state="o"/>
    <connection from="A2B2" to="B2B1" fromLane="0" toLane="0" via=":B2_9_0" tl="B2" linkIndex="9" dir="r" state="o"/>
    <connection from="A2B2" to="B2C2" fromLane="0" toLane="0" via=":B2_10_0" tl="B2" linkIndex="10" dir="s" state="o"/>
    <connection from="A2B2" to="B2B3" fromLane="0" toLane="0" via=":B2_11_0" tl="B2" linkIndex="11" dir="l" state="o"/>
    <connection from="A3A2" to="A2left2" fromLane="0" toLane="0" via=":A2_0_0" tl="A2" linkIndex="0" dir="r" state="O"/>
    <connection from="A3A2" to="A2A1" fromLane="0" toLane="0" via=":A2_1_0" tl="A2" linkIndex="1" dir="s" state="O"/>
    <connection from="A3A2" to="A2B2" fromLane="0" toLane="0" via=":A2_2_0" tl="A2" linkIndex="2" dir="l" state="o"/>
    <connection from="A3A4" to="A4B4" fromLane="0" toLane="0" via=":A4_6_0" tl="A4" linkIndex="6" dir="r" state="O"/>
    <connection from="A3A4" to="A4top0" fromLane="0" toLane="0" via=":A4_7_0" tl="A4" linkIndex="7" dir="s" state="O"/>
    <connection from="A3A4" to="A4left4" fromLane="0" toLane="0" via=":A4_8_0" tl="A4" linkIndex="8" dir="l" state="o"/>
    <connection from="A3B3" to="B3B2" fromLane="0" toLane="0" via=":B3_9_0" tl="B3" linkIndex="9" dir="r" state="o"/>
    <connection from="A3B3" to="B3C3" fromLane="0" toLane="0" via=":B3_10_0" tl="B3" linkIndex="10" dir="s" state="o"/>
    <connection from="A3B3" to="B3B4" fromLane="0" toLane="0" via=":B3_11_0" tl="B3" linkIndex="11" dir="l" state="o"/>
    <connection from="A4A3" to="A3left3" fromLane="0" toLane="0" via=":A3_0_0" tl="A3" linkIndex="0" dir="r" state="O"/>
    <connection from="A4A3" to="A3A2" fromLane="0" toLane="0" via=":A3_1_0" tl="A3" linkIndex="1" dir="s" state="O"/>
    <connection from="A4A3" to="A3B3" fromLane="0" toLane="0" via=":A3_2_0" tl="A3" linkIndex="2" dir="l" state="o"/>
    <connection from="A4B4" to="B4B3" fromLane="0" toLane="0" via=":B4_9_0" tl="B4" linkIndex="9" dir="r" state="o"/>
    <connection from="A4B4" to="B4C4" fromLane="0" toLane="0" via=":B4_10_0" tl="B4" linkIndex="10" dir="s" state="o"/>
    <connection from="A4B4" to="B4top1" fromLane="0" toLane="0" via=":B4_11_0" tl="B4" linkIndex="11" dir="l" state="o"/>
    <connection from="B0A0" to="A0A1" fromLane="0" toLane="0" via=":A0_3_0" tl="A0" linkIndex="3" dir="r" state="o"/>
    <connection from="B0A0" to="A0left0" fromLane="0" toLane="0" via=":A0_4_0" tl="A0" linkIndex="4" dir="s" state="o"/>
    <connection from="B0A0" to="A0bottom0" fromLane="0" toLane="0" via=":A0_5_0" tl="A0" linkIndex="5" dir="l" state="o"/>
    <connection from="B0B1" to="B1C1" fromLane="0" toLane="0" via=":B1_6_0" tl="B1" linkIndex="6" dir="r" state="O"/>
    <connection from="B0B1" to="B1B2" fromLane="0" toLane="0" via=":B1_7_0" tl="B1" linkIndex="7" dir="s" state="O"/>
    <connection from="B0B1" to="B1A1" fromLane="0" toLane="0" via=":B1_8_0" tl="B1" linkIndex="8" dir="l" state="o"/>
    <connection from="B0C0" to="C0bottom2" fromLane="0" toLane="0" via=":C0_9_0" tl="C0" linkIndex="9" dir="r" state="o"/>
    <connection from="B0C0" to="C0D0" fromLane="0" toLane="0" via=":C0_10_0" tl="C0" linkIndex="10" dir="s" state="o"/>
    <connection from="B0C0" to="C0C1" fromLane="0" toLane="0" via=":C0_11_0" tl="C0" linkIndex="11" dir="l" state="o"/>
    <connection from="B1A1" to="A1A2" fromLane="0" toLane="0" via=":A1_3_0" tl="A1" linkIndex="3" dir="r" state="o"/>
    <connection from="B1A1" to="A1left1" fromLane="0" toLane="0" via=":A1_4_0" tl="A1" linkIndex="4" dir="s" state="o"/>
    <connection from="B1A1" to="A1A0" fromLane="0" toLane="0" via=":A1_5_0" tl="A1" linkIndex="5" dir="l" state="o"/>
    <connection from="B1B0" to="B0A0" fromLane="0" toLane="0" via=":B0_0_0" tl="B0" linkIndex="0" dir="r" state="O"/>
    <connection from="B1B0" to="B0bottom1" fromLane="0" toLane="0" via=":B0_1_0" tl="B0" linkIndex="1" dir="s" state="O"/>
    <connection from="B1B0" to="B0C0" fromLane="0" toLane="0" via=":B0_2_0" tl="B0" linkIndex="2" dir="l" state="o"/>
    <connection from="B1B2" to="B2C2" fromLane="0" toLane="0" via=":B2_6_0" tl="B2" linkIndex="6" dir="r" state="O"/>
    <connection from="B1B2" to="B2B3" fromLane="0" toLane="0" via=":B2_7_0" tl="B2" linkIndex="7" dir="s" state="O"/>
    <connection from="B1B2" to="B2A2" fromLane="0" toLane="0" via=":B2_8_0" tl="B2" linkIndex="8" dir="l" state="o"/>
    <connection from="B1C1" to="C1C0" fromLane="0" toLane="0" via=":C1_9_0" tl="C1" linkIndex="9" dir="r" state="o"/>
    <connection from="B1C1" to="C1D1" fromLane="0" toLane="0" via=":C1_10_0" tl="C1" linkIndex="10" dir="s" state="o"/>
    <connection from="B1C1" to="C1C2" fromLane="0" toLane="0" via=":C1_11_0" tl="C1" linkIndex="11" dir="l" state="o"/>
    <connection from="B2A2" to="A2A3" fromLane="0" toLane="0" via=":A2_3_0" tl="A2" linkIndex="3" dir="r" state="o"/>
    <connection from="B2A2" to="A2left2" fromLane="0" toLane="0" via=":A2_4_0" tl="A2" linkIndex="4" dir="s" state="o"/>
    <connection from="B2A2" to="A2A1" fromLane="0" toLane="0" via=":A2_5_0" tl="A2" linkIndex="5" dir="l" state="o"/>
    <connection from="B2B1" to="B1A1" fromLane="0" toLane="0" via=":B1_0_0" tl="B1" linkIndex="0" dir="r" state="O"/>
    <connection from="B2B1" to="B1B0" fromLane="0" toLane="0" via=":B1_1_0" tl="B1" linkIndex="1" dir="s" state="O"/>
    <connection from="B2B1" to="B1C1" fromLane="0" toLane="0" via=":B1_2_0" tl="B1" linkIndex="2" dir="l" state="o"/>
    <connection from="B2B3" to="B3C3" fromLane="0" toLane="0" via=":B3_6_0" tl="B3" linkIndex="6" dir="r" state="O"/>
    <connection from="B2B3" to="B3B4" fromLane="0" toLane="0" via=":B3_7_0" tl="B3" linkIndex="7" dir="s" state="O"/>
    <connection from="B2B3" to="B3A3" fromLane="0" toLane="0" via=":B3_8_0" tl="B3" linkIndex="8" dir="l" state="o"/>
    <connection from="B2C2" to="C2C1" fromLane="0" toLane="0" via=":C2_9_0" tl="C2" linkIndex="9" dir="r" state="o"/>
    <connection from="B2C2" to="C2D2" fromLane="0" toLane="0" via=":C2_10_0" tl="C2" linkIndex="10" dir="s" state="o"/>
    <connection from="B2C2" to="C2C3" fromLane="0" toLane="0" via=":C2_11_0" tl="C2" linkIndex="11" dir="l" state="o"/>
    <connection from="B3A3" to="A3A4" fromLane="0" toLane="0" via=":A3_3_0" tl="A3" linkIndex="3" dir="r" state="o"/>
    <connection from="B3A3" to="A3left3" fromLane="0" toLane="0" via=":A3_4_0" tl="A3" linkIndex="4" dir="s" state="o"/>
    <connection from="B3A3" to="A3A2" fromLane="0" toLane="0" via=":A3_5_0" tl="A3" linkIndex="5" dir="l" state="o"/>
    <connection from="B3B2" to="B2A2" fromLane="0" toLane="0" via=":B2_0_0" tl="B2" linkIndex="0" dir="r" state="O"/>
    <connection from="B3B2" to="B2B1" fromLane="0" toLane="0" via=":B2_1_0" tl="B2" linkIndex="1" dir="s" state="O"/>
    <connection from="B3B2" to="B2C2" fromLane="0" toLane="0" via=":B2_2_0" tl="B2" linkIndex="2" dir="l" state="o"/>
    <connection from="B3B4" to="B4C4" fromLane="0" toLane="0" via=":B4_6_0" tl="B4" linkIndex="6" dir="r" state="O"/>
    <connection from="B3B4" to="B4top1" fromLane="0" toLane="0" via=":B4_7_0" tl="B4" linkIndex="7" dir="s" state="O"/>
    <connection from="B3B4" to="B4A4" fromLane="0" toLane="0" via=":B4_8_0" tl="B4" linkIndex="8" dir="l" state="o"/>
    <connection from="B3C3" to="C3C2" fromLane="0" toLane="0" via=":C3_9_0" tl="C3" linkIndex="9" dir="r" state="o"/>
    <connection from="B3C3" to="C3D3" fromLane="0" toLane="0" via=":C3_10_0" tl="C3" linkIndex="10" dir="s" state="o"/>
    <connection from="B3C3" to="C3C4" fromLane="0" toLane="0" via=":C3_11_0" tl="C3" linkIndex="11" dir="l" state="o"/>
    <connection from="B4A4" to="A4top0" fromLane="0" toLane="0" via=":A4_3_0" tl="A4" linkIndex="3" dir="r" state="o"/>
    <connection from="B4A4" to="A4left4" fromLane="0" toLane="0" via=":A4_4_0" tl="A4" linkIndex="4" dir="s" state="o"/>
    <connection from="B4A4" to="A4A3" fromLane="0" toLane="0" via=":A4_5_0" tl="A4" linkIndex="5" dir="l" state="o"/>
    <connection from="B4B3" to="B3A3" fromLane="0" toLane="0" via=":B3_0_0" tl="B3" linkIndex="0" dir="r" state="O"/>
    <connection from="B4B3" to="B3B2" fromLane="0" toLane="0" via=":B3_1_0" tl="B3" linkIndex="1" dir="s" state="O"/>
    <connection from="B4B3" to="B3C3" fromLane="0" toLane="0" via=":B3_2_0" tl="B3" linkIndex="2" dir="l" state="o"/>
    <connection from="B4C4" to="C4C3" fromLane="0" toLane="0" via=":C4_9_0" tl="C4" linkIndex="9" dir="r" state="o"/>
    <connection from="B4C4" to="C4D4" fromLane="0" toLane="0" via=":C4_10_0" tl="C4" linkIndex="10" dir="s" state="o"/>
    <connection from="B4C4" to="C4top2" fromLane="0" toLane="0" via=":C4_11_0" tl="C4" linkIndex="11" dir="l" state="o"/>
    <connection from="C0B0" to="B0B1" fromLane="0" toLane="0" via=":B0_3_0" tl="B0" linkIndex="3" dir="r" state="o"/>
    <connection from="C0B0" to="B0A0" fromLane="0" toLane="0" via=":B0_4_0" tl="B0" linkIndex="4" dir="s" state="o"/>
    <connection from="C0B0" to="B0bottom1" fromLane="0" toLane="0" via=":B0_5_0" tl="B0" linkIndex="5" dir="l" state="o"/>
    <connection from="C0C1" to="C1D1" fromLane="0" toLane="0" via=":C1_6_0" tl="C1" linkIndex="6" dir="r" state="O"/>
    <connection from="C0C1" to="C1C2" fromLane="0" toLane="0" via=":C1_7_0" tl="C1" linkIndex="7" dir="s" state="O"/>
    <connection from="C0C1" to="C1B1" fromLane="0" toLane="0" via=":C1_8_0" tl="C1" linkIndex="8" dir="l" state="o"/>
    <connection from="C0D0" to="D0bottom3" fromLane="0" toLane="0" via=":D0_9_0" tl="D0" linkIndex="9" dir="r" state="o"/>
    <connection from="C0D0" to="D0E0" fromLane="0" toLane="0" via=":D0_10_0" tl="D0" linkIndex="10" dir="s" state="o"/>
    <connection from="C0D0" to="D0D1" fromLane="0" toLane="0" via=":D0_11_0" tl="D0" linkIndex="11" dir="l" state="o"/>
    <connection from="C1B1" to="B1B2" fromLane="0" toLane="0" via=":B1_3_0" tl="B1" linkIndex="3" dir="r" state="o"/>
    <connection from="C1B1" to="B1A1" fromLane="0" toLane="0" via=":B1_4_0" tl="B1" linkIndex="4" dir="s" state="o"/>
    <connection from="C1B1" to="B1B0" fromLane="0" toLane="0" via=":B1_5_0" tl="B1" linkIndex="5" dir="l" state="o"/>
    <connection from="C1C0" to="C0B0" fromLane="0" toLane="0" via=":C0_0_0" tl="C0" linkIndex="0" dir="r" state="O"/>
    <connection from="C1C0" to="C0bottom2" fromLane="0" toLane="0" via=":C0_1_0" tl="C0" linkIndex="1" dir="s" state="O"/>
    <connection from="C1C0" to="C0D0" fromLane="0" toLane="0" via=":C0_2_0" tl="C0" linkIndex="2" dir="l" state="o"/>
    <connection from="C1C2" to="C2D2" fromLane="0" toLane="0" via=":C2_6_0" tl="C2" linkIndex="6" dir="r" state="O"/>
    <connection from="C1C2" to="C2C3" fromLane="0" toLane="0" via=":C2_7_0" tl="C2" linkIndex="7" dir="s" state="O"/>
    <connection from="C1C2" to="C2B2" fromLane="0" toLane="0" via=":C2_8_0" tl="C2" linkIndex="8" dir="l" state="o"/>
    <connection from="C1D1" to="D1D0" fromLane="0" toLane="0" via=":D1_9_0" tl="D1" linkIndex="9" dir="r" state="o"/>
    <connection from="C1D1" to="D1E1" fromLane="0" toLane="0" via=":D1_10_0" tl="D1" linkIndex="10" dir="s" state="o"/>
    <connection from="C1D1" to="D1D2" fromLane="0" toLane="0" via=":D1_11_0" tl="D1" linkIndex="11" dir="l" state="o"/>
    <connection from="C2B2" to="B2B3" fromLane="0" toLane="0" via=":B2_3_0" tl="B2" linkIndex="3" dir="r" state="o"/>
    <connection from="C2B2" to="B2A2" fromLane="0" toLane="0" via=":B2_4_0" tl="B2" linkIndex="4" dir="s" state="o"/>
    <connection from="C2B2" to="B2B1" fromLane="0" toLane="0" via=":B2_5_0" tl="B2" linkIndex="5" dir="l" state="o"/>
    <connection from="C2C1" to="C1B1" fromLane="0" toLane="0" via=":C1_0_0" tl="C1" linkIndex="0" dir="r" state="O"/>
    <connection from="C2C1" to="C1C0" fromLane="0" toLane="0" via=":C1_1_0" tl="C1" linkIndex="1" dir="s" state="O"/>
    <connection from="C2C1" to="C1D1" fromLane="0" toLane="0" via=":C1_2_0" tl="C1" linkIndex="2" dir="l" state="o"/>
    <connection from="C2C3" to="C3D3" fromLane="0" toLane="0" via=":C3_6_0" tl="C3" linkIndex="6" dir="r" state="O"/>
    <connection from="C2C3" to="C3C4" fromLane="0" toLane="0" via=":C3_7_0" tl="C3" linkIndex="7" dir="s" state="O"/>
    <connection from="C2C3" to="C3B3" fromLane="0" toLane="0" via=":C3_8_0" tl="C3" linkIndex="8" dir="l" state="o"/>
    <connection from="C2D2" to="D2D1" fromLane="0" toLane="0" via=":D2_9_0" tl="D2" linkIndex="9" dir="r" state="o"/>
    <connection from="C2D2" to="D2E2" fromLane="0" toLane="0" via=":D2_10_0" tl="D2" linkIndex="10" dir="s" state="o"/>
    <connection from="C2D2" to="D2D3" fromLane="0" toLane="0" via=":D2_11_0" tl="D2" linkIndex="11" dir="l" state="o"/>
    <connection from="C3B3" to="B3B4" fromLane="0" toLane="0" via=":B3_3_0" tl="B3" linkIndex="3" dir="r" state="o"/>
    <connection from="C3B3" to="B3A3" fromLane="0" toLane="0" via=":B3_4_0" tl="B3" linkIndex="4" dir="s" state="o"/>
    <connection from="C3B3" to="B3B2" fromLane="0" toLane="0" via=":B3_5_0" tl="B3" linkIndex="5" dir="l" state="o"/>
    <connection from="C3C2" to="C2B2" fromLane="0" toLane="0" via=":C2_0_0" tl="C2" linkIndex="0" dir="r" state="O"/>
    <connection from="C3C2" to="C2C1" fromLane="0" toLane="0" via=":C2_1_0" tl="C2" linkIndex="1" dir="s" state="O"/>
    <connection from="C3C2" to="C2D2" fromLane="0" toLane="0" via=":C2_2_0" tl="C2" linkIndex="2" dir="l" state="o"/>
    <connection from="C3C4" to="C4D4" fromLane="0" toLane="0" via=":C4_6_0" tl="C4" linkIndex="6" dir="r" state="O"/>
    <connection from="C3C4" to="C4top2" fromLane="0" toLane="0" via=":C4_7_0" tl="C4" linkIndex="7" dir="s" state="O"/>
    <connection from="C3C4" to="C4B4" fromLane="0" toLane="0" via=":C4_8_0" tl="C4" linkIndex="8" dir="l" state="o"/>
    <connection from="C3D3" to="D3D2" fromLane="0" toLane="0" via=":D3_9_0" tl="D3" linkIndex="9" dir="r" state="o"/>
    <connection from="C3D3" to="D3E3" fromLane="0" toLane="0" via=":D3_10_0" tl="D3" linkIndex="10" dir="s" state="o"/>
    <connection from="C3D3" to="D3D4" fromLane="0" toLane="0" via=":D3_11_0" tl="D3" linkIndex="11" dir="l" state="o"/>
    <connection from="C4B4" to="B4top1" fromLane="0" toLane="0" via=":B4_3_0" tl="B4" linkIndex="3" dir="r" state="o"/>
    <connection from="C4B4" to="B4A4" fromLane="0" toLane="0" via=":B4_4_0" tl="B4" linkIndex="4" dir="s" state="o"/>
    <connection from="C4B4" to="B4B3" fromLane="0" toLane="0" via=":B4_5_0" tl="B4" linkIndex="5" dir="l" state="o"/>
    <connection from="C4C3" to="C3B3" fromLane="0" toLane="0" via=":C3_0_0" tl="C3" linkIndex="0" dir="r" state="O"/>
    <connection from="C4C3" to="C3C2" fromLane="0" toLane="0" via=":C3_1_0" tl="C3" linkIndex="1" dir="s" state="O"/>
    <connection from="C4C3" to="C3D3" fromLane="0" toLane="0" via=":C3_2_0" tl="C3" linkIndex="2" dir="l" state="o"/>
    <connection from="C4D4" to="D4D3" fromLane="0" toLane="0" via=":D4_9_0" tl="D4" linkIndex="9" dir="r" state="o"/>
    <connection from="C4D4" to="D4E4" fromLane="0" toLane="0" via=":D4_10_0" tl="D4" linkIndex="10" dir="s" state="o"/>
    <connection from="C4D4" to="D4top3" fromLane="0" toLane="0" via=":D4_11_0" tl="D4" linkIndex="11" dir="l" state="o"/>
    <connection from="D0C0" to="C0C1" fromLane="0" toLane="0" via=":C0_3_0" tl="C0" linkIndex="3" dir="r" state="o"/>
    <connection from="D0C0" to="C0B0" fromLane="0" toLane="0" via=":C0_4_0" tl="C0" linkIndex="4" dir="s" state="o"/>
    <connection from="D0C0" to="C0bottom2" fromLane="0" toLane="0" via=":C0_5_0" tl="C0" linkIndex="5" dir="l" state="o"/>
    <connection from="D0D1" to="D1E1" fromLane="0" toLane="0" via=":D1_6_0" tl="D1" linkIndex="6" dir="r" state="O"/>
    <connection from="D0D1" to="D1D2" fromLane="0" toLane="0" via=":D1_7_0" tl="D1" linkIndex="7" dir="s" state="O"/>
    <connection from="D0D1" to="D1C1" fromLane="0" toLane="0" via=":D1_8_0" tl="D1" linkIndex="8" dir="l" state="o"/>
    <connection from="D0E0" to="E0bottom4" fromLane="0" toLane="0" via=":E0_9_0" tl="E0" linkIndex="9" dir="r" state="o"/>
    <connection from="D0E0" to="E0right0" fromLane="0" toLane="0" via=":E0_10_0" tl="E0" linkIndex="10" dir="s" state="o"/>
    <connection from="D0E0" to="E0E1" fromLane="0" toLane="0" via=":E0_11_0" tl="E0" linkIndex="11" dir="l" state="o"/>
    <connection from="D1C1" to="C1C2" fromLane="0" toLane="0" via=":C1_3_0" tl="C1" linkIndex="3" dir="r" state="o"/>
    <connection from="D1C1" to="C1B1" fromLane="0" toLane="0" via=":C1_4_0" tl="C1" linkIndex="4" dir="s" state="o"/>
    <connection from="D1C1" to="C1C0" fromLane="0" toLane="0" via=":C1_5_0" tl="C1" linkIndex="5" dir="l" state="o"/>
    <connection from="D1D0" to="D0C0" fromLane="0" toLane="0" via=":D0_0_0" tl="D0" linkIndex="0" dir="r" state="O"/>
    <connection from="D1D0" to="D0bottom3" fromLane="0" toLane="0" via=":D0_1_0" tl="D0" linkIndex="1" dir="s" state="O"/>
    <connection from="D1D0" to="D0E0" fromLane="0" toLane="0" via=":D0_2_0" tl="D0" linkIndex="2" dir="l" state="o"/>
    <connection from="D1D2" to="D2E2" fromLane="0" toLane="0" via=":D2_6_0" tl="D2" linkIndex="6" dir="r" state="O"/>
    <connection from="D1D2" to="D2D3" fromLane="0" toLane="0" via=":D2_7_0" tl="D2" linkIndex="7" dir="s" state="O"/>
    <connection from="D1D2" to="D2C2" fromLane="0" toLane="0" via=":D2_8_0" tl="D2" linkIndex="8" dir="l" state="o"/>
    <connection from="D1E1" to="E1E0" fromLane="0" toLane="0" via=":E1_9_0" tl="E1" linkIndex="9" dir="r" state="o"/>
    <connection from="D1E1" to="E1right1" fromLane="0" toLane="0" via=":E1_10_0" tl="E1" linkIndex="10" dir="s" state="o"/>
    <connection from="D1E1" to="E1E2" fromLane="0" toLane="0" via=":E1_11_0" tl="E1" linkIndex="11" dir="l" state="o"/>
    <connection from="D2C2" to="C2C3" fromLane="0" toLane="0" via=":C2_3_0" tl="C2" linkIndex="3" dir="r" state="o"/>
    <connection from="D2C2" to="C2B2" fromLane="0" toLane="0" via=":C2_4_0" tl="C2" linkIndex="4" dir="s" state="o"/>
    <connection from="D2C2" to="C2C1" fromLane="0" toLane="0" via=":C2_5_0" tl="C2" linkIndex="5" dir="l" state="o"/>
    <connection from="D2D1" to="D1C1" fromLane="0" toLane="0" via=":D1_0_0" tl="D1" linkIndex="0" dir="r" state="O"/>
    <connection from="D2D1" to="D1D0" fromLane="0" toLane="0" via=":D1_1_0" tl="D1" linkIndex="1" dir="s" state="O"/>
    <connection from="D2D1" to="D1E1" fromLane="0" toLane="0" via=":D1_2_0" tl="D1" linkIndex="2" dir="l" state="o"/>
    <connection from="D2D3" to="D3E3" fromLane="0" toLane="0" via=":D3_6_0" tl="D3" linkIndex="6" dir="r" state="O"/>
    <connection from="D2D3" to="D3D4" fromLane="0" toLane="0" via=":D3_7_0" tl="D3" linkIndex="7" dir="s" state="O"/>
    <connection from="D2D3" to="D3C3" fromLane="0" toLane="0" via=":D3_8_0" tl="D3" linkIndex="8" dir="l" state="o"/>
    <connection from="D2E2" to="E2E1" fromLane="0" toLane="0" via=":E2_9_0" tl="E2" linkIndex="9" dir="r" state="o"/>
    <connection from="D2E2" to="E2right2" fromLane="0" toLane="0" via=":E2_10_0" tl="E2" linkIndex="10" dir="s" state="o"/>
    <connection from="D2E2" to="E2E3" fromLane="0" toLane="0" via=":E2_11_0" tl="E2" linkIndex="11" dir="l" state="o"/>
    <connection from="D3C3" to="C3C4" fromLane="0" toLane="0" via=":C3_3_0" tl="C3" linkIndex="3" dir="r" state="o"/>
    <connection from="D3C3" to="C3B3" fromLane="0" toLane="0" via=":C3_4_0" tl="C3" linkIndex="4" dir="s" state="o"/>
    <connection from="D3C3" to="C3C2" fromLane="0" toLane="0" via=":C3_5_0" tl="C3" linkIndex="5" dir="l" state="o"/>
    <connection from="D3D2" to="D2C2" fromLane="0" toLane="0" via=":D2_0_0" tl="D2" linkIndex="0" dir="r" state="O"/>
    <connection from="D3D2" to="D2D1" fromLane="0" toLane="0" via=":D2_1_0" tl="D2" linkIndex="1" dir="s" state="O"/>
    <connection from="D3D2" to="D2E2" fromLane="0" toLane="0" via=":D2_2_0" tl="D2" linkIndex="2" dir="l" state="o"/>
    <connection from="D3D4" to="D4E4" fromLane="0" toLane="0" via=":D4_6_0" tl="D4" linkIndex="6" dir="r" state="O"/>
    <connection from="D3D4" to="D4top3" fromLane="0" toLane="0" via=":D4_7_0" tl="D4" linkIndex="7" dir="s" state="O"/>
    <connection from="D3D4" to="D4C4" fromLane="0" toLane="0" via=":D4_8_0" tl="D4" linkIndex="8" dir="l" state="o"/>
    <connection from="D3E3" to="E3E2" fromLane="0" toLane="0" via=":E3_9_0" tl="E3" linkIndex="9" dir="r" state="o"/>
    <connection from="D3E3" to="E3right3" fromLane="0" toLane="0" via=":E3_10_0" tl="E3" linkIndex="10" dir="s" state="o"/>
    <connection from="D3E3" to="E3E4" fromLane="0" toLane="0" via=":E3_11_0" tl="E3" linkIndex="11" dir="l" state="o"/>
    <connection from="D4C4" to="C4top2" fromLane="0" toLane="0" via=":C4_3_0" tl="C4" linkIndex="3" dir="r" state="o"/>
    <connection from="D4C4" to="C4B4" fromLane="0" toLane="0" via=":C4_4_0" tl="C4" linkIndex="4" dir="s" state="o"/>
    <connection from="D4C4" to="C4C3" fromLane="0" toLane="0" via=":C4_5_0" tl="C4" linkIndex="5" dir="l" state="o"/>
    <connection from="D4D3" to="D3C3" fromLane="0" toLane="0" via=":D3_0_0" tl="D3" linkIndex="0" dir="r" state="O"/>
    <connection from="D4D3" to="D3D2" fromLane="0" toLane="0" via=":D3_1_0" tl="D3" linkIndex="1" dir="s" state="O"/>
    <connection from="D4D3" to="D3E3" fromLane="0" toLane="0" via=":D3_2_0" tl="D3" linkIndex="2" dir="l" state="o"/>
    <connection from="D4E4" to="E4E3" fromLane="0" toLane="0" via=":E4_9_0" tl="E4" linkIndex="9" dir="r" state="o"/>
    <connection from="D4E4" to="E4right4" fromLane="0" toLane="0" via=":E4_10_0" tl="E4" linkIndex="10" dir="s" state="o"/>
    <connection from="D4E4" to="E4top4" fromLane="0" toLane="0" via=":E4_11_0" tl="E4" linkIndex="11" dir="l" state="o"/>
    <connection from="E0D0" to="D0D1" fromLane="0" toLane="0" via=":D0_3_0" tl="D0" linkIndex="3" dir="r" state="o"/>
    <connection from="E0D0" to="D0C0" fromLane="0" toLane="0" via=":D0_4_0" tl="D0" linkIndex="4" dir="s" state="o"/>
    <connection from="E0D0" to="D0bottom3" fromLane="0" toLane="0" via=":D0_5_0" tl="D0" linkIndex="5" dir="l" state="o"/>
    <connection from="E0E1" to="E1right1" fromLane="0" toLane="0" via=":E1_6_0" tl="E1" linkIndex="6" dir="r" state="O"/>
    <connection from="E0E1" to="E1E2" fromLane="0" toLane="0" via=":E1_7_0" tl="E1" linkIndex="7" dir="s" state="O"/>
    <connection from="E0E1" to="E1D1" fromLane="0" toLane="0" via=":E1_8_0" tl="E1" linkIndex="8" dir="l" state="o"/>
    <connection from="E1D1" to="D1D2" fromLane="0" toLane="0" via=":D1_3_0" tl="D1" linkIndex="3" dir="r" state="o"/>
    <connection from="E1D1" to="D1C1" fromLane="0" toLane="0" via=":D1_4_0" tl="D1" linkIndex="4" dir="s" state="o"/>
    <connection from="E1D1" to="D1D0" fromLane="0" toLane="0" via=":D1_5_0" tl="D1" linkIndex="5" dir="l" state="o"/>
    <connection from="E1E0" to="E0D0" fromLane="0" toLane="0" via=":E0_0_0" tl="E0" linkIndex="0" dir="r" state="O"/>
    <connection from="E1E0" to="E0bottom4" fromLane="0" toLane="0" via=":E0_1_0" tl="E0" linkIndex="1" dir="s" state="O"/>
    <connection from="E1E0" to="E0right0" fromLane="0" toLane="0" via=":E0_2_0" tl="E0" linkIndex="2" dir="l" state="o"/>
    <connection from="E1E2" to="E2right2" fromLane="0" toLane="0" via=":E2_6_0" tl="E2" linkIndex="6" dir="r" state="O"/>
    <connection from="E1E2" to="E2E3" fromLane="0" toLane="0" via=":E2_7_0" tl="E2" linkIndex="7" dir="s" state="O"/>
    <connection from="E1E2" to="E2D2" fromLane="0" toLane="0" via=":E2_8_0" tl="E2" linkIndex="8" dir="l" state="o"/>
    <connection from="E2D2" to="D2D3" fromLane="0" toLane="0" via=":D2_3_0" tl="D2" linkIndex="3" dir="r" state="o"/>
    <connection from="E2D2" to="D2C2" fromLane="0" toLane="0" via=":D2_4_0" tl="D2" linkIndex="4" dir="s" state="o"/>
    <connection from="E2D2" to="D2D1" fromLane="0" toLane="0" via=":D2_5_0" tl="D2" linkIndex="5" dir="l" state="o"/>
    <connection from="E2E1" to="E1D1" fromLane="0" toLane="0" via=":E1_0_0" tl="E1" linkIndex="0" dir="r" state="O"/>
    <connection from="E2E1" to="E1E0" fromLane="0" toLane="0" via=":E1_1_0" tl="E1" linkIndex="1" dir="s" state="O"/>
    <connection from="E2E1" to="E1right1" fromLane="0" toLane="0" via=":E1_2_0" tl="E1" linkIndex="2" dir="l" state="o"/>
    <connection from="E2E3" to="E3right3" fromLane="0" toLane="0" via=":E3_6_0" tl="E3" linkIndex="6" dir="r" state="O"/>
    <connection from="E2E3" to="E3E4" fromLane="0" toLane="0" via=":E3_7_0" tl="E3" linkIndex="7" dir="s" state="O"/>
    <connection from="E2E3" to="E3D3" fromLane="0" toLane="0" via=":E3_8_0" tl="E3" linkIndex="8" dir="l" state="o"/>
    <connection from="E3D3" to="D3D4" fromLane="0" toLane="0" via=":D3_3_0" tl="D3" linkIndex="3" dir="r" state="o"/>
    <connection from="E3D3" to="D3C3" fromLane="0" toLane="0" via=":D3_4_0" tl="D3" linkIndex="4" dir="s" state="o"/>
    <connection from="E3D3" to="D3D2" fromLane="0" toLane="0" via=":D3_5_0" tl="D3" linkIndex="5" dir="l" state="o"/>
    <connection from="E3E2" to="E2D2" fromLane="0" toLane="0" via=":E2_0_0" tl="E2" linkIndex="0" dir="r" state="O"/>
    <connection from="E3E2" to="E2E1" fromLane="0" toLane="0" via=":E2_1_0" tl="E2" linkIndex="1" dir="s" state="O"/>
    <connection from="E3E2" to="E2right2" fromLane="0" toLane="0" via=":E2_2_0" tl="E2" linkIndex="2" dir="l" state="o"/>
    <connection from="E3E4" to="E4right4" fromLane="0" toLane="0" via=":E4_6_0" tl="E4" linkIndex="6" dir="r" state="O"/>
    <connection from="E3E4" to="E4top4" fromLane="0" toLane="0" via=":E4_7_0" tl="E4" linkIndex="7" dir="s" state="O"/>
    <connection from="E3E4" to="E4D4" fromLane="0" toLane="0" via=":E4_8_0" tl="E4" linkIndex="8" dir="l" state="o"/>
    <connection from="E4D4" to="D4top3" fromLane="0" toLane="0" via=":D4_3_0" tl="D4" linkIndex="3" dir="r" state="o"/>
    <connection from="E4D4" to="D4C4" fromLane="0" toLane="0" via=":D4_4_0" tl="D4" linkIndex="4" dir="s" state="o"/>
    <connection from="E4D4" to="D4D3" fromLane="0" toLane="0" via=":D4_5_0" tl="D4" linkIndex="5" dir="l" state="o"/>
    <connection from="E4E3" to="E3D3" fromLane="0" toLane="0" via=":E3_0_0" tl="E3" linkIndex="0" dir="r" state="O"/>
    <connection from="E4E3" to="E3E2" fromLane="0" toLane="0" via=":E3_1_0" tl="E3" linkIndex="1" dir="s" state="O"/>
    <connection from="E4E3" to="E3right3" fromLane="0" toLane="0" via=":E3_2_0" tl="E3" linkIndex="2" dir="l" state="o"/>
    <connection from="bottom0A0" to="A0B0" fromLane="0" toLane="0" via=":A0_6_0" tl="A0" linkIndex="6" dir="r" state="O"/>
    <connection from="bottom0A0" to="A0A1" fromLane="0" toLane="0" via=":A0_7_0" tl="A0" linkIndex="7" dir="s" state="O"/>
    <connection from="bottom0A0" to="A0left0" fromLane="0" toLane="0" via=":A0_8_0" tl="A0" linkIndex="8" dir="l" state="o"/>
    <connection from="bottom1B0" to="B0C0" fromLane="0" toLane="0" via=":B0_6_0" tl="B0" linkIndex="6" dir="r" state="O"/>
    <connection from="bottom1B0" to="B0B1" fromLane="0" toLane="0" via=":B0_7_0" tl="B0" linkIndex="7" dir="s" state="O"/>
    <connection from="bottom1B0" to="B0A0" fromLane="0" toLane="0" via=":B0_8_0" tl="B0" linkIndex="8" dir="l" state="o"/>
    <connection from="bottom2C0" to="C0D0" fromLane="0" toLane="0" via=":C0_6_0" tl="C0" linkIndex="6" dir="r" state="O"/>
    <connection from="bottom2C0" to="C0C1" fromLane="0" toLane="0" via=":C0_7_0" tl="C0" linkIndex="7" dir="s" state="O"/>
    <connection from="bottom2C0" to="C0B0" fromLane="0" toLane="0" via=":C0_8_0" tl="C0" linkIndex="8" dir="l" state="o"/>
    <connection from="bottom3D0" to="D0E0" fromLane="0" toLane="0" via=":D0_6_0" tl="D0" linkIndex="6" dir="r" state="O"/>
    <connection from="bottom3D0" to="D0D1" fromLane="0" toLane="0" via=":D0_7_0" tl="D0" linkIndex="7" dir="s" state="O"/>
    <connection from="bottom3D0" to="D0C0" fromLane="0" toLane="0" via=":D0_8_0" tl="D0" linkIndex="8" dir="l" state="o"/>
    <connection from="bottom4E0" to="E0right0" fromLane="0" toLane="0" via=":E0_6_0" tl="E0" linkIndex="6" dir="r" state="O"/>
    <connection from="bottom4E0" to="E0E1" fromLane="0" toLane="0" via=":E0_7_0" tl="E0" linkIndex="7" dir="s" state="O"/>
    <connection from="bottom4E0" to="E0D0" fromLane="0" toLane="0" via=":E0_8_0" tl="E0" linkIndex="8" dir="l" state="o"/>
    <connection from="left0A0" to="A0bottom0" fromLane="0" toLane="0" via=":A0_9_0" tl="A0" linkIndex="9" dir="r" state="o"/>
    <connection from="left0A0" to="A0B0" fromLane="0" toLane="0" via=":A0_10_0" tl="A0" linkIndex="10" dir="s" state="o"/>
    <connection from="left0A0" to="A0A1" fromLane="0" toLane="0" via=":A0_11_0" tl="A0" linkIndex="11" dir="l" state="o"/>
    <connection from="left1A1" to="A1A0" fromLane="0" toLane="0" via=":A1_9_0" tl="A1" linkIndex="9" dir="r" state="o"/>
    <connection from="left1A1" to="A1B1" fromLane="0" toLane="0" via=":A1_10_0" tl="A1" linkIndex="10" dir="s" state="o"/>
    <connection from="left1A1" to="A1A2" fromLane="0" toLane="0" via=":A1_11_0" tl="A1" linkIndex="11" dir="l" state="o"/>
    <connection from="left2A2" to="A2A1" fromLane="0" toLane="0" via=":A2_9_0" tl="A2" linkIndex="9" dir="r" state="o"/>
    <connection from="left2A2" to="A2B2" fromLane="0" toLane="0" via=":A2_10_0" tl="A2" linkIndex="10" dir="s" state="o"/>
    <connection from="left2A2" to="A2A3" fromLane="0" toLane="0" via=":A2_11_0" tl="A2" linkIndex="11" dir="l" state="o"/>
    <connection from="left3A3" to="A3A2" fromLane="0" toLane="0" via=":A3_9_0" tl="A3" linkIndex="9" dir="r" state="o"/>
    <connection from="left3A3" to="A3B3" fromLane="0" toLane="0" via=":A3_10_0" tl="A3" linkIndex="10" dir="s" state="o"/>
    <connection from="left3A3" to="A3A4" fromLane="0" toLane="0" via=":A3_11_0" tl="A3" linkIndex="11" dir="l" state="o"/>
    <connection from="left4A4" to="A4A3" fromLane="0" toLane="0" via=":A4_9_0" tl="A4" linkIndex="9" dir="r" state="o"/>
    <connection from="left4A4" to="A4B4" fromLane="0" toLane="0" via=":A4_10_0" tl="A4" linkIndex="10" dir="s" state="o"/>
    <connection from="left4A4" to="A4top0" fromLane="0" toLane="0" via=":A4_11_0" tl="A4" linkIndex="11" dir="l" state="o"/>
    <connection from="right0E0" to="E0E1" fromLane="0" toLane="0" via=":E0_3_0" tl="E0" linkIndex="3" dir="r" state="o"/>
    <connection from="right0E0" to="E0D0" fromLane="0" toLane="0" via=":E0_4_0" tl="E0" linkIndex="4" dir="s" state="o"/>
    <connection from="right0E0" to="E0bottom4" fromLane="0" toLane="0" via=":E0_5_0" tl="E0" linkIndex="5" dir="l" state="o"/>
    <connection from="right1E1" to="E1E2" fromLane="0" toLane="0" via=":E1_3_0" tl="E1" linkIndex="3" dir="r" state="o"/>
    <connection from="right1E1" to="E1D1" fromLane="0" toLane="0" via=":E1_4_0" tl="E1" linkIndex="4" dir="s" state="o"/>
    <connection from="right1E1" to="E1E0" fromLane="0" toLane="0" via=":E1_5_0" tl="E1" linkIndex="5" dir="l" state="o"/>
    <connection from="right2E2" to="E2E3" fromLane="0" toLane="0" via=":E2_3_0" tl="E2" linkIndex="3" dir="r" state="o"/>
    <connection from="right2E2" to="E2D2" fromLane="0" toLane="0" via=":E2_4_0" tl="E2" linkIndex="4" dir="s" state="o"/>
    <connection from="right2E2" to="E2E1" fromLane="0" toLane="0" via=":E2_5_0" tl="E2" linkIndex="5" dir="l" state="o"/>
    <connection from="right3E3" to="E3E4" fromLane="0" toLane="0" via=":E3_3_0" tl="E3" linkIndex="3" dir="r" state="o"/>
    <connection from="right3E3" to="E3D3" fromLane="0" toLane="0" via=":E3_4_0" tl="E3" linkIndex="4" dir="s" state="o"/>
    <connection from="right3E3" to="E3E2" fromLane="0" toLane="0" via=":E3_5_0" tl="E3" linkIndex="5" dir="l" state="o"/>
    <connection from="right4E4" to="E4top4" fromLane="0" toLane="0" via=":E4_3_0" tl="E4" linkIndex="3" dir="r" state="o"/>
    <connection from="right4E4" to="E4D4" fromLane="0" toLane="0" via=":E4_4_0" tl="E4" linkIndex="4" dir="s" state="o"/>
    <connection from="right4E4" to="E4E3" fromLane="0" toLane="0" via=":E4_5_0" tl="E4" linkIndex="5" dir="l" state="o"/>
    <connection from="top0A4" to="A4left4" fromLane="0" toLane="0" via=":A4_0_0" tl="A4" linkIndex="0" dir="r" state="O"/>
    <connection from="top0A4" to="A4A3" fromLane="0" toLane="0" via=":A4_1_0" tl="A4" linkIndex="1" dir="s" state="O"/>
    <connection from="top0A4" to="A4B4" fromLane="0" toLane="0" via=":A4_2_0" tl="A4" linkIndex="2" dir="l" state="o"/>
    <connection from="top1B4" to="B4A4" fromLane="0" toLane="0" via=":B4_0_0" tl="B4" linkIndex="0" dir="r" state="O"/>
    <connection from="top1B4" to="B4B3" fromLane="0" toLane="0" via=":B4_1_0" tl="B4" linkIndex="1" dir="s" state="O"/>
    <connection from="top1B4" to="B4C4" fromLane="0" toLane="0" via=":B4_2_0" tl="B4" linkIndex="2" dir="l" state="o"/>
    <connection from="top2C4" to="C4B4" fromLane="0" toLane="0" via=":C4_0_0" tl="C4" linkIndex="0" dir="r" state="O"/>
    <connection from="top2C4" to="C4C3" fromLane="0" toLane="0" via=":C4_1_0" tl="C4" linkIndex="1" dir="s" state="O"/>
    <connection from="top2C4" to="C4D4" fromLane="0" toLane="0" via=":C4_2_0" tl="C4" linkIndex="2" dir="l" state="o"/>
    <connection from="top3D4" to="D4C4" fromLane="0" toLane="0" via=":D4_0_0" tl="D4" linkIndex="0" dir="r" state="O"/>
    <connection from="top3D4" to="D4D3" fromLane="0" toLane="0" via=":D4_1_0" tl="D4" linkIndex="1" dir="s" state="O"/>
    <connection from="top3D4" to="D4E4" fromLane="0" toLane="0" via=":D4_2_0" tl="D4" linkIndex="2" dir="l" state="o"/>
    <connection from="top4E4" to="E4D4" fromLane="0" toLane="0" via=":E4_0_0" tl="E4" linkIndex="0" dir="r" state="O"/>
    <connection from="top4E4" to="E4E3" fromLane="0" toLane="0" via=":E4_1_0" tl="E4" linkIndex="1" dir="s" state="O"/>
    <connection from="top4E4" to="E4right4" fromLane="0" toLane="0" via=":E4_2_0" tl="E4" linkIndex="2" dir="l" state="o"/>

    <connection from=":A0_0" to="A0left0" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":A0_1" to="A0bottom0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":A0_2" to="A0B0" fromLane="0" toLane="0" via=":A0_12_0" dir="l" state="m"/>
    <connection from=":A0_12" to="A0B0" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":A0_3" to="A0A1" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":A0_4" to="A0left0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":A0_5" to="A0bottom0" fromLane="0" toLane="0" via=":A0_13_0" dir="l" state="m"/>
    <connection from=":A0_13" to="A0bottom0" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":A0_6" to="A0B0" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":A0_7" to="A0A1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":A0_8" to="A0left0" fromLane="0" toLane="0" via=":A0_14_0" dir="l" state="m"/>
    <connection from=":A0_14" to="A0left0" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":A0_9" to="A0bottom0" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":A0_10" to="A0B0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":A0_11" to="A0A1" fromLane="0" toLane="0" via=":A0_15_0" dir="l" state="m"/>
    <connection from=":A0_15" to="A0A1" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":A1_0" to="A1left1" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":A1_1" to="A1A0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":A1_2" to="A1B1" fromLane="0" toLane="0" via=":A1_12_0" dir="l" state="m"/>
    <connection from=":A1_12" to="A1B1" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":A1_3" to="A1A2" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":A1_4" to="A1left1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":A1_5" to="A1A0" fromLane="0" toLane="0" via=":A1_13_0" dir="l" state="m"/>
    <connection from=":A1_13" to="A1A0" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":A1_6" to="A1B1" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":A1_7" to="A1A2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":A1_8" to="A1left1" fromLane="0" toLane="0" via=":A1_14_0" dir="l" state="m"/>
    <connection from=":A1_14" to="A1left1" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":A1_9" to="A1A0" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":A1_10" to="A1B1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":A1_11" to="A1A2" fromLane="0" toLane="0" via=":A1_15_0" dir="l" state="m"/>
    <connection from=":A1_15" to="A1A2" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":A2_0" to="A2left2" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":A2_1" to="A2A1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":A2_2" to="A2B2" fromLane="0" toLane="0" via=":A2_12_0" dir="l" state="m"/>
    <connection from=":A2_12" to="A2B2" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":A2_3" to="A2A3" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":A2_4" to="A2left2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":A2_5" to="A2A1" fromLane="0" toLane="0" via=":A2_13_0" dir="l" state="m"/>
    <connection from=":A2_13" to="A2A1" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":A2_6" to="A2B2" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":A2_7" to="A2A3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":A2_8" to="A2left2" fromLane="0" toLane="0" via=":A2_14_0" dir="l" state="m"/>
    <connection from=":A2_14" to="A2left2" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":A2_9" to="A2A1" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":A2_10" to="A2B2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":A2_11" to="A2A3" fromLane="0" toLane="0" via=":A2_15_0" dir="l" state="m"/>
    <connection from=":A2_15" to="A2A3" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":A3_0" to="A3left3" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":A3_1" to="A3A2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":A3_2" to="A3B3" fromLane="0" toLane="0" via=":A3_12_0" dir="l" state="m"/>
    <connection from=":A3_12" to="A3B3" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":A3_3" to="A3A4" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":A3_4" to="A3left3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":A3_5" to="A3A2" fromLane="0" toLane="0" via=":A3_13_0" dir="l" state="m"/>
    <connection from=":A3_13" to="A3A2" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":A3_6" to="A3B3" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":A3_7" to="A3A4" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":A3_8" to="A3left3" fromLane="0" toLane="0" via=":A3_14_0" dir="l" state="m"/>
    <connection from=":A3_14" to="A3left3" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":A3_9" to="A3A2" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":A3_10" to="A3B3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":A3_11" to="A3A4" fromLane="0" toLane="0" via=":A3_15_0" dir="l" state="m"/>
    <connection from=":A3_15" to="A3A4" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":A4_0" to="A4left4" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":A4_1" to="A4A3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":A4_2" to="A4B4" fromLane="0" toLane="0" via=":A4_12_0" dir="l" state="m"/>
    <connection from=":A4_12" to="A4B4" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":A4_3" to="A4top0" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":A4_4" to="A4left4" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":A4_5" to="A4A3" fromLane="0" toLane="0" via=":A4_13_0" dir="l" state="m"/>
    <connection from=":A4_13" to="A4A3" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":A4_6" to="A4B4" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":A4_7" to="A4top0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":A4_8" to="A4left4" fromLane="0" toLane="0" via=":A4_14_0" dir="l" state="m"/>
    <connection from=":A4_14" to="A4left4" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":A4_9" to="A4A3" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":A4_10" to="A4B4" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":A4_11" to="A4top0" fromLane="0" toLane="0" via=":A4_15_0" dir="l" state="m"/>
    <connection from=":A4_15" to="A4top0" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":B0_0" to="B0A0" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":B0_1" to="B0bottom1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B0_2" to="B0C0" fromLane="0" toLane="0" via=":B0_12_0" dir="l" state="m"/>
    <connection from=":B0_12" to="B0C0" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":B0_3" to="B0B1" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":B0_4" to="B0A0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B0_5" to="B0bottom1" fromLane="0" toLane="0" via=":B0_13_0" dir="l" state="m"/>
    <connection from=":B0_13" to="B0bottom1" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":B0_6" to="B0C0" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":B0_7" to="B0B1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B0_8" to="B0A0" fromLane="0" toLane="0" via=":B0_14_0" dir="l" state="m"/>
    <connection from=":B0_14" to="B0A0" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":B0_9" to="B0bottom1" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":B0_10" to="B0C0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B0_11" to="B0B1" fromLane="0" toLane="0" via=":B0_15_0" dir="l" state="m"/>
    <connection from=":B0_15" to="B0B1" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":B1_0" to="B1A1" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":B1_1" to="B1B0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B1_2" to="B1C1" fromLane="0" toLane="0" via=":B1_12_0" dir="l" state="m"/>
    <connection from=":B1_12" to="B1C1" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":B1_3" to="B1B2" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":B1_4" to="B1A1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B1_5" to="B1B0" fromLane="0" toLane="0" via=":B1_13_0" dir="l" state="m"/>
    <connection from=":B1_13" to="B1B0" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":B1_6" to="B1C1" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":B1_7" to="B1B2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B1_8" to="B1A1" fromLane="0" toLane="0" via=":B1_14_0" dir="l" state="m"/>
    <connection from=":B1_14" to="B1A1" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":B1_9" to="B1B0" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":B1_10" to="B1C1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B1_11" to="B1B2" fromLane="0" toLane="0" via=":B1_15_0" dir="l" state="m"/>
    <connection from=":B1_15" to="B1B2" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":B2_0" to="B2A2" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":B2_1" to="B2B1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B2_2" to="B2C2" fromLane="0" toLane="0" via=":B2_12_0" dir="l" state="m"/>
    <connection from=":B2_12" to="B2C2" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":B2_3" to="B2B3" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":B2_4" to="B2A2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B2_5" to="B2B1" fromLane="0" toLane="0" via=":B2_13_0" dir="l" state="m"/>
    <connection from=":B2_13" to="B2B1" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":B2_6" to="B2C2" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":B2_7" to="B2B3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B2_8" to="B2A2" fromLane="0" toLane="0" via=":B2_14_0" dir="l" state="m"/>
    <connection from=":B2_14" to="B2A2" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":B2_9" to="B2B1" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":B2_10" to="B2C2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B2_11" to="B2B3" fromLane="0" toLane="0" via=":B2_15_0" dir="l" state="m"/>
    <connection from=":B2_15" to="B2B3" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":B3_0" to="B3A3" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":B3_1" to="B3B2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B3_2" to="B3C3" fromLane="0" toLane="0" via=":B3_12_0" dir="l" state="m"/>
    <connection from=":B3_12" to="B3C3" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":B3_3" to="B3B4" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":B3_4" to="B3A3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B3_5" to="B3B2" fromLane="0" toLane="0" via=":B3_13_0" dir="l" state="m"/>
    <connection from=":B3_13" to="B3B2" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":B3_6" to="B3C3" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":B3_7" to="B3B4" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B3_8" to="B3A3" fromLane="0" toLane="0" via=":B3_14_0" dir="l" state="m"/>
    <connection from=":B3_14" to="B3A3" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":B3_9" to="B3B2" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":B3_10" to="B3C3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B3_11" to="B3B4" fromLane="0" toLane="0" via=":B3_15_0" dir="l" state="m"/>
    <connection from=":B3_15" to="B3B4" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":B4_0" to="B4A4" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":B4_1" to="B4B3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B4_2" to="B4C4" fromLane="0" toLane="0" via=":B4_12_0" dir="l" state="m"/>
    <connection from=":B4_12" to="B4C4" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":B4_3" to="B4top1" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":B4_4" to="B4A4" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B4_5" to="B4B3" fromLane="0" toLane="0" via=":B4_13_0" dir="l" state="m"/>
    <connection from=":B4_13" to="B4B3" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":B4_6" to="B4C4" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":B4_7" to="B4top1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B4_8" to="B4A4" fromLane="0" toLane="0" via=":B4_14_0" dir="l" state="m"/>
    <connection from=":B4_14" to="B4A4" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":B4_9" to="B4B3" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":B4_10" to="B4C4" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B4_11" to="B4top1" fromLane="0" toLane="0" via=":B4_15_0" dir="l" state="m"/>
    <connection from=":B4_15" to="B4top1" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":C0_0" to="C0B0" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":C0_1" to="C0bottom2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C0_2" to="C0D0" fromLane="0" toLane="0" via=":C0_12_0" dir="l" state="m"/>
    <connection from=":C0_12" to="C0D0" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":C0_3" to="C0C1" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":C0_4" to="C0B0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C0_5" to="C0bottom2" fromLane="0" toLane="0" via=":C0_13_0" dir="l" state="m"/>
    <connection from=":C0_13" to="C0bottom2" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":C0_6" to="C0D0" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":C0_7" to="C0C1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C0_8" to="C0B0" fromLane="0" toLane="0" via=":C0_14_0" dir="l" state="m"/>
    <connection from=":C0_14" to="C0B0" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":C0_9" to="C0bottom2" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":C0_10" to="C0D0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C0_11" to="C0C1" fromLane="0" toLane="0" via=":C0_15_0" dir="l" state="m"/>
    <connection from=":C0_15" to="C0C1" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":C1_0" to="C1B1" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":C1_1" to="C1C0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C1_2" to="C1D1" fromLane="0" toLane="0" via=":C1_12_0" dir="l" state="m"/>
    <connection from=":C1_12" to="C1D1" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":C1_3" to="C1C2" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":C1_4" to="C1B1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C1_5" to="C1C0" fromLane="0" toLane="0" via=":C1_13_0" dir="l" state="m"/>
    <connection from=":C1_13" to="C1C0" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":C1_6" to="C1D1" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":C1_7" to="C1C2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C1_8" to="C1B1" fromLane="0" toLane="0" via=":C1_14_0" dir="l" state="m"/>
    <connection from=":C1_14" to="C1B1" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":C1_9" to="C1C0" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":C1_10" to="C1D1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C1_11" to="C1C2" fromLane="0" toLane="0" via=":C1_15_0" dir="l" state="m"/>
    <connection from=":C1_15" to="C1C2" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":C2_0" to="C2B2" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":C2_1" to="C2C1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C2_2" to="C2D2" fromLane="0" toLane="0" via=":C2_12_0" dir="l" state="m"/>
    <connection from=":C2_12" to="C2D2" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":C2_3" to="C2C3" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":C2_4" to="C2B2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C2_5" to="C2C1" fromLane="0" toLane="0" via=":C2_13_0" dir="l" state="m"/>
    <connection from=":C2_13" to="C2C1" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":C2_6" to="C2D2" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":C2_7" to="C2C3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C2_8" to="C2B2" fromLane="0" toLane="0" via=":C2_14_0" dir="l" state="m"/>
    <connection from=":C2_14" to="C2B2" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":C2_9" to="C2C1" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":C2_10" to="C2D2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C2_11" to="C2C3" fromLane="0" toLane="0" via=":C2_15_0" dir="l" state="m"/>
    <connection from=":C2_15" to="C2C3" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":C3_0" to="C3B3" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":C3_1" to="C3C2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C3_2" to="C3D3" fromLane="0" toLane="0" via=":C3_12_0" dir="l" state="m"/>
    <connection from=":C3_12" to="C3D3" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":C3_3" to="C3C4" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":C3_4" to="C3B3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C3_5" to="C3C2" fromLane="0" toLane="0" via=":C3_13_0" dir="l" state="m"/>
    <connection from=":C3_13" to="C3C2" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":C3_6" to="C3D3" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":C3_7" to="C3C4" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C3_8" to="C3B3" fromLane="0" toLane="0" via=":C3_14_0" dir="l" state="m"/>
    <connection from=":C3_14" to="C3B3" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":C3_9" to="C3C2" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":C3_10" to="C3D3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C3_11" to="C3C4" fromLane="0" toLane="0" via=":C3_15_0" dir="l" state="m"/>
    <connection from=":C3_15" to="C3C4" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":C4_0" to="C4B4" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":C4_1" to="C4C3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C4_2" to="C4D4" fromLane="0" toLane="0" via=":C4_12_0" dir="l" state="m"/>
    <connection from=":C4_12" to="C4D4" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":C4_3" to="C4top2" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":C4_4" to="C4B4" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C4_5" to="C4C3" fromLane="0" toLane="0" via=":C4_13_0" dir="l" state="m"/>
    <connection from=":C4_13" to="C4C3" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":C4_6" to="C4D4" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":C4_7" to="C4top2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C4_8" to="C4B4" fromLane="0" toLane="0" via=":C4_14_0" dir="l" state="m"/>
    <connection from=":C4_14" to="C4B4" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":C4_9" to="C4C3" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":C4_10" to="C4D4" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C4_11" to="C4top2" fromLane="0" toLane="0" via=":C4_15_0" dir="l" state="m"/>
    <connection from=":C4_15" to="C4top2" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":D0_0" to="D0C0" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":D0_1" to="D0bottom3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":D0_2" to="D0E0" fromLane="0" toLane="0" via=":D0_12_0" dir="l" state="m"/>
    <connection from=":D0_12" to="D0E0" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":D0_3" to="D0D1" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":D0_4" to="D0C0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":D0_5" to="D0bottom3" fromLane="0" toLane="0" via=":D0_13_0" dir="l" state="m"/>
    <connection from=":D0_13" to="D0bottom3" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":D0_6" to="D0E0" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":D0_7" to="D0D1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":D0_8" to="D0C0" fromLane="0" toLane="0" via=":D0_14_0" dir="l" state="m"/>
    <connection from=":D0_14" to="D0C0" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":D0_9" to="D0bottom3" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":D0_10" to="D0E0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":D0_11" to="D0D1" fromLane="0" toLane="0" via=":D0_15_0" dir="l" state="m"/>
    <connection from=":D0_15" to="D0D1" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":D1_0" to="D1C1" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":D1_1" to="D1D0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":D1_2" to="D1E1" fromLane="0" toLane="0" via=":D1_12_0" dir="l" state="m"/>
    <connection from=":D1_12" to="D1E1" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":D1_3" to="D1D2" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":D1_4" to="D1C1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":D1_5" to="D1D0" fromLane="0" toLane="0" via=":D1_13_0" dir="l" state="m"/>
    <connection from=":D1_13" to="D1D0" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":D1_6" to="D1E1" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":D1_7" to="D1D2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":D1_8" to="D1C1" fromLane="0" toLane="0" via=":D1_14_0" dir="l" state="m"/>
    <connection from=":D1_14" to="D1C1" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":D1_9" to="D1D0" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":D1_10" to="D1E1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":D1_11" to="D1D2" fromLane="0" toLane="0" via=":D1_15_0" dir="l" state="m"/>
    <connection from=":D1_15" to="D1D2" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":D2_0" to="D2C2" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":D2_1" to="D2D1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":D2_2" to="D2E2" fromLane="0" toLane="0" via=":D2_12_0" dir="l" state="m"/>
    <connection from=":D2_12" to="D2E2" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":D2_3" to="D2D3" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":D2_4" to="D2C2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":D2_5" to="D2D1" fromLane="0" toLane="0" via=":D2_13_0" dir="l" state="m"/>
    <connection from=":D2_13" to="D2D1" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":D2_6" to="D2E2" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":D2_7" to="D2D3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":D2_8" to="D2C2" fromLane="0" toLane="0" via=":D2_14_0" dir="l" state="m"/>
    <connection from=":D2_14" to="D2C2" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":D2_9" to="D2D1" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":D2_10" to="D2E2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":D2_11" to="D2D3" fromLane="0" toLane="0" via=":D2_15_0" dir="l" state="m"/>
    <connection from=":D2_15" to="D2D3" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":D3_0" to="D3C3" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":D3_1" to="D3D2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":D3_2" to="D3E3" fromLane="0" toLane="0" via=":D3_12_0" dir="l" state="m"/>
    <connection from=":D3_12" to="D3E3" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":D3_3" to="D3D4" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":D3_4" to="D3C3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":D3_5" to="D3D2" fromLane="0" toLane="0" via=":D3_13_0" dir="l" state="m"/>
    <connection from=":D3_13" to="D3D2" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":D3_6" to="D3E3" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":D3_7" to="D3D4" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":D3_8" to="D3C3" fromLane="0" toLane="0" via=":D3_14_0" dir="l" state="m"/>
    <connection from=":D3_14" to="D3C3" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":D3_9" to="D3D2" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":D3_10" to="D3E3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":D3_11" to="D3D4" fromLane="0" toLane="0" via=":D3_15_0" dir="l" state="m"/>
    <connection from=":D3_15" to="D3D4" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":D4_0" to="D4C4" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":D4_1" to="D4D3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":D4_2" to="D4E4" fromLane="0" toLane="0" via=":D4_12_0" dir="l" state="m"/>
    <connection from=":D4_12" to="D4E4" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":D4_3" to="D4top3" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":D4_4" to="D4C4" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":D4_5" to="D4D3" fromLane="0" toLane="0" via=":D4_13_0" dir="l" state="m"/>
    <connection from=":D4_13" to="D4D3" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":D4_6" to="D4E4" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":D4_7" to="D4top3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":D4_8" to="D4C4" fromLane="0" toLane="0" via=":D4_14_0" dir="l" state="m"/>
    <connection from=":D4_14" to="D4C4" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":D4_9" to="D4D3" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":D4_10" to="D4E4" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":D4_11" to="D4top3" fromLane="0" toLane="0" via=":D4_15_0" dir="l" state="m"/>
    <connection from=":D4_15" to="D4top3" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":E0_0" to="E0D0" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":E0_1" to="E0bottom4" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":E0_2" to="E0right0" fromLane="0" toLane="0" via=":E0_12_0" dir="l" state="m"/>
    <connection from=":E0_12" to="E0right0" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":E0_3" to="E0E1" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":E0_4" to="E0D0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":E0_5" to="E0bottom4" fromLane="0" toLane="0" via=":E0_13_0" dir="l" state="m"/>
    <connection from=":E0_13" to="E0bottom4" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":E0_6" to="E0right0" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":E0_7" to="E0E1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":E0_8" to="E0D0" fromLane="0" toLane="0" via=":E0_14_0" dir="l" state="m"/>
    <connection from=":E0_14" to="E0D0" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":E0_9" to="E0bottom4" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":E0_10" to="E0right0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":E0_11" to="E0E1" fromLane="0" toLane="0" via=":E0_15_0" dir="l" state="m"/>
    <connection from=":E0_15" to="E0E1" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":E1_0" to="E1D1" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":E1_1" to="E1E0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":E1_2" to="E1right1" fromLane="0" toLane="0" via=":E1_12_0" dir="l" state="m"/>
    <connection from=":E1_12" to="E1right1" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":E1_3" to="E1E2" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":E1_4" to="E1D1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":E1_5" to="E1E0" fromLane="0" toLane="0" via=":E1_13_0" dir="l" state="m"/>
    <connection from=":E1_13" to="E1E0" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":E1_6" to="E1right1" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":E1_7" to="E1E2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":E1_8" to="E1D1" fromLane="0" toLane="0" via=":E1_14_0" dir="l" state="m"/>
    <connection from=":E1_14" to="E1D1" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":E1_9" to="E1E0" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":E1_10" to="E1right1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":E1_11" to="E1E2" fromLane="0" toLane="0" via=":E1_15_0" dir="l" state="m"/>
    <connection from=":E1_15" to="E1E2" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":E2_0" to="E2D2" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":E2_1" to="E2E1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":E2_2" to="E2right2" fromLane="0" toLane="0" via=":E2_12_0" dir="l" state="m"/>
    <connection from=":E2_12" to="E2right2" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":E2_3" to="E2E3" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":E2_4" to="E2D2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":E2_5" to="E2E1" fromLane="0" toLane="0" via=":E2_13_0" dir="l" state="m"/>
    <connection from=":E2_13" to="E2E1" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":E2_6" to="E2right2" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":E2_7" to="E2E3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":E2_8" to="E2D2" fromLane="0" toLane="0" via=":E2_14_0" dir="l" state="m"/>
    <connection from=":E2_14" to="E2D2" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":E2_9" to="E2E1" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":E2_10" to="E2right2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":E2_11" to="E2E3" fromLane="0" toLane="0" via=":E2_15_0" dir="l" state="m"/>
    <connection from=":E2_15" to="E2E3" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":E3_0" to="E3D3" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":E3_1" to="E3E2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":E3_2" to="E3right3" fromLane="0" toLane="0" via=":E3_12_0" dir="l" state="m"/>
    <connection from=":E3_12" to="E3right3" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":E3_3" to="E3E4" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":E3_4" to="E3D3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":E3_5" to="E3E2" fromLane="0" toLane="0" via=":E3_13_0" dir="l" state="m"/>
    <connection from=":E3_13" to="E3E2" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":E3_6" to="E3right3" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":E3_7" to="E3E4" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":E3_8" to="E3D3" fromLane="0" toLane="0" via=":E3_14_0" dir="l" state="m"/>
    <connection from=":E3_14" to="E3D3" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":E3_9" to="E3E2" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":E3_10" to="E3right3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":E3_11" to="E3E4" fromLane="0" toLane="0" via=":E3_15_0" dir="l" state="m"/>
    <connection from=":E3_15" to="E3E4" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":E4_0" to="E4D4" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":E4_1" to="E4E3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":E4_2" to="E4right4" fromLane="0" toLane="0" via=":E4_12_0" dir="l" state="m"/>
    <connection from=":E4_12" to="E4right4" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":E4_3" to="E4top4" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":E4_4" to="E4D4" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":E4_5" to="E4E3" fromLane="0" toLane="0" via=":E4_13_0" dir="l" state="m"/>
    <connection from=":E4_13" to="E4E3" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":E4_6" to="E4right4" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":E4_7" to="E4top4" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":E4_8" to="E4D4" fromLane="0" toLane="0" via=":E4_14_0" dir="l" state="m"/>
    <connection from=":E4_14" to="E4D4" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":E4_9" to="E4E3" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":E4_10" to="E4right4" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":E4_11" to="E4top4" fromLane="0" toLane="0" via=":E4_15_0" dir="l" state="m"/>
    <connection from=":E4_15" to="E4top4" fromLane="0" toLane="0" dir="l" state="M"/>

</net>
