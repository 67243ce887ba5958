<?xml version='1.0' encoding='UTF-8'?>
<routes>
    <vType id="car" vClass="passenger" />
    <vType id="bus_bus" vClass="bus" />
    <vType id="truck_truck" vClass="truck" />
    <vType id="moto_motorcycle" vClass="motorcycle" />
    <vehicle id="car0" type="car" depart="0.00" departLane="best" departSpeed="max">
        <route edges="1222 -30 -22 -5 17 422 701 927 1095 1607 -1472" />
    </vehicle>
    <vehicle id="bus0" type="bus_bus" depart="0.00" departLane="best" departSpeed="max">
        <route edges="-152 -3 17 422 701 927 1095 1607 1610 2751 2776 3675 4204" />
    </vehicle>
    <vehicle id="truck0" type="truck_truck" depart="0.00" departLane="best" departSpeed="max">
        <route edges="-5005 -4646 -3655 -2776 -2751 -3129 3128" />
    </vehicle>
    <vehicle id="moto0" type="moto_motorcycle" depart="0.00" departLane="best" departSpeed="max">
        <route edges="-3946 -3655 -2776 -2619 -1612 -1472 -1105 -927 -701 -422 -17 5 22 28" />
    </vehicle>
    <vehicle id="car1" type="car" depart="0.70" departLane="best" departSpeed="max">
        <route edges="2751 -2619 -1612 -1472 -1105 -927 -701 -422 -17 5 22 28 984 1230 3934 3980" />
    </vehicle>
    <vehicle id="car2" type="car" depart="1.40" departLane="best" departSpeed="max">
        <route edges="4523 -4769 -3971 -3927 -3888 -3508 3512 3890 -3899 -40 28 984 1230 -2500" />
    </vehicle>
    <vehicle id="car3" type="car" depart="2.10" departLane="best" departSpeed="max">
        <route edges="-5224 -3969 -3927 -3888 -3508 -1725 -1488" />
    </vehicle>
    <vehicle id="car4" type="car" depart="2.80" departLane="best" departSpeed="max">
        <route edges="-3540 -3018 -2745 -2506 -2373 2367 -3404 -3402 2993" />
    </vehicle>
    <vehicle id="car5" type="car" depart="3.50" departLane="best" departSpeed="max">
        <route edges="-1485 -805 -735 -703 -422 412 2496 -3919 -3888" />
    </vehicle>
    <vehicle id="car6" type="car" depart="4.20" departLane="best" departSpeed="max">
        <route edges="1454 1725 3508 3888 3919 3514 -3398 -3366 -3128 3129" />
    </vehicle>
    <vehicle id="car7" type="car" depart="4.90" departLane="best" departSpeed="max">
        <route edges="3514 -3398 -3137 -1111" />
    </vehicle>
    <vehicle id="car8" type="car" depart="5.60" departLane="best" departSpeed="max">
        <route edges="3508 3888 3919 3514 -3398 -3366 -3128 3129 2751 2776 3675 4206" />
    </vehicle>
    <vehicle id="car9" type="car" depart="6.30" departLane="best" departSpeed="max">
        <route edges="-4523 3919 -2496 -412 426 807 -793 1468 1504 -3404 -3248" />
    </vehicle>
    <vehicle id="car10" type="car" depart="7.00" departLane="best" departSpeed="max">
        <route edges="-2510 -2373 2367 -3404 -3248 -2483 2731 2889 3960 -4204 -3675 -2776 -2619" />
    </vehicle>
    <vehicle id="car11" type="car" depart="7.70" departLane="best" departSpeed="max">
        <route edges="3934 3986 4533 4781 -2264 -1733 -279 280 159 174 290 307 552 2373 2506 2745 3018 3546" />
    </vehicle>
    <vehicle id="car12" type="car" depart="8.40" departLane="best" departSpeed="max">
        <route edges="3512 3890 -3899 -40 -22 -5 17 422 701 927 1095 1607 1610 2751 2776 3655 3946 3953 4647" />
    </vehicle>
    <vehicle id="car13" type="car" depart="9.10" departLane="best" departSpeed="max">
        <route edges="-5615 -5352 -4892 -2510 -2373 -552 -307 -290 436 793" />
    </vehicle>
    <vehicle id="car14" type="car" depart="9.80" departLane="best" departSpeed="max">
        <route edges="-4769 -3971 -3927 3919 -2496 -412 422 703 735 805 1951 3248" />
    </vehicle>
    <vehicle id="car15" type="car" depart="10.50" departLane="best" departSpeed="max">
        <route edges="3982 5345 -4785 4781 -2264 -1733 -279 280 159 174 290 307 552 2373 2506 2745 3008 3532" />
    </vehicle>
    <vehicle id="truck1" type="truck_truck" depart="10.50" departLane="best" departSpeed="max">
        <route edges="3982 5345 -4785 4781 -2264 -1733 3899 -3890 -3512" />
    </vehicle>
    <vehicle id="moto1" type="moto_motorcycle" depart="10.50" departLane="best" departSpeed="max">
        <route edges="-2483 -968 -802 -752 -749 -701 -422 -17 3 152 972 -782" />
    </vehicle>
    <vehicle id="car16" type="car" depart="11.20" departLane="best" departSpeed="max">
        <route edges="2264 2500 -1230 -984 -28 -22 -5 17 422 701 927 1105 1472 -1607" />
    </vehicle>
    <vehicle id="car17" type="car" depart="11.90" departLane="best" departSpeed="max">
        <route edges="-3546 -3018 -2745 -2506 -2373 2367 -3404 -3248 -2483 2731 2889 3960 -4204 -3675 3655 4646 5005 5479 -5721 -5001" />
    </vehicle>
    <vehicle id="car18" type="car" depart="12.60" departLane="best" departSpeed="max">
        <route edges="-2373 -552 -307 -290 -174 -159 -280 279 1733 2264 -4781 4785 -5345 -3982" />
    </vehicle>
    <vehicle id="car19" type="car" depart="13.30" departLane="best" departSpeed="max">
        <route edges="-2731 2483 3248 3404 -1504 -1468 -411 -7 3 154 279 1733 2264 -4781" />
    </vehicle>
    <vehicle id="car20" type="car" depart="14.00" departLane="best" departSpeed="max">
        <route edges="1105 1472 -1607 -1095 -927 -701 -422 -17 5 -280 782 -972" />
    </vehicle>
    <vehicle id="car21" type="car" depart="14.70" departLane="best" departSpeed="max">
        <route edges="-4659 -3953 -3946 -3655 -2776 -2751 -3129 3128 3366 3398 -3514 -3919" />
    </vehicle>
    <vehicle id="car22" type="car" depart="15.40" departLane="best" departSpeed="max">
        <route edges="-3927 3919 3514 -3398 -3366 3372 5852" />
    </vehicle>
    <vehicle id="car23" type="car" depart="16.10" departLane="best" departSpeed="max">
        <route edges="1449 3883 3888 3919 3514 -3398 -3366 -3128 3129 2751 2776 3655" />
    </vehicle>
    <vehicle id="car24" type="car" depart="16.80" departLane="best" departSpeed="max">
        <route edges="-307 -290 436 1468 1502 -1485 -928 934 -1942 2619 2776 3655 3946 3953 4647" />
    </vehicle>
    <vehicle id="car25" type="car" depart="17.50" departLane="best" departSpeed="max">
        <route edges="928 -805 -796 802 934 -1942 2619 2776 3655 3946" />
    </vehicle>
    <vehicle id="bus1" type="bus_bus" depart="17.50" departLane="best" departSpeed="max">
        <route edges="-2993 3402 3404 -2367 2373 2510" />
    </vehicle>
    <vehicle id="car26" type="car" depart="18.20" departLane="best" departSpeed="max">
        <route edges="-5847 -4203 -3657 -2776 -2619 -1612 -1472 -1105 -927 -701 -422 -17 5 22 40" />
    </vehicle>
    <vehicle id="car27" type="car" depart="18.90" departLane="best" departSpeed="max">
        <route edges="3919 3514 -3398 -3366 -3128 3129 2751 2776 3655 4646 5001" />
    </vehicle>
    <vehicle id="car28" type="car" depart="19.60" departLane="best" departSpeed="max">
        <route edges="-3546 -3018 -2745 -2506 -2373 2367 -3404 -3402 -1502" />
    </vehicle>
    <vehicle id="car29" type="car" depart="20.30" departLane="best" departSpeed="max">
        <route edges="-40 -22 -5 17 422 701 927 1095 1607 1610 2751 2776 3657 4203 -4647" />
    </vehicle>
    <vehicle id="car30" type="car" depart="21.00" departLane="best" departSpeed="max">
        <route edges="-3538 -3008 -2745 -2506 -2373 -552 -307 -290 436 793 -807 -426 412 2496 3514 -3398 -3366 3372 5852" />
    </vehicle>
    <vehicle id="truck2" type="truck_truck" depart="21.00" departLane="best" departSpeed="max">
        <route edges="-3546 -3018 -2745 -2506 -2373 -552 -307 -290 -174 -159 -280 782 1454 -1488" />
    </vehicle>
    <vehicle id="moto2" type="moto_motorcycle" depart="21.00" departLane="best" departSpeed="max">
        <route edges="-3967 -3927 -3888 -3508 3512 3890 -3899 -279" />
    </vehicle>
    <vehicle id="car31" type="car" depart="21.70" departLane="best" departSpeed="max">
        <route edges="4203 -4647 4651 -5459 5479 -5721" />
    </vehicle>
    <vehicle id="car32" type="car" depart="22.40" departLane="best" departSpeed="max">
        <route edges="1472 1612 1942 -934 928 1485" />
    </vehicle>
    <vehicle id="car33" type="car" depart="23.10" departLane="best" departSpeed="max">
        <route edges="-3927 3919 -2496 -412 422 701 749 752 802 968 2731 2889 3960 -4204" />
    </vehicle>
    <vehicle id="car34" type="car" depart="23.80" departLane="best" departSpeed="max">
        <route edges="-5847 -4203 -3657 -2776 -2619 -1612 -1472 -1105 -927 -701 -422 -17 5 22 40 1733 2264 -4781 -4533" />
    </vehicle>
    <vehicle id="car35" type="car" depart="24.50" departLane="best" departSpeed="max">
        <route edges="-703 -422 426 807 -793 -436 290 307 552 2373 2510 4892 5352 5615" />
    </vehicle>
    <vehicle id="car36" type="car" depart="25.20" departLane="best" departSpeed="max">
        <route edges="-4785 4781 -2264 -1733 -279 -154 -3 17 422 701 927 1095 1607 1610 2751 2776 3657 3910 -3946" />
    </vehicle>
    <vehicle id="car37" type="car" depart="25.90" departLane="best" departSpeed="max">
        <route edges="984 1222 -30 -22 -5 7 411 1468 1502 2993" />
    </vehicle>
    <vehicle id="car38" type="car" depart="26.60" departLane="best" departSpeed="max">
        <route edges="-2506 -2373 2367 -1504 1502 -1485 -928 934 -1942 -1612 -1607" />
    </vehicle>
    <vehicle id="car39" type="car" depart="27.30" departLane="best" departSpeed="max">
        <route edges="-2776 -2619 -1612 -1472 -1105 -927 -701 -422 -17 5 22 40 3899" />
    </vehicle>
    <vehicle id="car40" type="car" depart="28.00" departLane="best" departSpeed="max">
        <route edges="-1942 -1612 -1472 -1105 -927 -701 -422 -17 5 22 28 984 1230" />
    </vehicle>
    <vehicle id="car41" type="car" depart="28.70" departLane="best" departSpeed="max">
        <route edges="972 -782 280 159 174 290 305" />
    </vehicle>
    <vehicle id="car42" type="car" depart="29.40" departLane="best" departSpeed="max">
        <route edges="782 -972 -152 299 2496 3514 -3398 -3366 3392 5493" />
    </vehicle>
    <vehicle id="car43" type="car" depart="30.10" departLane="best" departSpeed="max">
        <route edges="-1230 -984 -28 -22 -5 7 411 1468 1504 4644" />
    </vehicle>
    <vehicle id="car44" type="car" depart="30.80" departLane="best" departSpeed="max">
        <route edges="1612 1942 -934 928 1485 -1502 -1468 -436 290 305" />
    </vehicle>
    <vehicle id="car45" type="car" depart="31.50" departLane="best" departSpeed="max">
        <route edges="-3927 3919 3514 -3398 -3366 -3128 3129 2751 2776 3655 3946" />
    </vehicle>
    <vehicle id="truck3" type="truck_truck" depart="31.50" departLane="best" departSpeed="max">
        <route edges="-3018 -2745 -2506 -2373 2367 -3404 -3402 2993" />
    </vehicle>
    <vehicle id="moto3" type="moto_motorcycle" depart="31.50" departLane="best" departSpeed="max">
        <route edges="-3982 -3934 -1230 -984 -28 -22 -5 17 422 701 927 1095 1607 1610 2751 2776 3655 3946 3953 4659" />
    </vehicle>
    <vehicle id="car46" type="car" depart="32.20" departLane="best" departSpeed="max">
        <route edges="-2777 1472 1612 1942 -934 928 1951" />
    </vehicle>
    <vehicle id="car47" type="car" depart="32.90" departLane="best" departSpeed="max">
        <route edges="-5484 -5016 -4206 -3675 -2776 -2619 -1612 -1472 -1105 -927 -701 703" />
    </vehicle>
    <vehicle id="car48" type="car" depart="33.60" departLane="best" departSpeed="max">
        <route edges="4203 -4647 -3953 -3946 -3655 -2776 -2619 -1612 -1472 -1105 -927 -701 -422 -17 3 154 279 1733 2264 -4781 -4533" />
    </vehicle>
    <vehicle id="car49" type="car" depart="34.30" departLane="best" departSpeed="max">
        <route edges="-558 -307 -290 436 793 -807 -426 422 701 927 1111 3137 3398 -3514" />
    </vehicle>
    <vehicle id="car50" type="car" depart="35.00" departLane="best" departSpeed="max">
        <route edges="4785 -5345 -3982 -3934 -1230 -984 -28 -22 159 174 290 307 558" />
    </vehicle>
    <vehicle id="bus2" type="bus_bus" depart="35.00" departLane="best" departSpeed="max">
        <route edges="154 782 1454 1725 3508 3888 3927 3969 5224" />
    </vehicle>
    <vehicle id="car51" type="car" depart="35.70" departLane="best" departSpeed="max">
        <route edges="-3980 -3934 -1230 -984 -28 -22 -5 17 422 701 927 1095 1607 1610 2751 2776 3655 3946" />
    </vehicle>
    <vehicle id="car52" type="car" depart="36.40" departLane="best" departSpeed="max">
        <route edges="-802 -752 -749 -701 -422 412 2496 3514 -3398 -3137" />
    </vehicle>
    <vehicle id="car53" type="car" depart="37.10" departLane="best" departSpeed="max">
        <route edges="299 -412 426 807 -793 -436 290 307" />
    </vehicle>
    <vehicle id="car54" type="car" depart="37.80" departLane="best" departSpeed="max">
        <route edges="3128 3366 3398 -3514 -2496 -412 426 807 -793 -436 290 305" />
    </vehicle>
    <vehicle id="car55" type="car" depart="38.50" departLane="best" departSpeed="max">
        <route edges="-1454 -782 280 -5 17 422 701 927 1095 1607 1610 2751 2776 3657 4203 5847" />
    </vehicle>
    <vehicle id="car56" type="car" depart="39.20" departLane="best" departSpeed="max">
        <route edges="-3980 3986 4533 4781 -2264 -1733" />
    </vehicle>
    <vehicle id="car57" type="car" depart="39.90" departLane="best" departSpeed="max">
        <route edges="4204 -3960 -2889 -2882 -1942 -1612 1610 -3129 3128 3372 5852" />
    </vehicle>
    <vehicle id="car58" type="car" depart="40.60" departLane="best" departSpeed="max">
        <route edges="-2496 -299 154 279" />
    </vehicle>
    <vehicle id="car59" type="car" depart="41.30" departLane="best" departSpeed="max">
        <route edges="-22 -5 17 412 2496 -3919 4523 4772" />
    </vehicle>
    <vehicle id="car60" type="car" depart="42.00" departLane="best" departSpeed="max">
        <route edges="-5488 -5016 -4206 4204 -3960 -2889 -2731 2483 3248" />
    </vehicle>
    <vehicle id="truck4" type="truck_truck" depart="42.00" departLane="best" departSpeed="max">
        <route edges="928 1951 -2483 2731 2889 3960 -4204 -3675 3657 4203" />
    </vehicle>
    <vehicle id="moto4" type="moto_motorcycle" depart="42.00" departLane="best" departSpeed="max">
        <route edges="-1504 -1468 -411 -7 3 152 1449 3883 -3508 3512 3892" />
    </vehicle>
    <vehicle id="car61" type="car" depart="42.70" departLane="best" departSpeed="max">
        <route edges="-3927 3919 -2496 -412 426 807 -793 -436 290 307 558" />
    </vehicle>
    <vehicle id="car62" type="car" depart="43.40" departLane="best" departSpeed="max">
        <route edges="-5723 -5001 5005 5459 -4651 4647" />
    </vehicle>
    <vehicle id="car63" type="car" depart="44.10" departLane="best" departSpeed="max">
        <route edges="-3508 -1725 -1454 -782 280 159 174 290 307 552 2373 2506 2745 3008 3538 -5611" />
    </vehicle>
    <vehicle id="car64" type="car" depart="44.80" departLane="best" departSpeed="max">
        <route edges="-5239 -5228 -3899 -40 -22 -5 3" />
    </vehicle>
    <vehicle id="car65" type="car" depart="45.50" departLane="best" departSpeed="max">
        <route edges="-280 -154 -3 17 422 701 927 1095 1607 1610 2751 2776 3675 4204 -3960" />
    </vehicle>
    <vehicle id="car66" type="car" depart="46.20" departLane="best" departSpeed="max">
        <route edges="-4523 3919 -2496 -412 426 807 -793 -436 290 307 552 2373 2506 2745 3018 3540" />
    </vehicle>
    <vehicle id="car67" type="car" depart="46.90" departLane="best" departSpeed="max">
        <route edges="-3546 -3018 -2745 -2506 -2373 2367 -3404 -3248 -2483 2731 2889 3960 -4204 -3675 3657 4203 -4647 -3953" />
    </vehicle>
    <vehicle id="car68" type="car" depart="47.60" departLane="best" departSpeed="max">
        <route edges="-2261 -30 40 3899 -3890 -3512 3508 3888 3919" />
    </vehicle>
    <vehicle id="car69" type="car" depart="48.30" departLane="best" departSpeed="max">
        <route edges="-3546 -3018 3008 3538 -5611 5615" />
    </vehicle>
    <vehicle id="car70" type="car" depart="49.00" departLane="best" departSpeed="max">
        <route edges="3971 4769 -4523 3919 -2496 -299 154 279 1733 -2261" />
    </vehicle>
    <vehicle id="car71" type="car" depart="49.70" departLane="best" departSpeed="max">
        <route edges="-3546 -3018 -2745 -2506 -2373 -552 -307 -290 -174 -159 22 28 984 1230 3934 3980" />
    </vehicle>
    <vehicle id="car72" type="car" depart="50.40" departLane="best" departSpeed="max">
        <route edges="-3540 -3018 -2745 -2506 -2373 -552 -307 -290 436 793 -807 -426 412 -299" />
    </vehicle>
    <vehicle id="car73" type="car" depart="51.10" departLane="best" departSpeed="max">
        <route edges="5459 -4651 4647 -4203 -3657 -2776 -2751 -3129 3128 3366 3398 -3514 -3919 -3888 -3508 3512" />
    </vehicle>
    <vehicle id="car74" type="car" depart="51.80" departLane="best" departSpeed="max">
        <route edges="-5488 -5016 -4206 -3675 -2776 -2751 -3129 3128 3366 3398 -3514 -3919 3927 3969 5224" />
    </vehicle>
    <vehicle id="car75" type="car" depart="52.50" departLane="best" departSpeed="max">
        <route edges="3512 3890 -3899 -40 -22 -5 17 422 701 927 1095 1607 1610 2751 2776 3655 3946 -3910 -3657" />
    </vehicle>
    <vehicle id="bus3" type="bus_bus" depart="52.50" departLane="best" departSpeed="max">
        <route edges="-5484 -5016 -4206 4204 -3960 -2889 -2731 2483 3248 3404 -1504 -1468 -436 290" />
    </vehicle>
    <vehicle id="truck5" type="truck_truck" depart="52.50" departLane="best" departSpeed="max">
        <route edges="-4769 -3971 -3927 -3888 -3883 -1449 -152 -3 7 411 1468 1504" />
    </vehicle>
    <vehicle id="moto5" type="moto_motorcycle" depart="52.50" departLane="best" departSpeed="max">
        <route edges="-2993 -1502 -1468 793 -807 -426 412 2496 -3919 3927 3969 5224" />
    </vehicle>
    <vehicle id="car76" type="car" depart="53.20" departLane="best" departSpeed="max">
        <route edges="-2725 -1111 -927 -701 -422 -17 5 159 174" />
    </vehicle>
    <vehicle id="car77" type="car" depart="53.90" departLane="best" departSpeed="max">
        <route edges="-5224 -3969 -3927 3919 3514 -3398 -3137 2725" />
    </vehicle>
    <vehicle id="car78" type="car" depart="54.60" departLane="best" departSpeed="max">
        <route edges="2725 -2777 -1105 -927 -701 -422 -17 5 22 28 984 1230 3934 3980" />
    </vehicle>
    <vehicle id="car79" type="car" depart="55.30" departLane="best" departSpeed="max">
        <route edges="807 -793 -411 -7 17 422 701 927 1105 2777 -2725" />
    </vehicle>
    <vehicle id="car80" type="car" depart="56.00" departLane="best" departSpeed="max">
        <route edges="-4892 -2510 -2373 -552 -307 -290 436 -411 -7 3 152 972 -782" />
    </vehicle>
    <vehicle id="car81" type="car" depart="56.70" departLane="best" departSpeed="max">
        <route edges="3982 5345 -4785 4781 -2264 -1733 -279 -154 -3 7 411 1468 1504 -3404 -3248 -2483 2731 2889 3960 -4204" />
    </vehicle>
    <vehicle id="car82" type="car" depart="57.40" departLane="best" departSpeed="max">
        <route edges="-3392 -3128 3129 -1610 1612 1942 -934 928 1485 -1502 1504 -2367 2373" />
    </vehicle>
    <vehicle id="car83" type="car" depart="58.10" departLane="best" departSpeed="max">
        <route edges="-5224 -3969 -3927 3919 -2496 -299 154 279 1733 2264 -4781" />
    </vehicle>
    <vehicle id="car84" type="car" depart="58.80" departLane="best" departSpeed="max">
        <route edges="-3888 -3883 -1449 -152 -3 17 422 701 927 1095 1607 1610 2751 2776 3657 4203 5847" />
    </vehicle>
    <vehicle id="car85" type="car" depart="59.50" departLane="best" departSpeed="max">
        <route edges="-5345 -3982 -3934 -1230 -984 -28 -22 159 174 290 307 552" />
    </vehicle>
    <vehicle id="car86" type="car" depart="60.20" departLane="best" departSpeed="max">
        <route edges="-5723 -5001 -4646 -3655 -2776 -2619 -1612" />
    </vehicle>
    <vehicle id="car87" type="car" depart="60.90" departLane="best" departSpeed="max">
        <route edges="984 1222 -30 -22 -5 17 422 701 927 1095 1607 1610 2751 2776 3675 4206 5016 5488" />
    </vehicle>
    <vehicle id="car88" type="car" depart="61.60" departLane="best" departSpeed="max">
        <route edges="782 -972 -152 -3 17 422 701 927 1095 1607 1610 2751 2776 3657 4203 5847" />
    </vehicle>
    <vehicle id="car89" type="car" depart="62.30" departLane="best" departSpeed="max">
        <route edges="3946 -3910 -3657 -2776 -2619 -1612 -1472 -1105 -927 -701 -422 412 2496 3514 -3398" />
    </vehicle>
    <vehicle id="car90" type="car" depart="63.00" departLane="best" departSpeed="max">
        <route edges="-5493 -3392 3366 3398 -3514 -3919 4523 -4769 -3971 -3927" />
    </vehicle>
    <vehicle id="truck6" type="truck_truck" depart="63.00" departLane="best" departSpeed="max">
        <route edges="174 436 793 -807 -426 422 701 749 -718" />
    </vehicle>
    <vehicle id="moto6" type="moto_motorcycle" depart="63.00" departLane="best" departSpeed="max">
        <route edges="2751 -2619 -1612 -1472 -1105 -927 -701 -422 412 2496 -3919" />
    </vehicle>
    <vehicle id="car91" type="car" depart="63.70" departLane="best" departSpeed="max">
        <route edges="-4892 -2510 -2373 -552 -307 -290 -174 -159 22 30 2261 -1733" />
    </vehicle>
    <vehicle id="car92" type="car" depart="64.40" departLane="best" departSpeed="max">
        <route edges="-4769 -3971 -3927 3919 -2496 -412 422 701 927" />
    </vehicle>
    <vehicle id="car93" type="car" depart="65.10" departLane="best" departSpeed="max">
        <route edges="-5484 -5016 -4206 4204 -3960 -2889 -2731 2483 3248 3404 -1504 -1468 -411 -7 17" />
    </vehicle>
    <vehicle id="car94" type="car" depart="65.80" departLane="best" departSpeed="max">
        <route edges="718 -749 -701 -422 -17 3 152 972" />
    </vehicle>
    <vehicle id="car95" type="car" depart="66.50" departLane="best" departSpeed="max">
        <route edges="-5847 -4203 -3657 3675 4204 -3960 -2889 -2731 2483 3248 3404 4644" />
    </vehicle>
    <vehicle id="car96" type="car" depart="67.20" departLane="best" departSpeed="max">
        <route edges="-3018 -2745 -2506 -2373 -552 -307 -290 -174 -159 -280 782 1454 1725 3512 3892 4775 -5228" />
    </vehicle>
    <vehicle id="car97" type="car" depart="67.90" departLane="best" departSpeed="max">
        <route edges="782 -972 -152 -3 7 411 1468 1504 -2367 2373 2506 2745 3008 3538" />
    </vehicle>
    <vehicle id="car98" type="car" depart="68.60" departLane="best" departSpeed="max">
        <route edges="-5723 -5001 -4646 -3655 -2776 -2751 -3129 3128 3366 3398 -3514 -3919 3927 3971 4769" />
    </vehicle>
    <vehicle id="car99" type="car" depart="69.30" departLane="best" departSpeed="max">
        <route edges="-1725 -1454 -782 280 159 174 290 307 552 2373 2506 2745 3018 3540" />
    </vehicle>
    <vehicle id="car100" type="car" depart="70.00" departLane="best" departSpeed="max">
        <route edges="-558 -307 -290 436 793 -807 -426 412 2496 3514 -3398 -3366 3392 5493" />
    </vehicle>
    <vehicle id="bus4" type="bus_bus" depart="70.00" departLane="best" departSpeed="max">
        <route edges="-1454 -782 280 -5 17 422 701 927 1095 1607 1612 1942" />
    </vehicle>
    <vehicle id="car101" type="car" depart="70.70" departLane="best" departSpeed="max">
        <route edges="-305 -290 436 793 -807 -719 735" />
    </vehicle>
    <vehicle id="car102" type="car" depart="71.40" departLane="best" departSpeed="max">
        <route edges="-749 -701 -422 -17 5 22 28 984 1230 3934 3980" />
    </vehicle>
    <vehicle id="car103" type="car" depart="72.10" departLane="best" departSpeed="max">
        <route edges="-3546 -3018 -2745 -2506 -2373 -552 -307 -290 -174 -159 22 30 -1222 -984 -28" />
    </vehicle>
    <vehicle id="car104" type="car" depart="72.80" departLane="best" departSpeed="max">
        <route edges="4523 -4769 -3971 -3927 3919 -2496 -412 422 701 749 752 802 968 2731 2889 3960 -4204" />
    </vehicle>
    <vehicle id="car105" type="car" depart="73.50" departLane="best" departSpeed="max">
        <route edges="-749 -701 -422 -17 3 152 1449 3883 3888" />
    </vehicle>
    <vehicle id="truck7" type="truck_truck" depart="73.50" departLane="best" departSpeed="max">
        <route edges="-2264 -1733 -279 -154 -3 17 422 701 927 1095 1607 1610 2751 2776 3675 4206 5016 5488" />
    </vehicle>
    <vehicle id="moto7" type="moto_motorcycle" depart="73.50" departLane="best" departSpeed="max">
        <route edges="3934 3986 4533 4781 -2264 -1733 -279 -154 -3 7 411 1468 1504 4644" />
    </vehicle>
    <vehicle id="car106" type="car" depart="74.20" departLane="best" departSpeed="max">
        <route edges="-5224 -3969 -3927 3919 -2496 -412 426 807 -793 -436 290 307 552 2373 2506 2745 3018 3540" />
    </vehicle>
    <vehicle id="car107" type="car" depart="74.90" departLane="best" departSpeed="max">
        <route edges="-5611 -5352 -4892 -2510 -2373 -552 -307 -290 436 793 -807 -426 412 2496 3514 -3398 -3366 3372 5852" />
    </vehicle>
    <vehicle id="car108" type="car" depart="75.60" departLane="best" departSpeed="max">
        <route edges="-3514 -2496 -412 426 807 -793 1468 1504 4644" />
    </vehicle>
    <vehicle id="car109" type="car" depart="76.30" departLane="best" departSpeed="max">
        <route edges="-3655 -2776 -2619 1942 -934 928 1485" />
    </vehicle>
    <vehicle id="car110" type="car" depart="77.00" departLane="best" departSpeed="max">
        <route edges="154 279 1733 2264 -4781 4785 -5345" />
    </vehicle>
    <vehicle id="car111" type="car" depart="77.70" departLane="best" departSpeed="max">
        <route edges="-40 -22 -5 17 412 2496 -3919 4523 4772" />
    </vehicle>
    <vehicle id="car112" type="car" depart="78.40" departLane="best" departSpeed="max">
        <route edges="-2261 -30 -22 159 174 290 307 552 2373 2506" />
    </vehicle>
    <vehicle id="car113" type="car" depart="79.10" departLane="best" departSpeed="max">
        <route edges="984 1222 -30 -22 -5 3 152 972" />
    </vehicle>
    <vehicle id="car114" type="car" depart="79.80" departLane="best" departSpeed="max">
        <route edges="-2261 -30 -22 -5 17 412 2496 -3919 4523 -4769 -3971 -3927" />
    </vehicle>
    <vehicle id="car115" type="car" depart="80.50" departLane="best" departSpeed="max">
        <route edges="-3927 3919 3514 -3398 -3366 -3128 3129 2751 2776 3657 4203 5847" />
    </vehicle>
    <vehicle id="car116" type="car" depart="81.20" departLane="best" departSpeed="max">
        <route edges="3892 4775 -5228 -3899 -40 -22 -5 17 426" />
    </vehicle>
    <vehicle id="car117" type="car" depart="81.90" departLane="best" departSpeed="max">
        <route edges="1468 1502 -1485 -928 934 -1942 -1612 -1472 2777 -2725 -1111" />
    </vehicle>
    <vehicle id="car118" type="car" depart="82.60" departLane="best" departSpeed="max">
        <route edges="3655 3946 -3910 -3657 -2776 -2619 -1612 -1472 -1105 -927 -701 -422 -17 5 22 40 1733 2264 -4781 4785 -5345" />
    </vehicle>
    <vehicle id="car119" type="car" depart="83.30" departLane="best" departSpeed="max">
        <route edges="1502 -1485 -928 934 -1942 -1612 1610 -3129 3128 3372 5852" />
    </vehicle>
    <vehicle id="car120" type="car" depart="84.00" departLane="best" departSpeed="max">
        <route edges="-2993 -1502 -1468 -411 -7 5 22 40 -279" />
    </vehicle>
    <vehicle id="truck8" type="truck_truck" depart="84.00" departLane="best" departSpeed="max">
        <route edges="-22 -5 17 422 701 927 1095 1607 1610 2751 -2619" />
    </vehicle>
    <vehicle id="moto8" type="moto_motorcycle" depart="84.00" departLane="best" departSpeed="max">
        <route edges="-2264 -1733 -279 -154 152" />
    </vehicle>
    <vehicle id="car121" type="car" depart="84.70" departLane="best" departSpeed="max">
        <route edges="-2751 -3129 3128 3366" />
    </vehicle>
    <vehicle id="car122" type="car" depart="85.40" departLane="best" departSpeed="max">
        <route edges="-3953 -3910 -3657 3675 4204 -3960 -2889 -2731 2483 3248 3404 -2367 2373 2506 2745 3018 3546" />
    </vehicle>
    <vehicle id="car123" type="car" depart="86.10" departLane="best" departSpeed="max">
        <route edges="2500 -1230 -984 -28 40 3899 5228 -4775 -3892" />
    </vehicle>
    <vehicle id="car124" type="car" depart="86.80" departLane="best" departSpeed="max">
        <route edges="1105 1472 -1607 -1095 -927 -701 -422 -17 5 22 40 1733 2264 -4781 -4533" />
    </vehicle>
    <vehicle id="car125" type="car" depart="87.50" departLane="best" departSpeed="max">
        <route edges="-5493 -3392 -3128 3129 -1610 1612 1942 -934 928 1485 -1502 1504 -2367 2373 2510 4892 5352 5615" />
    </vehicle>
    <vehicle id="bus5" type="bus_bus" depart="87.50" departLane="best" departSpeed="max">
        <route edges="-4659 -3953 -3946 -3655 -2776 -2751 -3129 3128 3392 5493" />
    </vehicle>
    <vehicle id="car126" type="car" depart="88.20" departLane="best" departSpeed="max">
        <route edges="3934 3986 4533 4781 -2264 -1733 -279 280 159 174 290 307 552 2373 2506 2745 3008 3532 -4892 -2510" />
    </vehicle>
    <vehicle id="car127" type="car" depart="88.90" departLane="best" departSpeed="max">
        <route edges="-5224 -3969 -3927 -3888 -3508 3512 3890 5228 -4775" />
    </vehicle>
    <vehicle id="car128" type="car" depart="89.60" departLane="best" departSpeed="max">
        <route edges="-1105 -927 -701 -422 426 807 -793 -436 290 307 552 2373 2510 4892" />
    </vehicle>
    <vehicle id="car129" type="car" depart="90.30" departLane="best" departSpeed="max">
        <route edges="1111 3137 3398 -3514 -2496 -299 154 279 1733 2264 -4781 -4533" />
    </vehicle>
    <vehicle id="car130" type="car" depart="91.00" departLane="best" departSpeed="max">
        <route edges="2777 -2725 -1111 -927 -701 703 735 805 1951 3248" />
    </vehicle>
    <vehicle id="car131" type="car" depart="91.70" departLane="best" departSpeed="max">
        <route edges="-5228 -3899 -40 30 -1222" />
    </vehicle>
    <vehicle id="car132" type="car" depart="92.40" departLane="best" departSpeed="max">
        <route edges="-2264 -2261 -1222 1230 3934 3982 5608" />
    </vehicle>
    <vehicle id="car133" type="car" depart="93.10" departLane="best" departSpeed="max">
        <route edges="4769 -4523 3919 3514 -3398 -3366 -3128 3129" />
    </vehicle>
    <vehicle id="car134" type="car" depart="93.80" departLane="best" departSpeed="max">
        <route edges="3892 4775 -5228 -3899 -40 -22 159 174 290 307 552 2373 2506 2745 3018 3540" />
    </vehicle>
    <vehicle id="car135" type="car" depart="94.50" departLane="best" departSpeed="max">
        <route edges="-3 17 422 701 927 1095 1607 1610 2751 2776 3675 4204 -3960 -2889" />
    </vehicle>
    <vehicle id="truck9" type="truck_truck" depart="94.50" departLane="best" departSpeed="max">
        <route edges="719 -426 422 701 749 752 802 968 2731 2889 3960 -4204 -3675 -2776" />
    </vehicle>
    <vehicle id="moto9" type="moto_motorcycle" depart="94.50" departLane="best" departSpeed="max">
        <route edges="22 40 -279 -154 -3 17 422 701 927 1095 1607 1610 2751 2776 3657 4203 5847" />
    </vehicle>
    <vehicle id="car136" type="car" depart="95.20" departLane="best" departSpeed="max">
        <route edges="-3980 -3934 -1230 -984 -28 -22 159 174 290 307 552 2373 2510 4892 5352 5615" />
    </vehicle>
    <vehicle id="car137" type="car" depart="95.90" departLane="best" departSpeed="max">
        <route edges="3398 -3514 -2496 -412 422 701 927 1111 2725 2779 3128 3392 5493" />
    </vehicle>
    <vehicle id="car138" type="car" depart="96.60" departLane="best" departSpeed="max">
        <route edges="4647 -4203 -3657 -2776 -2751 -3129 3128 3366 3398 -3514 -3919" />
    </vehicle>
    <vehicle id="car139" type="car" depart="97.30" departLane="best" departSpeed="max">
        <route edges="-3888 -3883 -1449 -152 -3 7 411 1468 1504 -2367 2373 2510 4892 -3532 -3008 -2745" />
    </vehicle>
    <vehicle id="car140" type="car" depart="98.00" departLane="best" departSpeed="max">
        <route edges="3129 -1610 -1607 -1095 -927 -701 -422 -17 5 22 28 984 1230 3934 3982 5608" />
    </vehicle>
    <vehicle id="car141" type="car" depart="98.70" departLane="best" departSpeed="max">
        <route edges="-5001 -4646 -3655 -2776 -2751 -3129 3128 3366 3398 -3514 -3919 -3888 -3508 3512 3890" />
    </vehicle>
    <vehicle id="car142" type="car" depart="99.40" departLane="best" departSpeed="max">
        <route edges="-3018 -2745 -2506 -2373 2367 -3404 -3248 -2483 2731 2889 3960 -4204 -3675 3657 4203 5847" />
    </vehicle>
    <vehicle id="car143" type="car" depart="100.10" departLane="best" departSpeed="max">
        <route edges="3986 4533 4781 -2264 -1733 -279 -154 -3 17 422 701 749 752 796" />
    </vehicle>
    <vehicle id="car144" type="car" depart="100.80" departLane="best" departSpeed="max">
        <route edges="3514 -3398 -3137 -1111 -927 -701 -422 -17 5 22 28 984 1230 3934 3982 5608" />
    </vehicle>
    <vehicle id="car145" type="car" depart="101.50" departLane="best" departSpeed="max">
        <route edges="-1472 2777 2779 3129 2751 2776 3655 3946 3953 4659" />
    </vehicle>
    <vehicle id="car146" type="car" depart="102.20" departLane="best" departSpeed="max">
        <route edges="-422 426 -719 735 805 -928 934 -1942 2619 2776 3657 4203 5847" />
    </vehicle>
    <vehicle id="car147" type="car" depart="102.90" departLane="best" departSpeed="max">
        <route edges="3514 -3398 -3366 -3128 3129 2751 2776 3657 4203 -4647 4651 -5459 -5005 -4646" />
    </vehicle>
    <vehicle id="car148" type="car" depart="103.60" departLane="best" departSpeed="max">
        <route edges="3248 -3402 -1485 -928 934 2882 2889 3960 -4204 -3675 -2776" />
    </vehicle>
    <vehicle id="car149" type="car" depart="104.30" departLane="best" departSpeed="max">
        <route edges="412 2496 3514 -3398 -3366 3392 5493" />
    </vehicle>
    <vehicle id="car150" type="car" depart="105.00" departLane="best" departSpeed="max">
        <route edges="-3540 -3018 3008 3532 5352" />
    </vehicle>
    <vehicle id="bus6" type="bus_bus" depart="105.00" departLane="best" departSpeed="max">
        <route edges="-5723 -5001 -4646 -3655 -2776 -2751 -3129 3128 3366 3398 -3514 -3919 4523 4772" />
    </vehicle>
    <vehicle id="truck10" type="truck_truck" depart="105.00" departLane="best" departSpeed="max">
        <route edges="-968 -802 -752 -749 -701 -422 -17 5 -280 782" />
    </vehicle>
    <vehicle id="moto10" type="moto_motorcycle" depart="105.00" departLane="best" departSpeed="max">
        <route edges="-307 -290 436 793 -807 -719 -703 -422" />
    </vehicle>
    <vehicle id="car151" type="car" depart="105.70" departLane="best" departSpeed="max">
        <route edges="-5484 -5016 -4206 -3675 3657 4203 -4647 4651 -5459" />
    </vehicle>
    <vehicle id="car152" type="car" depart="106.40" departLane="best" departSpeed="max">
        <route edges="-4206 4204 -3960 -2889 -2731 2483 3248 3404 -2367 -552 558" />
    </vehicle>
    <vehicle id="car153" type="car" depart="107.10" departLane="best" departSpeed="max">
        <route edges="752 796 -735 -703 -422 -17 3 154 279 1733 2264 -4781" />
    </vehicle>
    <vehicle id="car154" type="car" depart="107.80" departLane="best" departSpeed="max">
        <route edges="1230 -2500 -2264 -1733 -279 -154 152 1449 1488" />
    </vehicle>
    <vehicle id="car155" type="car" depart="108.50" departLane="best" departSpeed="max">
        <route edges="805 1485 -1502 -1468 -436 290 305" />
    </vehicle>
    <vehicle id="car156" type="car" depart="109.20" departLane="best" departSpeed="max">
        <route edges="5479 -5721 -5001 -4646 -3655 -2776 -2619 -1612 -1472 -1105 -927 -701 -422 -17 5 22 40 -279" />
    </vehicle>
    <vehicle id="car157" type="car" depart="109.90" departLane="best" departSpeed="max">
        <route edges="735 805 -928 934 -1942 2619 2776 3657 4203 -4647 4651 -5459 -5005 -4646" />
    </vehicle>
    <vehicle id="car158" type="car" depart="110.60" departLane="best" departSpeed="max">
        <route edges="-2776 -2619 1942 -934 928 1951" />
    </vehicle>
    <vehicle id="car159" type="car" depart="111.30" departLane="best" departSpeed="max">
        <route edges="2725 -2777 1472 1612 1942 -934 928 1485 -1502 1504 -2367 2373 2506 2745 3008 3538 -5611" />
    </vehicle>
    <vehicle id="car160" type="car" depart="112.00" departLane="best" departSpeed="max">
        <route edges="-4772 -4523 3919 -2496 -412 426 807 -793 -436 290 307 552 2373 2506 2745 3008 3532" />
    </vehicle>
    <vehicle id="car161" type="car" depart="112.70" departLane="best" departSpeed="max">
        <route edges="-3892 -3512 3508 3888 4523" />
    </vehicle>
    <vehicle id="car162" type="car" depart="113.40" departLane="best" departSpeed="max">
        <route edges="-1095 1105 1472 1612 2619 2776 3657 4203 5847" />
    </vehicle>
    <vehicle id="car163" type="car" depart="114.10" departLane="best" departSpeed="max">
        <route edges="-5721 -5001 -4646 -3655 -2776 -2619 1942 -934 928 1485 -1502 1504 4644" />
    </vehicle>
    <vehicle id="car164" type="car" depart="114.80" departLane="best" departSpeed="max">
        <route edges="2777 -2725 -1111 -927 -701 -422 -17 5 22 28 984 1230 3934 3980" />
    </vehicle>
    <vehicle id="car165" type="car" depart="115.50" departLane="best" departSpeed="max">
        <route edges="-4659 -3953 -3946 -3655 -2776 -2619 -1612 -1472 -1105 -927 -701 -422 -17 3 154 279 -40 -22" />
    </vehicle>
    <vehicle id="truck11" type="truck_truck" depart="115.50" departLane="best" departSpeed="max">
        <route edges="-1504 -1468 -411 -7 3 152 1449" />
    </vehicle>
    <vehicle id="moto11" type="moto_motorcycle" depart="115.50" departLane="best" departSpeed="max">
        <route edges="307 552 2367 -1504 -1468 793 -807 -719 735" />
    </vehicle>
    <vehicle id="car166" type="car" depart="116.20" departLane="best" departSpeed="max">
        <route edges="1502 -1485 -805 -735" />
    </vehicle>
    <vehicle id="car167" type="car" depart="116.90" departLane="best" departSpeed="max">
        <route edges="-3986 -3934 -1230 -984 -28 -22 -5 17 422 701 927 1095 1607 1610 2751 2776 3675 4206 5016 5488" />
    </vehicle>
    <vehicle id="car168" type="car" depart="117.60" departLane="best" departSpeed="max">
        <route edges="2500 3934 3986 4533 4785 -5345" />
    </vehicle>
    <vehicle id="car169" type="car" depart="118.30" departLane="best" departSpeed="max">
        <route edges="-3982 -3934 -1230 -984 -28 -22 -5 3 154" />
    </vehicle>
    <vehicle id="car170" type="car" depart="119.00" departLane="best" departSpeed="max">
        <route edges="552 2367 -1504 -1468 -411 -7 5 22 28 984 1230 3934 3980" />
    </vehicle>
    <vehicle id="car171" type="car" depart="119.70" departLane="best" departSpeed="max">
        <route edges="4651 -5459 -5005 -4646 -3655 -2776 -2619 -1612 -1472 -1105 -927 -701 -422 -17 3 152 1449 3883" />
    </vehicle>
    <vehicle id="car172" type="car" depart="120.40" departLane="best" departSpeed="max">
        <route edges="-3980 -3934 -1230 -984 -28 -22 -5 17 422 701 927 1111 3137" />
    </vehicle>
    <vehicle id="car173" type="car" depart="121.10" departLane="best" departSpeed="max">
        <route edges="-1095 -927 -701 -422 -17 7 144 -159 -5" />
    </vehicle>
    <vehicle id="car174" type="car" depart="121.80" departLane="best" departSpeed="max">
        <route edges="-5239 -5228 -3899 -40 -22 159 174 290 307 552 2373 2506 2745 3008 3538" />
    </vehicle>
    <vehicle id="car175" type="car" depart="122.50" departLane="best" departSpeed="max">
        <route edges="-5239 -4775 -3892 -3512 3508 3888 4523 -4769 -3971 -3927" />
    </vehicle>
    <vehicle id="bus7" type="bus_bus" depart="122.50" departLane="best" departSpeed="max">
        <route edges="-5239 -4775 -3892 -3512" />
    </vehicle>
    <vehicle id="car176" type="car" depart="123.20" departLane="best" departSpeed="max">
        <route edges="-5488 -5016 -4206 4204 -3960 -2889 -2731 2483 3248 3404 -2367 2373 2510 4892 5352 5615" />
    </vehicle>
    <vehicle id="car177" type="car" depart="123.90" departLane="best" departSpeed="max">
        <route edges="3398 -3514 -2496 -412 422 703 735 805 1951 3248 -3402" />
    </vehicle>
    <vehicle id="car178" type="car" depart="124.60" departLane="best" departSpeed="max">
        <route edges="-2496 -412 422 703 735 805 1485 2993" />
    </vehicle>
    <vehicle id="car179" type="car" depart="125.30" departLane="best" departSpeed="max">
        <route edges="3655 3946 -3910 -3657 -2776 -2751 -3129 3128 3366 3398 -3514 -3919 4523 4772" />
    </vehicle>
    <vehicle id="car180" type="car" depart="126.00" departLane="best" departSpeed="max">
        <route edges="159 174 436 1468 1502 -1485 -928 934 -1942 2619 2776 3675 4204 -3960" />
    </vehicle>
    <vehicle id="truck12" type="truck_truck" depart="126.00" departLane="best" departSpeed="max">
        <route edges="-5488 -5016 -4206 -3675 3655 4646 5001 5723" />
    </vehicle>
    <vehicle id="moto12" type="moto_motorcycle" depart="126.00" departLane="best" departSpeed="max">
        <route edges="-4772 -4523 3919 -2496 -412 426 807 -793 -436 290 307 558" />
    </vehicle>
    <vehicle id="car181" type="car" depart="126.70" departLane="best" departSpeed="max">
        <route edges="-3508 -1725 -1454 -782 280 -5 17 422 701 927 1095 1607 -1472" />
    </vehicle>
    <vehicle id="car182" type="car" depart="127.40" departLane="best" departSpeed="max">
        <route edges="3946 -3910 -3657 -2776 -2619 -1612 -1472 -1105 -927 -701 -422 -17 5 -280 279 1733 -2261" />
    </vehicle>
    <vehicle id="car183" type="car" depart="128.10" departLane="best" departSpeed="max">
        <route edges="-5224 -3969 -3927 3919 3514 -3398 -3366 -3128 3129 2751 2776 3657 3910" />
    </vehicle>
    <vehicle id="car184" type="car" depart="128.80" departLane="best" departSpeed="max">
        <route edges="-3402 -1485 -928 934 2882 2889 3960 -4204 4206" />
    </vehicle>
    <vehicle id="car185" type="car" depart="129.50" departLane="best" departSpeed="max">
        <route edges="-552 -307 -290 436 1468 1502 -1485 -928 934 -1942 2619 2776 3655 3946 3953 4647 -4203" />
    </vehicle>
    <vehicle id="car186" type="car" depart="130.20" departLane="best" departSpeed="max">
        <route edges="28 984 1222 -30 -22 159 174 290 307 552 2373 2510 4892" />
    </vehicle>
    <vehicle id="car187" type="car" depart="130.90" departLane="best" departSpeed="max">
        <route edges="-2751 -1610 -1607 -1095 -927 -701 -422 -17 5 -280 782 1454 1725" />
    </vehicle>
    <vehicle id="car188" type="car" depart="131.60" departLane="best" departSpeed="max">
        <route edges="-3129 -2779 -2725 -1111 -927 -701 703 718" />
    </vehicle>
    <vehicle id="car189" type="car" depart="132.30" departLane="best" departSpeed="max">
        <route edges="-5608 -3982 -3934 -1230 -984 -28 -22 -5 17 422 701 749 752 802 934 -1942 -1612" />
    </vehicle>
    <vehicle id="car190" type="car" depart="133.00" departLane="best" departSpeed="max">
        <route edges="-3888 -3883 -1449 -152 299 2496 3514 -3398 -3366 3392 5493" />
    </vehicle>
    <vehicle id="car191" type="car" depart="133.70" departLane="best" departSpeed="max">
        <route edges="-5484 -5016 -4206 -3675 -2776 -2619 -1612 -1472 -1105 -927 -701 -422 -17 5 22 40 3899 5228 5239" />
    </vehicle>
    <vehicle id="car192" type="car" depart="134.40" departLane="best" departSpeed="max">
        <route edges="152 972 -782 280 -5 17 422 701 749 752 802 928" />
    </vehicle>
    <vehicle id="car193" type="car" depart="135.10" departLane="best" departSpeed="max">
        <route edges="-749 -701 -422 -17 7" />
    </vehicle>
    <vehicle id="car194" type="car" depart="135.80" departLane="best" departSpeed="max">
        <route edges="4523 -4769 -3971 -3927 3919 3514 -3398 -3366 -3128 3129 2751 2776 3675" />
    </vehicle>
    <vehicle id="car195" type="car" depart="136.50" departLane="best" departSpeed="max">
        <route edges="2500 -1230 -984 -28 -22 -5 7 411 1468 1502 2993" />
    </vehicle>
    <vehicle id="truck13" type="truck_truck" depart="136.50" departLane="best" departSpeed="max">
        <route edges="-3392 3366 3398 -3514 -2496 -412 426 807 -793 -436" />
    </vehicle>
    <vehicle id="moto13" type="moto_motorcycle" depart="136.50" departLane="best" departSpeed="max">
        <route edges="2779 3128 3366 3398 -3514 -3919 3927 3969" />
    </vehicle>
    <vehicle id="car196" type="car" depart="137.20" departLane="best" departSpeed="max">
        <route edges="3890 -3899 -40 -22 -5 17 422 701 927 1111 3137" />
    </vehicle>
    <vehicle id="car197" type="car" depart="137.90" departLane="best" departSpeed="max">
        <route edges="4646 5005 5459 -4651 4659" />
    </vehicle>
    <vehicle id="car198" type="car" depart="138.60" departLane="best" departSpeed="max">
        <route edges="-5488 -5016 -4206 -3675 -2776 -2751 -3129 3128 3366 3398 -3514 -3919 3927 3971 4769 -4523" />
    </vehicle>
    <vehicle id="car199" type="car" depart="139.30" departLane="best" departSpeed="max">
        <route edges="-3883 -1449 -152 -3 5 22 28 984 1230 3934" />
    </vehicle>
    <vehicle id="car200" type="car" depart="140.00" departLane="best" departSpeed="max">
        <route edges="3 154 280 159 174 290 307 552 2373 2506 2745 3008" />
    </vehicle>
    <vehicle id="bus8" type="bus_bus" depart="140.00" departLane="best" departSpeed="max">
        <route edges="-4659 -3953 -3946 -3655 -2776 -2619" />
    </vehicle>
    <vehicle id="car201" type="car" depart="140.70" departLane="best" departSpeed="max">
        <route edges="-972 1449 3883 3888 4523 -4769" />
    </vehicle>
    <vehicle id="car202" type="car" depart="141.40" departLane="best" departSpeed="max">
        <route edges="-2367 -552 -307 -290 -174 -159 -5" />
    </vehicle>
    <vehicle id="car203" type="car" depart="142.10" departLane="best" departSpeed="max">
        <route edges="-3946 -3655 -2776 -2619 -1612 -1472 -1105 -927 -701" />
    </vehicle>
    <vehicle id="car204" type="car" depart="142.80" departLane="best" departSpeed="max">
        <route edges="-5723 -5001 -4646 -3655 -2776 -2619 -1612 -1472 -1105 -927 -701 -422 -17 5 22 28 984 1222 -30" />
    </vehicle>
    <vehicle id="car205" type="car" depart="143.50" departLane="best" departSpeed="max">
        <route edges="-3546 -3018 -2745 -2506 -2373 2367 -1504 1502 -1485 -928 934 -1942 2619 2776 3675 4204" />
    </vehicle>
    <vehicle id="car206" type="car" depart="144.20" departLane="best" departSpeed="max">
        <route edges="2264 2500 -1230 -984 -28 -22 -5 17 422 701 749 752 802 934 -1942" />
    </vehicle>
    <vehicle id="car207" type="car" depart="144.90" departLane="best" departSpeed="max">
        <route edges="-5001 -4646 -3655 -2776 -2751 -3129 3128" />
    </vehicle>
    <vehicle id="car208" type="car" depart="145.60" departLane="best" departSpeed="max">
        <route edges="-5224 -3969 -3927 3919 3514 -3398 -3366 -3128 3129 2751 2776 3655 3946 -3910" />
    </vehicle>
    <vehicle id="car209" type="car" depart="146.30" departLane="best" departSpeed="max">
        <route edges="-5224 -3969 -3927 3919 -2496 -412 426 807 -793 -436 290 307 552 2373 2510 4892 5352 5615" />
    </vehicle>
    <vehicle id="car210" type="car" depart="147.00" departLane="best" departSpeed="max">
        <route edges="-703 701 927 1095 1607 1610 2751 2776 3675 4204" />
    </vehicle>
    <vehicle id="truck14" type="truck_truck" depart="147.00" departLane="best" departSpeed="max">
        <route edges="-3883 -1449 -152 299 2496 3514 -3398 -3366 -3128 3129 -1610" />
    </vehicle>
    <vehicle id="moto14" type="moto_motorcycle" depart="147.00" departLane="best" departSpeed="max">
        <route edges="40 -279 -154 -3 17 422 701 927 1095 1607 1610 2751 2776 3657 4203 -4647 4651" />
    </vehicle>
    <vehicle id="car211" type="car" depart="147.70" departLane="best" departSpeed="max">
        <route edges="-4772 -4523 3919 3514 -3398 -3137 -1111" />
    </vehicle>
    <vehicle id="car212" type="car" depart="148.40" departLane="best" departSpeed="max">
        <route edges="-4644 -1504 -1468 793 -807 -426 412 2496 -3919 4523 4772" />
    </vehicle>
    <vehicle id="car213" type="car" depart="149.10" departLane="best" departSpeed="max">
        <route edges="3960 -4204 -3675 -2776 -2619 -1612 -1472 -1105 -927 -701 703" />
    </vehicle>
    <vehicle id="car214" type="car" depart="149.80" departLane="best" departSpeed="max">
        <route edges="-5224 -3969 3971 4769" />
    </vehicle>
    <vehicle id="car215" type="car" depart="150.50" departLane="best" departSpeed="max">
        <route edges="-5723 -5001 -4646 -3655 3675 4204 -3960 -2889 -2731 2483 3248 3404 -2367 2373 2506 2745 3018 3546" />
    </vehicle>
    <vehicle id="car216" type="car" depart="151.20" departLane="best" departSpeed="max">
        <route edges="-3540 -3018 -2745 -2506 -2373 2367 -3404 -3248 -2483 2731 2889 3960 -4204 -3675 3657 3910 -3946" />
    </vehicle>
    <vehicle id="car217" type="car" depart="151.90" departLane="best" departSpeed="max">
        <route edges="-5239 -4775 -3892 -3512 -1725 -1488" />
    </vehicle>
    <vehicle id="car218" type="car" depart="152.60" departLane="best" departSpeed="max">
        <route edges="-436 -174 -159 22 28 984 1230 3934 3982" />
    </vehicle>
    <vehicle id="car219" type="car" depart="153.30" departLane="best" departSpeed="max">
        <route edges="-5 17 412 2496 3514 -3398" />
    </vehicle>
    <vehicle id="car220" type="car" depart="154.00" departLane="best" departSpeed="max">
        <route edges="-5488 -5016 -4206 4204 -3960 -2889" />
    </vehicle>
    <vehicle id="car221" type="car" depart="154.70" departLane="best" departSpeed="max">
        <route edges="-4775 -3892 -3512 3508 -3883 -1449 -152 -3 7 411 1468 1502 3402" />
    </vehicle>
    <vehicle id="car222" type="car" depart="155.40" departLane="best" departSpeed="max">
        <route edges="-1485 -928 934 -1942 2619 2776 3655 3946 3953" />
    </vehicle>
    <vehicle id="car223" type="car" depart="156.10" departLane="best" departSpeed="max">
        <route edges="-2993 3402 3404 -2367 2373 2510" />
    </vehicle>
    <vehicle id="car224" type="car" depart="156.80" departLane="best" departSpeed="max">
        <route edges="-1612 -1472 -1105 -927 -701 -422 -17 5 22 28 984 1222" />
    </vehicle>
    <vehicle id="car225" type="car" depart="157.50" departLane="best" departSpeed="max">
        <route edges="-3538 -3008 -2745 -2506 -2373 2367 -3404 -3248 -2483 -968 -802 -752 -718" />
    </vehicle>
    <vehicle id="bus9" type="bus_bus" depart="157.50" departLane="best" departSpeed="max">
        <route edges="-5608 -3982 -3934 -1230 -984 -28 -22 -5 17 422 701 749 752 802 968 2731 2889" />
    </vehicle>
    <vehicle id="truck15" type="truck_truck" depart="157.50" departLane="best" departSpeed="max">
        <route edges="159 174 290 307 552 2373 2510 4892 5352" />
    </vehicle>
    <vehicle id="moto15" type="moto_motorcycle" depart="157.50" departLane="best" departSpeed="max">
        <route edges="3514 -3398 -3366 -3128 3129 2751 2776 3655 3946 3953" />
    </vehicle>
    <vehicle id="car226" type="car" depart="158.20" departLane="best" departSpeed="max">
        <route edges="290 307 552 2367 -1504 -1468 -411 -7 5 22 28 984 1222" />
    </vehicle>
    <vehicle id="car227" type="car" depart="158.90" departLane="best" departSpeed="max">
        <route edges="280 -5 17 422 701 927 1095 1607 1610 2751 2776 3675 4206 5016 5484" />
    </vehicle>
    <vehicle id="car228" type="car" depart="159.60" departLane="best" departSpeed="max">
        <route edges="-3890 -3512 3508 -3883 -1449 -152 -3 7 411 1468 1504 -3404 -3248 -2483" />
    </vehicle>
    <vehicle id="car229" type="car" depart="160.30" departLane="best" departSpeed="max">
        <route edges="-1454 -782 280 159 174 290 307" />
    </vehicle>
    <vehicle id="car230" type="car" depart="161.00" departLane="best" departSpeed="max">
        <route edges="984 1222 -30 -22 -5 7 411 1468 1502 -1485 -805" />
    </vehicle>
    <vehicle id="car231" type="car" depart="161.70" departLane="best" departSpeed="max">
        <route edges="1454 -1488 -1449 -152 -3 17 422 701 927 1095 1607 1610 2751 2776 3675 4206 5016" />
    </vehicle>
    <vehicle id="car232" type="car" depart="162.40" departLane="best" departSpeed="max">
        <route edges="1454 1725 3508 3888 4523 4772" />
    </vehicle>
    <vehicle id="car233" type="car" depart="163.10" departLane="best" departSpeed="max">
        <route edges="7 144 -159 -280 279 3899 -3890" />
    </vehicle>
    <vehicle id="car234" type="car" depart="163.80" departLane="best" departSpeed="max">
        <route edges="-1454 -782 -154 299 2496 3514 -3398 -3137" />
    </vehicle>
    <vehicle id="car235" type="car" depart="164.50" departLane="best" departSpeed="max">
        <route edges="-2889 -2731 2483 -1951 -805 -735 -703 -422 -17 5 22 28 984 1230 3934 3980" />
    </vehicle>
    <vehicle id="car236" type="car" depart="165.20" departLane="best" departSpeed="max">
        <route edges="-5847 -4647 -3953 -3946" />
    </vehicle>
    <vehicle id="car237" type="car" depart="165.90" departLane="best" departSpeed="max">
        <route edges="22 28 984 1230 3934 3986 4533 4781" />
    </vehicle>
    <vehicle id="car238" type="car" depart="166.60" departLane="best" departSpeed="max">
        <route edges="-305 307 552 2373 2506 2745 3018 3546" />
    </vehicle>
    <vehicle id="car239" type="car" depart="167.30" departLane="best" departSpeed="max">
        <route edges="279 -40 -22 -5 17 412 2496 3514 -3398 -3366 -3128 -2779" />
    </vehicle>
    <vehicle id="car240" type="car" depart="168.00" departLane="best" departSpeed="max">
        <route edges="3655 3946 -3910 -3657 -2776 -2619 -1612 -1472 -1105 -927 749" />
    </vehicle>
    <vehicle id="truck16" type="truck_truck" depart="168.00" departLane="best" departSpeed="max">
        <route edges="-5239 -4775 -3892 -3512 3508 -3883 -1449 -152" />
    </vehicle>
    <vehicle id="moto16" type="moto_motorcycle" depart="168.00" departLane="best" departSpeed="max">
        <route edges="-735 -703 -422 -17 5 22 30 2261 -1733" />
    </vehicle>
    <vehicle id="car241" type="car" depart="168.70" departLane="best" departSpeed="max">
        <route edges="-2776 -2619 -1612 -1472" />
    </vehicle>
    <vehicle id="car242" type="car" depart="169.40" departLane="best" departSpeed="max">
        <route edges="2496 -3919 -3888 -3883 -1449 -152 -3 7 411 1468 1504 -2367" />
    </vehicle>
    <vehicle id="car243" type="car" depart="170.10" departLane="best" departSpeed="max">
        <route edges="-2731 2483 -1951 -805 -735 -703 -422 -17 5" />
    </vehicle>
    <vehicle id="car244" type="car" depart="170.80" departLane="best" departSpeed="max">
        <route edges="3946 -3910 -3657 3675 4204 -3960 -2889 -2731 2483 3248 3404 -2367 2373 2506 2745 3018 3546" />
    </vehicle>
    <vehicle id="car245" type="car" depart="171.50" departLane="best" departSpeed="max">
        <route edges="-280 -154 299 -412 426 807" />
    </vehicle>
    <vehicle id="car246" type="car" depart="172.20" departLane="best" departSpeed="max">
        <route edges="3129 -1610 1612 1942 -934 -802" />
    </vehicle>
    <vehicle id="car247" type="car" depart="172.90" departLane="best" departSpeed="max">
        <route edges="-5228 -3899 -40 -22 -5 17 422 701 927 1095" />
    </vehicle>
    <vehicle id="car248" type="car" depart="173.60" departLane="best" departSpeed="max">
        <route edges="-2751 -1610 -1607 -1095 -927 -701 703 735" />
    </vehicle>
    <vehicle id="car249" type="car" depart="174.30" departLane="best" departSpeed="max">
        <route edges="1105 1472 1612 2619 2776 3675 4206 5016 5484" />
    </vehicle>
    <vehicle id="car250" type="car" depart="175.00" departLane="best" departSpeed="max">
        <route edges="2367 -1504 1502 -1485 1951" />
    </vehicle>
    <vehicle id="bus10" type="bus_bus" depart="175.00" departLane="best" departSpeed="max">
        <route edges="-558 -307 -290 436 793 -807 -426 412 2496 3514" />
    </vehicle>
    <vehicle id="car251" type="car" depart="175.70" departLane="best" departSpeed="max">
        <route edges="2745 3008 3532 -4892 -2510 -2373 -552 -307 -290 436 793 -807 -426 422 701 749" />
    </vehicle>
    <vehicle id="car252" type="car" depart="176.40" departLane="best" departSpeed="max">
        <route edges="-3946 -3655 -2776 -2619 -1612 -1472 -1105 -927 -701 -422 -17 5 22 40 3899 5228 5239" />
    </vehicle>
    <vehicle id="car253" type="car" depart="177.10" departLane="best" departSpeed="max">
        <route edges="-5721 -5001 -4646 -3655 -2776 -2619 -1612 -1472 2777 2779" />
    </vehicle>
    <vehicle id="car254" type="car" depart="177.80" departLane="best" departSpeed="max">
        <route edges="-5239 -5228 -3899 -40 -22 -5 17 422 701 927 1095 1607 1610 2751 2776 3657 4203 -4647 4651" />
    </vehicle>
    <vehicle id="car255" type="car" depart="178.50" departLane="best" departSpeed="max">
        <route edges="-3934 -1230 -984 -28 -22 -5 17 422 701 927 1111 2725 2779 3128 3392 5493" />
    </vehicle>
    <vehicle id="truck17" type="truck_truck" depart="178.50" departLane="best" departSpeed="max">
        <route edges="2483 -1951 -928 934 -1942 2619 2776 3655 3946 3953 4659" />
    </vehicle>
    <vehicle id="moto17" type="moto_motorcycle" depart="178.50" departLane="best" departSpeed="max">
        <route edges="4781 -2264 -1733 -279 -154 -3 17 422 701 927 1095 1607 1610 2751 2776 3655 4646 5001 5723" />
    </vehicle>
    <vehicle id="car256" type="car" depart="179.20" departLane="best" departSpeed="max">
        <route edges="3890 -3899 -40 28 984 1230 -2500" />
    </vehicle>
    <vehicle id="car257" type="car" depart="179.90" departLane="best" departSpeed="max">
        <route edges="-5484 -5016 -4206 -3675 3657" />
    </vehicle>
    <vehicle id="car258" type="car" depart="180.60" departLane="best" departSpeed="max">
        <route edges="-4769 -3971 -3927 -3888 -3883 -1449 -152 -3 7 411 1468 1502 -1485" />
    </vehicle>
    <vehicle id="car259" type="car" depart="181.30" departLane="best" departSpeed="max">
        <route edges="3953 4647 -4203 -3657 3675 4204 -3960 -2889 -2731 2483 3248 3404 -2367 2373 2510 4892 -3532" />
    </vehicle>
    <vehicle id="car260" type="car" depart="182.00" departLane="best" departSpeed="max">
        <route edges="-3540 -3018 -2745 -2506 -2373 -552 -307 -290 -174 -159 -280 279 3899 5228" />
    </vehicle>
    <vehicle id="car261" type="car" depart="182.70" departLane="best" departSpeed="max">
        <route edges="-4533 -3986 3982 5608" />
    </vehicle>
    <vehicle id="car262" type="car" depart="183.40" departLane="best" departSpeed="max">
        <route edges="22 40 3899 5228 -4775" />
    </vehicle>
    <vehicle id="car263" type="car" depart="184.10" departLane="best" departSpeed="max">
        <route edges="-1222 -984 -28 -22 -5 7" />
    </vehicle>
    <vehicle id="car264" type="car" depart="184.80" departLane="best" departSpeed="max">
        <route edges="-2496 -412 426 807 -793 1468 1504 4644" />
    </vehicle>
    <vehicle id="car265" type="car" depart="185.50" departLane="best" departSpeed="max">
        <route edges="-5493 -3392 3366 3398 -3514 -3919 4523 4772" />
    </vehicle>
    <vehicle id="car266" type="car" depart="186.20" departLane="best" departSpeed="max">
        <route edges="1733 -2261 -30 -22 -5 17 422 701 749 752 802 968 2731 2889 3960" />
    </vehicle>
    <vehicle id="car267" type="car" depart="186.90" departLane="best" departSpeed="max">
        <route edges="-5493 -3392 3366 3398 -3514 -3919 3927 3969 5224" />
    </vehicle>
    <vehicle id="car268" type="car" depart="187.60" departLane="best" departSpeed="max">
        <route edges="-2510 -2373 2367 -3404 -3248 -2483 2731 2889 3960 -4204 -3675 3657 4203 -4647 -3953" />
    </vehicle>
    <vehicle id="car269" type="car" depart="188.30" departLane="best" departSpeed="max">
        <route edges="174 436 1468 1502 -1485 -928 934 -1942 2619 2776 3657 4203 -4647 4651 -5459" />
    </vehicle>
    <vehicle id="car270" type="car" depart="189.00" departLane="best" departSpeed="max">
        <route edges="-701 -422 426 807 -793 -436 290 307 552 2373 2506 2745" />
    </vehicle>
    <vehicle id="truck18" type="truck_truck" depart="189.00" departLane="best" departSpeed="max">
        <route edges="3890 -3899 -40 -22 -5 17 422 701 927 1095 1607 1610 2751 2776 3657 3910" />
    </vehicle>
    <vehicle id="moto18" type="moto_motorcycle" depart="189.00" departLane="best" departSpeed="max">
        <route edges="-4644 -1504 -1468 -411 -7 3 154 279 3899" />
    </vehicle>
    <vehicle id="car271" type="car" depart="189.70" departLane="best" departSpeed="max">
        <route edges="-5615 -5352 -4892 -2510 -2373 -552 -307 -290 -174 -159 -280 782 1454 1725" />
    </vehicle>
    <vehicle id="car272" type="car" depart="190.40" departLane="best" departSpeed="max">
        <route edges="2779 3129 -1610 1612 1942 -934 928 -805 -735" />
    </vehicle>
    <vehicle id="car273" type="car" depart="191.10" departLane="best" departSpeed="max">
        <route edges="2261 -1733 -279 -154 -3 17 422 701 927 1095 1607 1610 2751 2776 3655 4646 5005 5459 -4651" />
    </vehicle>
    <vehicle id="car274" type="car" depart="191.80" departLane="best" departSpeed="max">
        <route edges="-3398 -3137 -1111 -927 -701 -422 -17 5 22 30 -1222 -984 -28" />
    </vehicle>
    <vehicle id="car275" type="car" depart="192.50" departLane="best" departSpeed="max">
        <route edges="-5615 -5352 -4892 -2510 -2373 -552 -307 -290 -174 -159 -280 782 1454 1725 3512 3892 4775" />
    </vehicle>
    <vehicle id="bus11" type="bus_bus" depart="192.50" departLane="best" departSpeed="max">
        <route edges="-4659 -3953 -3946 -3655 -2776 -2751 -1610" />
    </vehicle>
    <vehicle id="car276" type="car" depart="193.20" departLane="best" departSpeed="max">
        <route edges="-3366 -3128 -2779 -2725 -1111 -927 -701 -422 -17 5 22 40 1733 2264 -4781 -4533 -3986 -3934" />
    </vehicle>
    <vehicle id="car277" type="car" depart="193.90" departLane="best" departSpeed="max">
        <route edges="-5493 -3392 -3128 3129 -1610 1612 1942 -934 928 1485 -1502 1504 4644" />
    </vehicle>
    <vehicle id="car278" type="car" depart="194.60" departLane="best" departSpeed="max">
        <route edges="802 968 2483 3248 3404 -2367 2373 2506 2745 3018" />
    </vehicle>
    <vehicle id="car279" type="car" depart="195.30" departLane="best" departSpeed="max">
        <route edges="-3967 -3927 3919 -2496 -412 422 701 749 752 802 934 2882 -2731" />
    </vehicle>
    <vehicle id="car280" type="car" depart="196.00" departLane="best" departSpeed="max">
        <route edges="-3137 -1111 -927 -701 -422 -17 5 159 -144" />
    </vehicle>
    <vehicle id="car281" type="car" depart="196.70" departLane="best" departSpeed="max">
        <route edges="-5615 -5352 -4892 -2510 -2373 -552 -307 -290 436 793 -807 -426 412 2496 -3919 4523 -4769" />
    </vehicle>
    <vehicle id="car282" type="car" depart="197.40" departLane="best" departSpeed="max">
        <route edges="796 -735 -703 701 927 1111 2725 2779 3128 3366" />
    </vehicle>
    <vehicle id="car283" type="car" depart="198.10" departLane="best" departSpeed="max">
        <route edges="412 2496 3514" />
    </vehicle>
    <vehicle id="car284" type="car" depart="198.80" departLane="best" departSpeed="max">
        <route edges="-5488 -5016 -4206 -3675 -2776 -2619 -1612 -1472 -1105 -927 -701 -422 -17 5 22 30 2261" />
    </vehicle>
    <vehicle id="car285" type="car" depart="199.50" departLane="best" departSpeed="max">
        <route edges="-3366 -3128 3129 2751 -2619 -1612" />
    </vehicle>
    <vehicle id="truck19" type="truck_truck" depart="199.50" departLane="best" departSpeed="max">
        <route edges="-719 735 805 1485 -1502 -1468 -436 290 307" />
    </vehicle>
    <vehicle id="moto19" type="moto_motorcycle" depart="199.50" departLane="best" departSpeed="max">
        <route edges="-1449 -152 -3 7 411 -436 290" />
    </vehicle>
    <vehicle id="car286" type="car" depart="200.20" departLane="best" departSpeed="max">
        <route edges="552 2367 -1504 1502 -1485 -928 934 -1942 2619 2776" />
    </vehicle>
    <vehicle id="car287" type="car" depart="200.90" departLane="best" departSpeed="max">
        <route edges="3675 4204 -3960 -2889 -2731 2483 3248 3404 -1504 1502" />
    </vehicle>
    <vehicle id="car288" type="car" depart="201.60" departLane="best" departSpeed="max">
        <route edges="-2264 -1733 -279 -154 -3 17 422 701 927 1095 1607 1610 2751 2776 3657 3910" />
    </vehicle>
    <vehicle id="car289" type="car" depart="202.30" departLane="best" departSpeed="max">
        <route edges="-17 3 299 2496 3514 -3398 -3366 -3128" />
    </vehicle>
    <vehicle id="car290" type="car" depart="203.00" departLane="best" departSpeed="max">
        <route edges="-5847 -4647 4651 -5459" />
    </vehicle>
    <vehicle id="car291" type="car" depart="203.70" departLane="best" departSpeed="max">
        <route edges="968 2483 -1951 -805 -735 -703 -422 -17 5 22 30 -1222 -984 -28" />
    </vehicle>
    <vehicle id="car292" type="car" depart="204.40" departLane="best" departSpeed="max">
        <route edges="3 154 280 159 174 290 307 552 2373 2506 2745 3018 3546" />
    </vehicle>
    <vehicle id="car293" type="car" depart="205.10" departLane="best" departSpeed="max">
        <route edges="-5611 -5352 -4892 -2510 -2373 2367 -1504 1502 -1485 -928 968 2483" />
    </vehicle>
    <vehicle id="car294" type="car" depart="205.80" departLane="best" departSpeed="max">
        <route edges="-5345 -3982 -3934 -1230 -984 -28 -22 -5 17 422 701 927 1111 2725 2779 3128 3392 5493" />
    </vehicle>
    <vehicle id="car295" type="car" depart="206.50" departLane="best" departSpeed="max">
        <route edges="934 -1942 2619 2776 3657 4203 -4647 4651 -5459" />
    </vehicle>
    <vehicle id="car296" type="car" depart="207.20" departLane="best" departSpeed="max">
        <route edges="-934 968 2731 2889 3960 -4204 -3675 3655" />
    </vehicle>
    <vehicle id="car297" type="car" depart="207.90" departLane="best" departSpeed="max">
        <route edges="2776 3657 3910 -3946 -3655 -2776 -2751 -3129 3128 3372 5852" />
    </vehicle>
    <vehicle id="car298" type="car" depart="208.60" departLane="best" departSpeed="max">
        <route edges="-3532 -3008 -2745 -2506 -2373 -552 -307 -290 436 793 -807 -426 412 2496 -3919" />
    </vehicle>
    <vehicle id="car299" type="car" depart="209.30" departLane="best" departSpeed="max">
        <route edges="1488 -1454 -782 280 159 174 436 1468 1504 -3404 -3248" />
    </vehicle>
    <vehicle id="car300" type="car" depart="210.00" departLane="best" departSpeed="max">
        <route edges="-3128 -2779 -2725 -1111 -927 -701 -422 -17 5 22 28 984 1230 -2500 -2264" />
    </vehicle>
    <vehicle id="bus12" type="bus_bus" depart="210.00" departLane="best" departSpeed="max">
        <route edges="-174 -159 -280 -154 299 2496 3514 -3398 -3366 3372 5852" />
    </vehicle>
    <vehicle id="truck20" type="truck_truck" depart="210.00" departLane="best" departSpeed="max">
        <route edges="-3546 -3018 -2745 -2506 -2373 -552 -307 -290 -174 -159 -280 279 1733 2264 2500" />
    </vehicle>
    <vehicle id="moto20" type="moto_motorcycle" depart="210.00" departLane="best" departSpeed="max">
        <route edges="-5224 -3969 -3927 3919 3514 -3398 -3366 -3128 3129 2751 2776 3675 4206 5016 5488" />
    </vehicle>
    <vehicle id="car301" type="car" depart="210.70" departLane="best" departSpeed="max">
        <route edges="-1105 -927 749 752 802 968 2483" />
    </vehicle>
    <vehicle id="car302" type="car" depart="211.40" departLane="best" departSpeed="max">
        <route edges="-735 718 752 802 934 -1942 2619 2776 3657 4203 -4647 4651 -5459 -5005" />
    </vehicle>
    <vehicle id="car303" type="car" depart="212.10" departLane="best" departSpeed="max">
        <route edges="-3546 -3018 -2745 -2506 -2373 -552 -307 -290 436 793 -807 -426 412 2496 -3919 4523" />
    </vehicle>
    <vehicle id="car304" type="car" depart="212.80" departLane="best" departSpeed="max">
        <route edges="2261 -1733 -279 -154 299 2496" />
    </vehicle>
    <vehicle id="car305" type="car" depart="213.50" departLane="best" departSpeed="max">
        <route edges="1725 3508 3888 3919 3514 -3398 -3366 -3128 3129 2751 2776 3657 4203 5847" />
    </vehicle>
    <vehicle id="car306" type="car" depart="214.20" departLane="best" departSpeed="max">
        <route edges="3248 3404 -1504 -1468 -411 -7 3 152 1449 3883 -3508 3512 3892" />
    </vehicle>
    <vehicle id="car307" type="car" depart="214.90" departLane="best" departSpeed="max">
        <route edges="1488 -1454 -782 280 -5 17 422 701 927 1095 1607 1610 2751 2776 3657 4203 5847" />
    </vehicle>
    <vehicle id="car308" type="car" depart="215.60" departLane="best" departSpeed="max">
        <route edges="-5224 -3969 -3927 3919 3514 -3398 -3366 -3128 3129" />
    </vehicle>
    <vehicle id="car309" type="car" depart="216.30" departLane="best" departSpeed="max">
        <route edges="1449 3883 3888 3919 3514 -3398 -3366 -3128 3129 2751 2776 3655 4646 5001 5723" />
    </vehicle>
    <vehicle id="car310" type="car" depart="217.00" departLane="best" departSpeed="max">
        <route edges="3883 -3508 3512 3890 -3899 1733 -2261" />
    </vehicle>
    <vehicle id="car311" type="car" depart="217.70" departLane="best" departSpeed="max">
        <route edges="-305 -290 436 1468 1502 -1485 -928 934 -1942 2619 2776 3655 4646 5001 5721 -5479" />
    </vehicle>
    <vehicle id="car312" type="car" depart="218.40" departLane="best" departSpeed="max">
        <route edges="28 984 1222 -30 -22 -280 782 1454 1725 3508" />
    </vehicle>
    <vehicle id="car313" type="car" depart="219.10" departLane="best" departSpeed="max">
        <route edges="-3967 -3927 3919 -2496 -412 422 701 749 752 802 968 2731 -2882" />
    </vehicle>
    <vehicle id="car314" type="car" depart="219.80" departLane="best" departSpeed="max">
        <route edges="1733 -2261 -30 -22 -5 17 422" />
    </vehicle>
    <vehicle id="car315" type="car" depart="220.50" departLane="best" departSpeed="max">
        <route edges="5611 -3538 -3008 -2745 -2506 -2373 -552 -307 -290 436 -411 -7 3 299" />
    </vehicle>
    <vehicle id="truck21" type="truck_truck" depart="220.50" departLane="best" departSpeed="max">
        <route edges="-4644 -1504 1502 -1485 -928 934 -1942 2619 2776 3655 4646 5005 5479" />
    </vehicle>
    <vehicle id="moto21" type="moto_motorcycle" depart="220.50" departLane="best" departSpeed="max">
        <route edges="-2993 -1502 -1468 793 -807 -426 412 2496" />
    </vehicle>
    <vehicle id="car316" type="car" depart="221.20" departLane="best" departSpeed="max">
        <route edges="-154 -3 17 422 701 927 1095 1607 1612 1942" />
    </vehicle>
    <vehicle id="car317" type="car" depart="221.90" departLane="best" departSpeed="max">
        <route edges="-2506 -2373 -552 -307 -290 436 793 -807 -719 735" />
    </vehicle>
    <vehicle id="car318" type="car" depart="222.60" departLane="best" departSpeed="max">
        <route edges="3899 -3890 -3512 3508 3888 3919 3514" />
    </vehicle>
    <vehicle id="car319" type="car" depart="223.30" departLane="best" departSpeed="max">
        <route edges="701 749 -718 -703 -422 -17 5 22 28 984" />
    </vehicle>
    <vehicle id="car320" type="car" depart="224.00" departLane="best" departSpeed="max">
        <route edges="154 280 -5 17 422 701 927 1095 1607 1610 2751 2776 3657 4203 -4647" />
    </vehicle>
    <vehicle id="car321" type="car" depart="224.70" departLane="best" departSpeed="max">
        <route edges="-154 299 2496 -3919 4523 4772" />
    </vehicle>
    <vehicle id="car322" type="car" depart="225.40" departLane="best" departSpeed="max">
        <route edges="-5488 -5016 -4206 -3675 -2776 -2751 -3129 3128 3366 3398 -3514 -3919 3927 3967" />
    </vehicle>
    <vehicle id="car323" type="car" depart="226.10" departLane="best" departSpeed="max">
        <route edges="-703 -422 412 2496 -3919 3927" />
    </vehicle>
    <vehicle id="car324" type="car" depart="226.80" departLane="best" departSpeed="max">
        <route edges="-5493 -3392 -3128 3129 -1610 1612 1942 -934 928 1485 -1502 1504 -2367 2373 2510 4892 -3532 -3008 -2745 -2506" />
    </vehicle>
    <vehicle id="car325" type="car" depart="227.50" departLane="best" departSpeed="max">
        <route edges="-4644 -1504 1502 -1485 -928 -802 -752 -749" />
    </vehicle>
    <vehicle id="bus13" type="bus_bus" depart="227.50" departLane="best" departSpeed="max">
        <route edges="3910 -3946 -3655 -2776 -2751 -3129 3128 3366 3398 -3514 -3919 -3888 -3508 3512 3892 4775 -5228" />
    </vehicle>
    <vehicle id="car326" type="car" depart="228.20" departLane="best" departSpeed="max">
        <route edges="152 1449 3883 3888 3919 3514 -3398 -3366 3392 5493" />
    </vehicle>
    <vehicle id="car327" type="car" depart="228.90" departLane="best" departSpeed="max">
        <route edges="-4206 -3675 3657 4203" />
    </vehicle>
    <vehicle id="car328" type="car" depart="229.60" departLane="best" departSpeed="max">
        <route edges="-3967 -3927 3919 3514 -3398 -3366 3372 5852" />
    </vehicle>
    <vehicle id="car329" type="car" depart="230.30" departLane="best" departSpeed="max">
        <route edges="3532 -4892 -2510 -2373 2367 -1504 1502 -1485 1951 3248" />
    </vehicle>
    <vehicle id="car330" type="car" depart="231.00" departLane="best" departSpeed="max">
        <route edges="-4203 -3657 -2776 -2619 -1612 -1472 -1105 -927 -701 -422 -17 5 -280 782" />
    </vehicle>
    <vehicle id="truck22" type="truck_truck" depart="231.00" departLane="best" departSpeed="max">
        <route edges="3910 -3946 -3655 -2776 -2619 1942 -934 928 1485 -1502 -1468 -436 -174 -159" />
    </vehicle>
    <vehicle id="moto22" type="moto_motorcycle" depart="231.00" departLane="best" departSpeed="max">
        <route edges="-2496 -299 -3 7 144" />
    </vehicle>
    <vehicle id="car331" type="car" depart="231.70" departLane="best" departSpeed="max">
        <route edges="-5 7 411 1468 1502 2993" />
    </vehicle>
    <vehicle id="car332" type="car" depart="232.40" departLane="best" departSpeed="max">
        <route edges="928 -805 -735 -703 -422 412 2496 -3919 3927 3967" />
    </vehicle>
    <vehicle id="car333" type="car" depart="233.10" departLane="best" departSpeed="max">
        <route edges="-5723 -5001 -4646 -3655 -2776 -2619 -1612 -1472 -1105 -927 -701 -422 -17 5 159" />
    </vehicle>
    <vehicle id="car334" type="car" depart="233.80" departLane="best" departSpeed="max">
        <route edges="-3372 -3128 3129 -1610 1612 1942 2882 -2731 -968" />
    </vehicle>
    <vehicle id="car335" type="car" depart="234.50" departLane="best" departSpeed="max">
        <route edges="2882 -2731 2483 3248 3404 -1504 -1468 -411 -7 3 152 1449 3883 -3508 3512 3892" />
    </vehicle>
    <vehicle id="car336" type="car" depart="235.20" departLane="best" departSpeed="max">
        <route edges="290 307 552 2367 -1504 -1468 -411 -7 3 154 279 3899 5228 -4775 -3892" />
    </vehicle>
    <vehicle id="car337" type="car" depart="235.90" departLane="best" departSpeed="max">
        <route edges="-5723 -5001 -4646 -3655 3657 4203 5847" />
    </vehicle>
    <vehicle id="car338" type="car" depart="236.60" departLane="best" departSpeed="max">
        <route edges="-5239 -5228 -3899 -40 -22 -5 17 422 701 927 1095 1607 1610 2751 2776 3675 4206" />
    </vehicle>
    <vehicle id="car339" type="car" depart="237.30" departLane="best" departSpeed="max">
        <route edges="-280 -154 -3 7 411 793" />
    </vehicle>
    <vehicle id="car340" type="car" depart="238.00" departLane="best" departSpeed="max">
        <route edges="-802 -752 -718 719 807 -793 -411" />
    </vehicle>
    <vehicle id="car341" type="car" depart="238.70" departLane="best" departSpeed="max">
        <route edges="-305 -290 436 1468 1502 -1485 1951 3248" />
    </vehicle>
    <vehicle id="car342" type="car" depart="239.40" departLane="best" departSpeed="max">
        <route edges="-5723 -5001 -4646 -3655 3675 4204 -3960 -2889 -2731 2483 3248 3404 -2367 2373 2506 2745 3008 3532 -4892 -2510" />
    </vehicle>
    <vehicle id="car343" type="car" depart="240.10" departLane="best" departSpeed="max">
        <route edges="968 2731 2889 3960 -4204 -3675 3655 4646 5001 5723" />
    </vehicle>
    <vehicle id="car344" type="car" depart="240.80" departLane="best" departSpeed="max">
        <route edges="-5484 -5016 -4206 -3675 -2776 -2619 -1612 -1472 -1105 -927 -701 -422 -17 5 22 40 -279" />
    </vehicle>
    <vehicle id="car345" type="car" depart="241.50" departLane="best" departSpeed="max">
        <route edges="3890 -3899 -40 -22 159 174 290" />
    </vehicle>
    <vehicle id="truck23" type="truck_truck" depart="241.50" departLane="best" departSpeed="max">
        <route edges="-305 -290 436 1468 1502 -1485 -928 934 -1942 2619 2776 3675 4204 -3960" />
    </vehicle>
    <vehicle id="moto23" type="moto_motorcycle" depart="241.50" departLane="best" departSpeed="max">
        <route edges="422 701 927 1095 1607 1610 2751 2776 3657" />
    </vehicle>
    <vehicle id="car346" type="car" depart="242.20" departLane="best" departSpeed="max">
        <route edges="2496 3514 -3398 -3137 -1111 -927 -701 703 735 805 1485 2993" />
    </vehicle>
    <vehicle id="car347" type="car" depart="242.90" departLane="best" departSpeed="max">
        <route edges="-3953 -3910 -3657 3675 4206 5016 5484" />
    </vehicle>
    <vehicle id="car348" type="car" depart="243.60" departLane="best" departSpeed="max">
        <route edges="805 -928 934 -1942 2619 2776 3655 3946 3953 4647 -4203" />
    </vehicle>
    <vehicle id="car349" type="car" depart="244.30" departLane="best" departSpeed="max">
        <route edges="-5723 -5001 -4646 -3655 -2776 -2619 1942 -934 928 1485 -1502 -1468 -411 144" />
    </vehicle>
    <vehicle id="car350" type="car" depart="245.00" departLane="best" departSpeed="max">
        <route edges="5005 5479 -5721 -5001 -4646 -3655 -2776 -2619 1942 -934 928 1485 2993" />
    </vehicle>
    <vehicle id="bus14" type="bus_bus" depart="245.00" departLane="best" departSpeed="max">
        <route edges="436 1468 1504 -2367 2373 2506 2745 3008" />
    </vehicle>
    <vehicle id="car351" type="car" depart="245.70" departLane="best" departSpeed="max">
        <route edges="4204 -3960 -2889 -2731 2483 3248 3404 -2367 -552 558" />
    </vehicle>
    <vehicle id="car352" type="car" depart="246.40" departLane="best" departSpeed="max">
        <route edges="-3960 -2889 -2731 2483 -1951 -805 -735 -703 -422 412 2496 -3919 3927 3969 5224" />
    </vehicle>
    <vehicle id="car353" type="car" depart="247.10" departLane="best" departSpeed="max">
        <route edges="-5224 -3969 -3927 3919 3514 -3398 -3366 -3128 3129 2751 2776 3657 4203 5847" />
    </vehicle>
    <vehicle id="car354" type="car" depart="247.80" departLane="best" departSpeed="max">
        <route edges="-558 -307 -290 436 1468 1502 -1485 -928 934 -1942 2619 2776 3655 4646 5005 5479" />
    </vehicle>
    <vehicle id="car355" type="car" depart="248.50" departLane="best" departSpeed="max">
        <route edges="-3967 -3927 3919 -2496 -299 154 279 1733 2264 -4781 4785 -5345" />
    </vehicle>
    <vehicle id="car356" type="car" depart="249.20" departLane="best" departSpeed="max">
        <route edges="-718 -703 -422 -17 5 22 28 984" />
    </vehicle>
    <vehicle id="car357" type="car" depart="249.90" departLane="best" departSpeed="max">
        <route edges="-5493 -3392 -3128" />
    </vehicle>
    <vehicle id="car358" type="car" depart="250.60" departLane="best" departSpeed="max">
        <route edges="-5721 -5001 -4646 -3655 -2776 -2619 1942 -934 928 -805 -796" />
    </vehicle>
    <vehicle id="car359" type="car" depart="251.30" departLane="best" departSpeed="max">
        <route edges="-5723 -5001 -4646 -3655 -2776 -2751 -3129 3128" />
    </vehicle>
    <vehicle id="car360" type="car" depart="252.00" departLane="best" departSpeed="max">
        <route edges="-5484 -5016 -4206 -3675 -2776 -2619 -1612 -1472 -1105 -927 -701" />
    </vehicle>
    <vehicle id="truck24" type="truck_truck" depart="252.00" departLane="best" departSpeed="max">
        <route edges="-144 -7 3 299 2496 -3919 4523 4772" />
    </vehicle>
    <vehicle id="moto24" type="moto_motorcycle" depart="252.00" departLane="best" departSpeed="max">
        <route edges="-1488 -1449 -152 299 2496 3514 -3398 -3366 3392 5493" />
    </vehicle>
    <vehicle id="car361" type="car" depart="252.70" departLane="best" departSpeed="max">
        <route edges="-3392 -3128 3129 2751 2776 3675 4206" />
    </vehicle>
    <vehicle id="car362" type="car" depart="253.40" departLane="best" departSpeed="max">
        <route edges="-5852 -3372 3366 3398 -3514 -2496 -299 154 279 1733 2264 -4781 -4533 -3986" />
    </vehicle>
    <vehicle id="car363" type="car" depart="254.10" departLane="best" departSpeed="max">
        <route edges="2779 3129 -1610 -1607 -1095 -927 -701 -422 -17 5 159 174 436" />
    </vehicle>
    <vehicle id="car364" type="car" depart="254.80" departLane="best" departSpeed="max">
        <route edges="1502 -1485 -928 934 -1942 2619 2776 3655 4646 5005 5479" />
    </vehicle>
    <vehicle id="car365" type="car" depart="255.50" departLane="best" departSpeed="max">
        <route edges="805 1951 -2483 2731 2889" />
    </vehicle>
    <vehicle id="car366" type="car" depart="256.20" departLane="best" departSpeed="max">
        <route edges="-719 735 805 1951 3248 3404 -2367 -552 558" />
    </vehicle>
    <vehicle id="car367" type="car" depart="256.90" departLane="best" departSpeed="max">
        <route edges="412 -299 154 279 -40 30 2261" />
    </vehicle>
    <vehicle id="car368" type="car" depart="257.60" departLane="best" departSpeed="max">
        <route edges="-5615 -5352 -4892 -2510 -2373 -552 -307 -290 -174 -159 -280 279 1733 2264 2500" />
    </vehicle>
    <vehicle id="car369" type="car" depart="258.30" departLane="best" departSpeed="max">
        <route edges="2506 2745 3008 3532 -4892 -2510 -2373 2367 -1504 -1468 -411 -7 3 154" />
    </vehicle>
    <vehicle id="car370" type="car" depart="259.00" departLane="best" departSpeed="max">
        <route edges="-5488 -5016 -4206 -3675 -2776 -2619 -1612 -1472 -1105 -927 -701 -422 -17 5 -280 782" />
    </vehicle>
    <vehicle id="car371" type="car" depart="259.70" departLane="best" departSpeed="max">
        <route edges="-4523 3919 3514 -3398 -3366 -3128 3129 2751 2776 3657 4203" />
    </vehicle>
    <vehicle id="car372" type="car" depart="260.40" departLane="best" departSpeed="max">
        <route edges="1454 1725 3508 3888 3919 3514 -3398 -3366 3392 5493" />
    </vehicle>
    <vehicle id="car373" type="car" depart="261.10" departLane="best" departSpeed="max">
        <route edges="3953 4647 -4203 -3657 -2776 -2751 -3129 3128 3392 5493" />
    </vehicle>
    <vehicle id="car374" type="car" depart="261.80" departLane="best" departSpeed="max">
        <route edges="-4772 -4523 3919 3514 -3398 -3366 -3128 3129 2751 2776 3655 4646 5005 5479 -5721" />
    </vehicle>
    <vehicle id="car375" type="car" depart="262.50" departLane="best" departSpeed="max">
        <route edges="2500 -1230 -984 -28 40 -279 -154 299 2496 -3919 4523 4772" />
    </vehicle>
    <vehicle id="bus15" type="bus_bus" depart="262.50" departLane="best" departSpeed="max">
        <route edges="-2745 -2506 -2373 2367 -1504 1502 -1485 -928 934 -1942 -1612 1610 -3129 3128 3392 5493" />
    </vehicle>
    <vehicle id="truck25" type="truck_truck" depart="262.50" departLane="best" departSpeed="max">
        <route edges="1449 3883 3888 3919 3514 -3398 -3137 2725 2779 3128" />
    </vehicle>
    <vehicle id="moto25" type="moto_motorcycle" depart="262.50" departLane="best" departSpeed="max">
        <route edges="1485 -1502 -1468 -411 -7 5 22 30" />
    </vehicle>
    <vehicle id="car376" type="car" depart="263.20" departLane="best" departSpeed="max">
        <route edges="412 -299 -3 7 411 1468 1502 3402 3404 -1504" />
    </vehicle>
    <vehicle id="car377" type="car" depart="263.90" departLane="best" departSpeed="max">
        <route edges="-22 -5 3 152 1449 3883 3888 3919" />
    </vehicle>
    <vehicle id="car378" type="car" depart="264.60" departLane="best" departSpeed="max">
        <route edges="5001 5721 -5479 -5005 -4646 -3655 -2776 -2619 -1612 -1472 -1105 -927 -701 -422 -17 5 22 28 984" />
    </vehicle>
    <vehicle id="car379" type="car" depart="265.30" departLane="best" departSpeed="max">
        <route edges="279 -40 -22 -5 17 422 701 927 1095 1607 1612 1942" />
    </vehicle>
    <vehicle id="car380" type="car" depart="266.00" departLane="best" departSpeed="max">
        <route edges="-2725 3137 3398 -3514 -3919 3927" />
    </vehicle>
    <vehicle id="car381" type="car" depart="266.70" departLane="best" departSpeed="max">
        <route edges="412 -299 154 279 1733 2264" />
    </vehicle>
    <vehicle id="car382" type="car" depart="267.40" departLane="best" departSpeed="max">
        <route edges="1942 -934 928 1485 -1502 1504 -2367 2373 2510 4892 5352 5615" />
    </vehicle>
    <vehicle id="car383" type="car" depart="268.10" departLane="best" departSpeed="max">
        <route edges="-1607 -1095 -927 -701 -422 -17 5 22 40 3899 5228" />
    </vehicle>
    <vehicle id="car384" type="car" depart="268.80" departLane="best" departSpeed="max">
        <route edges="-3971 -3927 3919 -2496 -412 422 701 927 1111" />
    </vehicle>
    <vehicle id="car385" type="car" depart="269.50" departLane="best" departSpeed="max">
        <route edges="-2993 -1502 -1468 -436 290 305" />
    </vehicle>
    <vehicle id="car386" type="car" depart="270.20" departLane="best" departSpeed="max">
        <route edges="-5852 -3372 3366 3398 -3514 -3919 3927 3969 5224" />
    </vehicle>
    <vehicle id="car387" type="car" depart="270.90" departLane="best" departSpeed="max">
        <route edges="-305 307 552 2373 2510 4892 -3532 -3008 -2745 -2506 -2373" />
    </vehicle>
    <vehicle id="car388" type="car" depart="271.60" departLane="best" departSpeed="max">
        <route edges="411 -436 -174 -159 -280 782 1454 1725 3508 3888" />
    </vehicle>
    <vehicle id="car389" type="car" depart="272.30" departLane="best" departSpeed="max">
        <route edges="-3655 3657 3910 -3946 4646 5001 5723" />
    </vehicle>
    <vehicle id="car390" type="car" depart="273.00" departLane="best" departSpeed="max">
        <route edges="-2993 3402 3404 -2367 2373 2510" />
    </vehicle>
    <vehicle id="truck26" type="truck_truck" depart="273.00" departLane="best" departSpeed="max">
        <route edges="-3508 -1725 -1454 -782 280 -5 17 422 701 927 1111 2725 -2777" />
    </vehicle>
    <vehicle id="moto26" type="moto_motorcycle" depart="273.00" departLane="best" departSpeed="max">
        <route edges="-3967 -3927 3919 -2496 -299 154 279 1733 2264 -4781 4785 -5345" />
    </vehicle>
    <vehicle id="car391" type="car" depart="273.70" departLane="best" departSpeed="max">
        <route edges="-3892 -3512 -1725 -1454 -782 280 159 174 436 793 -807 -426" />
    </vehicle>
    <vehicle id="car392" type="car" depart="274.40" departLane="best" departSpeed="max">
        <route edges="-1222 -984 -28 40 3899 5228 5239" />
    </vehicle>
    <vehicle id="car393" type="car" depart="275.10" departLane="best" departSpeed="max">
        <route edges="4651 -5459 -5005 -4646 -3655 -2776 -2619 -1612 -1472 -1105 -927 -701 -422 -17 5 22 28 984 1230 3934 3980" />
    </vehicle>
    <vehicle id="car394" type="car" depart="275.80" departLane="best" departSpeed="max">
        <route edges="-4644 -2367 2373 2506 2745 3018 3540" />
    </vehicle>
    <vehicle id="car395" type="car" depart="276.50" departLane="best" departSpeed="max">
        <route edges="1222 -30 -22 -280 782 1454 1725" />
    </vehicle>
    <vehicle id="car396" type="car" depart="277.20" departLane="best" departSpeed="max">
        <route edges="-3888 -3883 -1449 -152 -3 17 422 701 927 1095 1607 1610 2751 2776 3675 4206 5016 5488" />
    </vehicle>
    <vehicle id="car397" type="car" depart="277.90" departLane="best" departSpeed="max">
        <route edges="-3508 -1725 -1454 -782 280 -5 7 144" />
    </vehicle>
    <vehicle id="car398" type="car" depart="278.60" departLane="best" departSpeed="max">
        <route edges="-5493 -3392 3366 3398 -3514 -2496 -299 154 279 -40" />
    </vehicle>
    <vehicle id="car399" type="car" depart="279.30" departLane="best" departSpeed="max">
        <route edges="-5852 -3372 3366 -3137 -1111 -927 -701 -422 412 2496 3514" />
    </vehicle>
    <vehicle id="car400" type="car" depart="280.00" departLane="best" departSpeed="max">
        <route edges="802 928 -805 -735 -703 -422 412 2496 -3919 3927 3967" />
    </vehicle>
    <vehicle id="bus16" type="bus_bus" depart="280.00" departLane="best" departSpeed="max">
        <route edges="-703 701 927 1095 1607 1610 2751 2776 3657 4203 5847" />
    </vehicle>
    <vehicle id="car401" type="car" depart="280.70" departLane="best" departSpeed="max">
        <route edges="-3953 -3910 -3657 3675 4204 -3960 -2889 -2731 2483 3248 3404" />
    </vehicle>
    <vehicle id="car402" type="car" depart="281.40" departLane="best" departSpeed="max">
        <route edges="17 422 701 927 1095 1607 1610 2751 2776 3655 3946 3953 4659" />
    </vehicle>
    <vehicle id="car403" type="car" depart="282.10" departLane="best" departSpeed="max">
        <route edges="-1610 1612 1942 -934 928 1485 -1502 1504 -2367 2373 2506 2745 3018 3546" />
    </vehicle>
    <vehicle id="car404" type="car" depart="282.80" departLane="best" departSpeed="max">
        <route edges="-558 552 2373 2510 4892 5352 5615" />
    </vehicle>
    <vehicle id="car405" type="car" depart="283.50" departLane="best" departSpeed="max">
        <route edges="-3967 -3927 -3888 -3508 3512 3892 4775 5239" />
    </vehicle>
    <vehicle id="truck27" type="truck_truck" depart="283.50" departLane="best" departSpeed="max">
        <route edges="-4523 3919 3514 -3398 -3366 -3128 3129 2751 2776 3675 4206 5016 5488" />
    </vehicle>
    <vehicle id="moto27" type="moto_motorcycle" depart="283.50" departLane="best" departSpeed="max">
        <route edges="-3248 -1951 -805 -735 -703 -422 -17 5 -280 782 1454 1725 3512 3890" />
    </vehicle>
    <vehicle id="car406" type="car" depart="284.20" departLane="best" departSpeed="max">
        <route edges="1111 3137 3398 -3514 -3919 -3888 -3508 3512 3890" />
    </vehicle>
    <vehicle id="car407" type="car" depart="284.90" departLane="best" departSpeed="max">
        <route edges="1607 1612 1942 -934 928 1485 -1502 1504 4644" />
    </vehicle>
    <vehicle id="car408" type="car" depart="285.60" departLane="best" departSpeed="max">
        <route edges="1485 3402 -3248 -2483 2731 2889 3960 -4204 4206 5016 5488" />
    </vehicle>
    <vehicle id="car409" type="car" depart="286.30" departLane="best" departSpeed="max">
        <route edges="-972 -152 -3 7 411 1468 1504 -2367 2373 2510 4892 5352 5615" />
    </vehicle>
    <vehicle id="car410" type="car" depart="287.00" departLane="best" departSpeed="max">
        <route edges="144 174 436 1468 1504 -2367 -552" />
    </vehicle>
    <vehicle id="car411" type="car" depart="287.70" departLane="best" departSpeed="max">
        <route edges="-5239 -5228 -3899 -40 -22 159 174 290 307 552 2373 2506 2745 3008 3538" />
    </vehicle>
    <vehicle id="car412" type="car" depart="288.40" departLane="best" departSpeed="max">
        <route edges="2731 -2882 -934 928 1485 -1502 1504 -2367 2373 2510 4892 -3532 -3008 -2745 -2506" />
    </vehicle>
    <vehicle id="car413" type="car" depart="289.10" departLane="best" departSpeed="max">
        <route edges="-3129 3128 3366 3398 -3514 -2496 -299" />
    </vehicle>
    <vehicle id="car414" type="car" depart="289.80" departLane="best" departSpeed="max">
        <route edges="-5723 -5001 -4646 -3655 -2776 -2619 1942 -934 928 1485 -1502 -1468 793" />
    </vehicle>
    <vehicle id="car415" type="car" depart="290.50" departLane="best" departSpeed="max">
        <route edges="-5615 -5352 -4892 -2510 -2373 2367 -3404 -3248 -2483 2731 2889 3960 -4204 -3675 3655 4646 5001 5723" />
    </vehicle>
    <vehicle id="car416" type="car" depart="291.20" departLane="best" departSpeed="max">
        <route edges="3890 -3899 -40 -22 -5 7 411 -436" />
    </vehicle>
    <vehicle id="car417" type="car" depart="291.90" departLane="best" departSpeed="max">
        <route edges="3883 3888 3919 3514 -3398 -3137 2725 2779" />
    </vehicle>
    <vehicle id="car418" type="car" depart="292.60" departLane="best" departSpeed="max">
        <route edges="-4523 3919 3514 -3398 -3366 -3128 -2779" />
    </vehicle>
    <vehicle id="car419" type="car" depart="293.30" departLane="best" departSpeed="max">
        <route edges="735 805 1951 3248 3404 -2367 2373 2510 4892 -3532 -3008" />
    </vehicle>
    <vehicle id="car420" type="car" depart="294.00" departLane="best" departSpeed="max">
        <route edges="752 802 934 -1942 -1612 1610 -3129 3128 3392 5493" />
    </vehicle>
    <vehicle id="truck28" type="truck_truck" depart="294.00" departLane="best" departSpeed="max">
        <route edges="-796 -752 -749 -701 -422 -17 5 22 30 2261 -1733" />
    </vehicle>
    <vehicle id="moto28" type="moto_motorcycle" depart="294.00" departLane="best" departSpeed="max">
        <route edges="-1612 1610 -3129 3128 3372 5852" />
    </vehicle>
    <vehicle id="car421" type="car" depart="294.70" departLane="best" departSpeed="max">
        <route edges="2510 4892 -3532 -3008 -2745 -2506 -2373 -552 -307 -290 436 793 -807 -719 735 805" />
    </vehicle>
    <vehicle id="car422" type="car" depart="295.40" departLane="best" departSpeed="max">
        <route edges="752 796 -735 -703 -422 -17 5 22 40 3899 5228 5239" />
    </vehicle>
    <vehicle id="car423" type="car" depart="296.10" departLane="best" departSpeed="max">
        <route edges="-4659 -3953 -3946 -3655 -2776 -2751 -3129 3128 3366 3398 -3514 -3919 3927 3969 5224" />
    </vehicle>
    <vehicle id="car424" type="car" depart="296.80" departLane="best" departSpeed="max">
        <route edges="-5484 -5016 -4206 -3675 -2776 -2619 -1612 -1472 -1105 -927 -701 -422 -17 5 22 28 984 1230 3934 3980" />
    </vehicle>
    <vehicle id="car425" type="car" depart="297.50" departLane="best" departSpeed="max">
        <route edges="154 280 159 174 290 307 552 2373 2506 2745 3018 3540" />
    </vehicle>
    <vehicle id="bus17" type="bus_bus" depart="297.50" departLane="best" departSpeed="max">
        <route edges="1610 2751 -2619 1942 -934 928 1485 -1502 1504 -2367 2373 2506 2745 3008 3532 -4892 -2510" />
    </vehicle>
    <vehicle id="car426" type="car" depart="298.20" departLane="best" departSpeed="max">
        <route edges="3675 4204 -3960 -2889 -2882 -1942 -1612 1610 -3129 3128 3372 5852" />
    </vehicle>
    <vehicle id="car427" type="car" depart="298.90" departLane="best" departSpeed="max">
        <route edges="-2776 -2619 -1612 -1472 -1105 -927 -701 -422 -17 5 22 40 1733 2264 -4781 -4533 -3986" />
    </vehicle>
    <vehicle id="car428" type="car" depart="299.60" departLane="best" departSpeed="max">
        <route edges="-1472 -1105 -927 -701 -422 -17 5 22 28 984 1230 3934 3982 5608" />
    </vehicle>
    <vehicle id="car429" type="car" depart="300.30" departLane="best" departSpeed="max">
        <route edges="-5847 -4203 -3657 3655 4646 5001 5723" />
    </vehicle>
    <vehicle id="car430" type="car" depart="301.00" departLane="best" departSpeed="max">
        <route edges="-3540 -3018 -2745 -2506 -2373 2367 -1504 1502 -1485 -928 934 -1942" />
    </vehicle>
    <vehicle id="car431" type="car" depart="301.70" departLane="best" departSpeed="max">
        <route edges="3675 4204 -3960 -2889 -2882 -1942 2619 2776 3655 4646 5001 5723" />
    </vehicle>
    <vehicle id="car432" type="car" depart="302.40" departLane="best" departSpeed="max">
        <route edges="-3980 -3934 -1230 -984 -28 -22 -5 3 152" />
    </vehicle>
    <vehicle id="car433" type="car" depart="303.10" departLane="best" departSpeed="max">
        <route edges="-2993 -1485 -928 934 -1942 -1612 1610 -3129 3128 3372 5852" />
    </vehicle>
    <vehicle id="car434" type="car" depart="303.80" departLane="best" departSpeed="max">
        <route edges="-3980 -3934 -1230 -984 -28 -22 -5 17 422 701 749 752 802 934 2882" />
    </vehicle>
    <vehicle id="car435" type="car" depart="304.50" departLane="best" departSpeed="max">
        <route edges="-2725 -1111 -927 -701 -422 -17 5 22 28 984 1230 3934 3982 5608" />
    </vehicle>
    <vehicle id="truck29" type="truck_truck" depart="304.50" departLane="best" departSpeed="max">
        <route edges="-5239 -5228 -3899 -279 -154 299 2496 3514 -3398 -3366 -3128 3129 -1610" />
    </vehicle>
    <vehicle id="moto29" type="moto_motorcycle" depart="304.50" departLane="best" departSpeed="max">
        <route edges="-2745 -2506 -2373 -552 -307 -290 -174 -159 -280 782 1454 1725 3512 3892" />
    </vehicle>
    <vehicle id="car436" type="car" depart="305.20" departLane="best" departSpeed="max">
        <route edges="-2993 -1502 -1468 793 -807 -426 412 2496" />
    </vehicle>
    <vehicle id="car437" type="car" depart="305.90" departLane="best" departSpeed="max">
        <route edges="154 280 -5 17 422 701 927 1095 1607 1610 2751 2776 3655 3946 3953 4659" />
    </vehicle>
    <vehicle id="car438" type="car" depart="306.60" departLane="best" departSpeed="max">
        <route edges="5721 -5479 -5005 -4646 -3655 -2776 -2751 -1610 1612" />
    </vehicle>
    <vehicle id="car439" type="car" depart="307.30" departLane="best" departSpeed="max">
        <route edges="2777 -2725 -1111 -927 -701 703 735 805 1485 3402 -3248" />
    </vehicle>
    <vehicle id="car440" type="car" depart="308.00" departLane="best" departSpeed="max">
        <route edges="-5493 -3392 3366 3398 -3514 -2496 -299 152" />
    </vehicle>
    <vehicle id="car441" type="car" depart="308.70" departLane="best" departSpeed="max">
        <route edges="701 749 752 802 928 1485 -1502" />
    </vehicle>
    <vehicle id="car442" type="car" depart="309.40" departLane="best" departSpeed="max">
        <route edges="-4659 -3953 -3946 -3655 -2776 -2619 -1612 -1472 -1105 -927 -701 -422 -17 3 154 279 1733 2264" />
    </vehicle>
    <vehicle id="car443" type="car" depart="310.10" departLane="best" departSpeed="max">
        <route edges="701 927 1111 2725 2779 3128 3392 5493" />
    </vehicle>
    <vehicle id="car444" type="car" depart="310.80" departLane="best" departSpeed="max">
        <route edges="-2725 -1111 -927 -701 -422 -17 5 22 40" />
    </vehicle>
    <vehicle id="car445" type="car" depart="311.50" departLane="best" departSpeed="max">
        <route edges="-5723 -5001 -4646 -3655 -2776 -2619 1942 -934 928 -805 -796 802" />
    </vehicle>
    <vehicle id="car446" type="car" depart="312.20" departLane="best" departSpeed="max">
        <route edges="-4647 -3953 -3946 -3655 -2776 -2619 -1612 -1472 -1105 -927 -701 -422 -17 3 152 1449 1488" />
    </vehicle>
    <vehicle id="car447" type="car" depart="312.90" departLane="best" departSpeed="max">
        <route edges="-3392 -3128 -2779 -2725 -1111 -927 -701 -422 -17 5 -280" />
    </vehicle>
    <vehicle id="car448" type="car" depart="313.60" departLane="best" departSpeed="max">
        <route edges="3934 3986 4533 4781 -2264 -1733 -279 -154 299 2496" />
    </vehicle>
    <vehicle id="car449" type="car" depart="314.30" departLane="best" departSpeed="max">
        <route edges="1502 -1485 -928 934 -1942 2619 2776 3655 3946 3953" />
    </vehicle>
    <vehicle id="car450" type="car" depart="315.00" departLane="best" departSpeed="max">
        <route edges="-752 -718 735 805 1485 -1502 -1468" />
    </vehicle>
    <vehicle id="bus18" type="bus_bus" depart="315.00" departLane="best" departSpeed="max">
        <route edges="-934 928 -805 -735 -703 -422 412 2496 -3919 3927 3969 5224" />
    </vehicle>
    <vehicle id="truck30" type="truck_truck" depart="315.00" departLane="best" departSpeed="max">
        <route edges="-968 -802 -752 -749 -701 -422 -17 5 -280" />
    </vehicle>
    <vehicle id="moto30" type="moto_motorcycle" depart="315.00" departLane="best" departSpeed="max">
        <route edges="-5852 -3372 -3128 3129 -1610 1612 1942 2882 -2731 -968" />
    </vehicle>
    <vehicle id="car451" type="car" depart="315.70" departLane="best" departSpeed="max">
        <route edges="3248 -3402 -1485 -928 934 -1942 2619 2776 3655 3946 3953 4647 -4203" />
    </vehicle>
    <vehicle id="car452" type="car" depart="316.40" departLane="best" departSpeed="max">
        <route edges="-2889 -2882 -934 928 1485 3402" />
    </vehicle>
    <vehicle id="car453" type="car" depart="317.10" departLane="best" departSpeed="max">
        <route edges="-3532 -3008 -2745 -2506 -2373 -552 -307 -290 -174 -159 -280 279 1733 2264 -4781 -4533 -3986 -3934" />
    </vehicle>
    <vehicle id="car454" type="car" depart="317.80" departLane="best" departSpeed="max">
        <route edges="-3 7 411 1468 1504 -2367 2373 2510 4892 5352 5615" />
    </vehicle>
    <vehicle id="car455" type="car" depart="318.50" departLane="best" departSpeed="max">
        <route edges="-1105 1111 2725 2779 3128 3392 5493" />
    </vehicle>
    <vehicle id="car456" type="car" depart="319.20" departLane="best" departSpeed="max">
        <route edges="1488 -1454 -782 280 -5 17 422 701 927 1095 1607 -1472" />
    </vehicle>
    <vehicle id="car457" type="car" depart="319.90" departLane="best" departSpeed="max">
        <route edges="-144 -7 3 152 1449 3883 3888 3927 3969 5224" />
    </vehicle>
    <vehicle id="car458" type="car" depart="320.60" departLane="best" departSpeed="max">
        <route edges="-3546 -3018 -2745 -2506 -2373 -552 -307 -290 436 793 -807 -719 -703" />
    </vehicle>
    <vehicle id="car459" type="car" depart="321.30" departLane="best" departSpeed="max">
        <route edges="-3128 -2779 -2725 -1111 -927 -701 -422 -17" />
    </vehicle>
    <vehicle id="car460" type="car" depart="322.00" departLane="best" departSpeed="max">
        <route edges="2777 -2725 -1111 -927 -701 -422 426 807 -793 -436 290 307 552 2373 2506 2745 3018" />
    </vehicle>
    <vehicle id="car461" type="car" depart="322.70" departLane="best" departSpeed="max">
        <route edges="2779 3129 2751" />
    </vehicle>
    <vehicle id="car462" type="car" depart="323.40" departLane="best" departSpeed="max">
        <route edges="3128 3366 -3137 -1111 -927 -701 703 735 805 1485 2993" />
    </vehicle>
    <vehicle id="car463" type="car" depart="324.10" departLane="best" departSpeed="max">
        <route edges="-2776 -2619 1942 -934 928 1485 2993" />
    </vehicle>
    <vehicle id="car464" type="car" depart="324.80" departLane="best" departSpeed="max">
        <route edges="5721 -5479 -5005 -4646 -3655 -2776 -2619 1942 -934 928 1485 -1502 -1468 -436 -174 -159" />
    </vehicle>
    <vehicle id="car465" type="car" depart="325.50" departLane="best" departSpeed="max">
        <route edges="3137 3398 -3514 -2496 -412 426 807 -793 -436 290 307 558" />
    </vehicle>
    <vehicle id="truck31" type="truck_truck" depart="325.50" departLane="best" departSpeed="max">
        <route edges="-3137 -1111 1095 1607 1610 2751 2776 3655 3946 3953" />
    </vehicle>
    <vehicle id="moto31" type="moto_motorcycle" depart="325.50" departLane="best" departSpeed="max">
        <route edges="-3967 -3927 3919 -2496 -412 -17 5 22" />
    </vehicle>
    <vehicle id="car466" type="car" depart="326.20" departLane="best" departSpeed="max">
        <route edges="-5611 -5352 -4892 -2510 -2373 -552 -307 -290 -174 -159 -280 279 1733 2264 2500" />
    </vehicle>
    <vehicle id="car467" type="car" depart="326.90" departLane="best" departSpeed="max">
        <route edges="749 -718 719 807 -793 -436 -174" />
    </vehicle>
    <vehicle id="car468" type="car" depart="327.60" departLane="best" departSpeed="max">
        <route edges="-5488 -5016 -4206 4204 -3960 -2889 -2731 2483 3248 3404 -1504 1502" />
    </vehicle>
    <vehicle id="car469" type="car" depart="328.30" departLane="best" departSpeed="max">
        <route edges="1725 3508 -3883 -1449 972 -782 280" />
    </vehicle>
    <vehicle id="car470" type="car" depart="329.00" departLane="best" departSpeed="max">
        <route edges="-2373 2367 -3404 -3248 -2483 2731 2889 3960 -4204 -3675 3655" />
    </vehicle>
    <vehicle id="car471" type="car" depart="329.70" departLane="best" departSpeed="max">
        <route edges="-1951 -805 -735 -703 -422 -17 5 22 40 3899 5228 -4775" />
    </vehicle>
    <vehicle id="car472" type="car" depart="330.40" departLane="best" departSpeed="max">
        <route edges="-4204 -3675 -2776 -2619 1942 -934 968" />
    </vehicle>
    <vehicle id="car473" type="car" depart="331.10" departLane="best" departSpeed="max">
        <route edges="-5615 -5352 -4892 -2510 -2373 -552 -307 -290 436 793 -807 -426 412 2496" />
    </vehicle>
    <vehicle id="car474" type="car" depart="331.80" departLane="best" departSpeed="max">
        <route edges="-796 -752 -749 927 1105 2777 -2725" />
    </vehicle>
    <vehicle id="car475" type="car" depart="332.50" departLane="best" departSpeed="max">
        <route edges="2261 -1733 -279 -154 299 2496 3514 -3398 -3366 3392 5493" />
    </vehicle>
    <vehicle id="bus19" type="bus_bus" depart="332.50" departLane="best" departSpeed="max">
        <route edges="4647 -4203 -3657 -2776 -2619 1942 -934 928 -805 -735" />
    </vehicle>
    <vehicle id="car476" type="car" depart="333.20" departLane="best" departSpeed="max">
        <route edges="1454 -1488 -1449 -152 154 279 1733 2264 -4781 4785" />
    </vehicle>
    <vehicle id="car477" type="car" depart="333.90" departLane="best" departSpeed="max">
        <route edges="2506 2745 3008 3532 -4892 -2510 -2373 -552 -307 -290 -174 -159 -280 279 1733 2264 -4781 -4533 -3986 -3934" />
    </vehicle>
    <vehicle id="car478" type="car" depart="334.60" departLane="best" departSpeed="max">
        <route edges="-5479 -5005 -4646 -3655 -2776 -2751 -3129 3128 3366 3398 -3514 -3919 4523 -4769 -3971" />
    </vehicle>
    <vehicle id="car479" type="car" depart="335.30" departLane="best" departSpeed="max">
        <route edges="-4523 -3888 -3883 -1449 -152 299 2496" />
    </vehicle>
    <vehicle id="car480" type="car" depart="336.00" departLane="best" departSpeed="max">
        <route edges="-5224 -3969 -3927 3919 3514 -3398 -3366 -3128 3129 2751 -2619" />
    </vehicle>
    <vehicle id="truck32" type="truck_truck" depart="336.00" departLane="best" departSpeed="max">
        <route edges="3899 -3890 -3512 3508 3888" />
    </vehicle>
    <vehicle id="moto32" type="moto_motorcycle" depart="336.00" departLane="best" departSpeed="max">
        <route edges="-4206 4204 -3960 -2889 -2731 2483 3248 3404 -1504 -1468 793" />
    </vehicle>
    <vehicle id="car481" type="car" depart="336.70" departLane="best" departSpeed="max">
        <route edges="-5228 -3899 -40 28 984 1230 3934 3980" />
    </vehicle>
    <vehicle id="car482" type="car" depart="337.40" departLane="best" departSpeed="max">
        <route edges="-4659 -3953 -3946 -3655 -2776 -2751 -3129 3128 3366 -3137" />
    </vehicle>
    <vehicle id="car483" type="car" depart="338.10" departLane="best" departSpeed="max">
        <route edges="5005 5459 -4651 4647 -4203 -3657 3675 4204 -3960 -2889 -2731 2483 -1951" />
    </vehicle>
    <vehicle id="car484" type="car" depart="338.80" departLane="best" departSpeed="max">
        <route edges="3890 -3899 -40 -22 159 174 290 307 552 2373 2506 2745 3008 3532 -4892 -2510" />
    </vehicle>
    <vehicle id="car485" type="car" depart="339.50" departLane="best" departSpeed="max">
        <route edges="-2619 -1612 1610 2751 2776 3655 3946 3953 4659" />
    </vehicle>
    <vehicle id="car486" type="car" depart="340.20" departLane="best" departSpeed="max">
        <route edges="3532 -4892 -2510 -2373 -552 -307 -290 436 793 -807 -426 412 2496 3514 -3398 -3366 3372" />
    </vehicle>
    <vehicle id="car487" type="car" depart="340.90" departLane="best" departSpeed="max">
        <route edges="-718 -703 701 927 1111 3137 3398" />
    </vehicle>
    <vehicle id="car488" type="car" depart="341.60" departLane="best" departSpeed="max">
        <route edges="-4206 -3675 -2776 -2619 -1612 -1472 -1105 -927 -701 -422 -17 5 -280" />
    </vehicle>
    <vehicle id="car489" type="car" depart="342.30" departLane="best" departSpeed="max">
        <route edges="-4644 -1504 -1468 -411 -7 5 22 28 984 1230 3934 3980" />
    </vehicle>
    <vehicle id="car490" type="car" depart="343.00" departLane="best" departSpeed="max">
        <route edges="28 984 1222 -30 -22 159 174 290 307 558" />
    </vehicle>
    <vehicle id="car491" type="car" depart="343.70" departLane="best" departSpeed="max">
        <route edges="2506 2745 3008 3532 -4892 -2510 -2373 -552 -307 -290 436 793 -807 -719 718 752" />
    </vehicle>
    <vehicle id="car492" type="car" depart="344.40" departLane="best" departSpeed="max">
        <route edges="-782 280 159 174 436 793 -807" />
    </vehicle>
    <vehicle id="car493" type="car" depart="345.10" departLane="best" departSpeed="max">
        <route edges="-5852 -3372 3366 3398 -3514 -3919 4523 -4769 -3971 -3927" />
    </vehicle>
    <vehicle id="car494" type="car" depart="345.80" departLane="best" departSpeed="max">
        <route edges="1472 1612 2619 2776 3675 4204 -3960" />
    </vehicle>
    <vehicle id="car495" type="car" depart="346.50" departLane="best" departSpeed="max">
        <route edges="-2776 -2619 -1612 1610 2751 2776 3675 4206 5016 5488" />
    </vehicle>
    <vehicle id="truck33" type="truck_truck" depart="346.50" departLane="best" departSpeed="max">
        <route edges="-3971 -3927 3919 -2496 -412 422 701 749 752 802 968 2731 2889 3960" />
    </vehicle>
    <vehicle id="moto33" type="moto_motorcycle" depart="346.50" departLane="best" departSpeed="max">
        <route edges="144 -159 22 30" />
    </vehicle>
    <vehicle id="car496" type="car" depart="347.20" departLane="best" departSpeed="max">
        <route edges="-4659 -3953 -3946 -3655 -2776 -2751 -3129 3128 3366 3398 -3514 -3919 -3888 -3508 3512 3892 4775" />
    </vehicle>
    <vehicle id="car497" type="car" depart="347.90" departLane="best" departSpeed="max">
        <route edges="-5852 -3372 3366 3398 -3514 -2496 -299 154 279 3899 5228 5239" />
    </vehicle>
    <vehicle id="car498" type="car" depart="348.60" departLane="best" departSpeed="max">
        <route edges="3927 3971 4769 -4523 3919 -2496 -412 422 701 749 752 796" />
    </vehicle>
    <vehicle id="car499" type="car" depart="349.30" departLane="best" departSpeed="max">
        <route edges="1230 -2500 -2264 -1733 -279 -154 -3 7 411 1468 1502 -1485" />
    </vehicle>
    <vehicle id="car500" type="car" depart="350.00" departLane="best" departSpeed="max">
        <route edges="5228 -4775 -3892 -3512 3508 3888 3919 3514 -3398 -3366 -3128 3129 2751 2776 3675 4206 5016 5484" />
    </vehicle>
    <vehicle id="bus20" type="bus_bus" depart="350.00" departLane="best" departSpeed="max">
        <route edges="-5615 -5352 -4892 -2510 -2373 -552 -307 -290 436 793 -807 -426 422" />
    </vehicle>
    <vehicle id="car501" type="car" depart="350.70" departLane="best" departSpeed="max">
        <route edges="-3934 -1230 -984 -28 -22 -5 17 422 701 927 1111 3137 3398 -3514" />
    </vehicle>
    <vehicle id="car502" type="car" depart="351.40" departLane="best" departSpeed="max">
        <route edges="2261 -1733 -279 -154 -3 7 411 1468 1504 -2367 -552" />
    </vehicle>
    <vehicle id="car503" type="car" depart="352.10" departLane="best" departSpeed="max">
        <route edges="-4523 3919 3514 -3398 -3137 -1111" />
    </vehicle>
    <vehicle id="car504" type="car" depart="352.80" departLane="best" departSpeed="max">
        <route edges="411 1468 1502 3402 3404" />
    </vehicle>
    <vehicle id="car505" type="car" depart="353.50" departLane="best" departSpeed="max">
        <route edges="1095 1607 -1472 -1105 -927 -701 -422 -17 5 -280 782 1454 -1488" />
    </vehicle>
    <vehicle id="car506" type="car" depart="354.20" departLane="best" departSpeed="max">
        <route edges="279 1733 2264 -4781 -4533 -3986 -3934" />
    </vehicle>
    <vehicle id="car507" type="car" depart="354.90" departLane="best" departSpeed="max">
        <route edges="-5224 -3969 -3927 3919 -2496 -412 426 807 -793" />
    </vehicle>
    <vehicle id="car508" type="car" depart="355.60" departLane="best" departSpeed="max">
        <route edges="-4659 4647 -4203 -3657 3675 4204 -3960 -2889 -2731 2483 3248 3404 4644" />
    </vehicle>
    <vehicle id="car509" type="car" depart="356.30" departLane="best" departSpeed="max">
        <route edges="307 552 2367 -1504 1502 3402 3404" />
    </vehicle>
    <vehicle id="car510" type="car" depart="357.00" departLane="best" departSpeed="max">
        <route edges="-305 -290 436 -411 -7 3 152 1449 3883 3888" />
    </vehicle>
    <vehicle id="truck34" type="truck_truck" depart="357.00" departLane="best" departSpeed="max">
        <route edges="-3946 -3655 -2776 -2619 -1612 -1472 2777 -2725 -1111" />
    </vehicle>
    <vehicle id="moto34" type="moto_motorcycle" depart="357.00" departLane="best" departSpeed="max">
        <route edges="1502 -1485 -928 934 2882" />
    </vehicle>
    <vehicle id="car511" type="car" depart="357.70" departLane="best" departSpeed="max">
        <route edges="159 174 436 1468 1502 -1485 -928 934 -1942 2619 2776 3655 4646 5005 5459 -4651" />
    </vehicle>
    <vehicle id="car512" type="car" depart="358.40" departLane="best" departSpeed="max">
        <route edges="1488 -1454 -782 279" />
    </vehicle>
    <vehicle id="car513" type="car" depart="359.10" departLane="best" departSpeed="max">
        <route edges="-5239 -4775 -3892 -3512 3508 3888 4523 -4769" />
    </vehicle>
    <vehicle id="car514" type="car" depart="359.80" departLane="best" departSpeed="max">
        <route edges="2882 2889 3960 -4204 -3675 -2776 -2751 -3129 -2779" />
    </vehicle>
    <vehicle id="car515" type="car" depart="360.50" departLane="best" departSpeed="max">
        <route edges="-5239 -5228 -3899 -40 -22 159 174 290 307 552 2373 2506 2745 3008 3532 -4892" />
    </vehicle>
    <vehicle id="car516" type="car" depart="361.20" departLane="best" departSpeed="max">
        <route edges="1610 -3129 3128 3366 3398 -3514 -2496 -299 154 279" />
    </vehicle>
    <vehicle id="car517" type="car" depart="361.90" departLane="best" departSpeed="max">
        <route edges="1504 -3404 -3248 -2483 -968 934 -1942 -1612 -1607" />
    </vehicle>
    <vehicle id="car518" type="car" depart="362.60" departLane="best" departSpeed="max">
        <route edges="-4775 -3892 -3512 -1725 -1454 -782 280 159 174 290 307 552 2373 2506 2745 3018 3546" />
    </vehicle>
    <vehicle id="car519" type="car" depart="363.30" departLane="best" departSpeed="max">
        <route edges="-1111 -927 -701 -422 426 807 -793 -436 290 307 552 2373 2506 2745 3008 3538 -5611 -5352" />
    </vehicle>
    <vehicle id="car520" type="car" depart="364.00" departLane="best" departSpeed="max">
        <route edges="-3538 -3008 -2745 -2506 -2373 -552 -307 -290 -174 -159 22 28 984 1222 -30" />
    </vehicle>
    <vehicle id="car521" type="car" depart="364.70" departLane="best" departSpeed="max">
        <route edges="-3892 -3512 3508 3888 3919 -2496 -412 426 -719" />
    </vehicle>
    <vehicle id="car522" type="car" depart="365.40" departLane="best" departSpeed="max">
        <route edges="-1111 -927 -701 -422 412 2496 -3919 3927 3971 4769" />
    </vehicle>
    <vehicle id="car523" type="car" depart="366.10" departLane="best" departSpeed="max">
        <route edges="-3129 -2779 -2725 -1111 -927 -701 -422 -17 5 22 28 984 1230" />
    </vehicle>
    <vehicle id="car524" type="car" depart="366.80" departLane="best" departSpeed="max">
        <route edges="2261 -1733 -279 -154 299" />
    </vehicle>
    <vehicle id="car525" type="car" depart="367.50" departLane="best" departSpeed="max">
        <route edges="-2261 -30 -22 159 174 290 307 552" />
    </vehicle>
    <vehicle id="bus21" type="bus_bus" depart="367.50" departLane="best" departSpeed="max">
        <route edges="-305 -290 436 793 -807 -426 412 2496 3514 -3398 -3366 3392 5493" />
    </vehicle>
    <vehicle id="truck35" type="truck_truck" depart="367.50" departLane="best" departSpeed="max">
        <route edges="-3953 -3946 -3655 -2776 -2619 -1612 -1472 -1105 -927 -701 -422 -17 7 411" />
    </vehicle>
    <vehicle id="moto35" type="moto_motorcycle" depart="367.50" departLane="best" departSpeed="max">
        <route edges="-3 17 422 703 735 805 1485 -1502 -1468" />
    </vehicle>
    <vehicle id="car526" type="car" depart="368.20" departLane="best" departSpeed="max">
        <route edges="-159 -280 782 -972 1449 1488 -1454" />
    </vehicle>
    <vehicle id="car527" type="car" depart="368.90" departLane="best" departSpeed="max">
        <route edges="5001 5721 -5479 -5005 -4646 -3655 -2776 -2619 1942 -934 928 1485 -1502 -1468 -436 290 307 552" />
    </vehicle>
    <vehicle id="car528" type="car" depart="369.60" departLane="best" departSpeed="max">
        <route edges="-5852 -3372 3366 -3137 -1111 -927 -701 -422 412 2496 3514" />
    </vehicle>
    <vehicle id="car529" type="car" depart="370.30" departLane="best" departSpeed="max">
        <route edges="2373 2510 4892 -3532 -3008 -2745 -2506 -2373 2367 -1504 1502 -1485 -928 934 -1942 -1612 1610" />
    </vehicle>
    <vehicle id="car530" type="car" depart="371.00" departLane="best" departSpeed="max">
        <route edges="-2779 -2725 -1111 -927 -701 -422 -17 3 152 1449 1488 -1454" />
    </vehicle>
    <vehicle id="car531" type="car" depart="371.70" departLane="best" departSpeed="max">
        <route edges="-4204 -3675 -2776 -2619 -1612 -1472 -1105 -927 -701 -422 -17 5 22 40 3899 5228 5239" />
    </vehicle>
    <vehicle id="car532" type="car" depart="372.40" departLane="best" departSpeed="max">
        <route edges="-928 968 2731 2889 3960 -4204 4206 5016 5484" />
    </vehicle>
    <vehicle id="car533" type="car" depart="373.10" departLane="best" departSpeed="max">
        <route edges="5001 5721 -5479 -5005 -4646 -3655 -2776 -2619 -1612 -1472 -1105 -927 -701 -422 -17 5 22 28 984 1230 -2500" />
    </vehicle>
    <vehicle id="car534" type="car" depart="373.80" departLane="best" departSpeed="max">
        <route edges="3927 3971 4769 -4523 3919 -2496 -412" />
    </vehicle>
    <vehicle id="car535" type="car" depart="374.50" departLane="best" departSpeed="max">
        <route edges="-718 719 807 -793 -436 290 307 552 2373 2506 2745 3018" />
    </vehicle>
    <vehicle id="car536" type="car" depart="375.20" departLane="best" departSpeed="max">
        <route edges="-4781 -4533 -3986 -3934 -1230 -984 -28 -22 -5 7 411 1468 1504 -2367 -552" />
    </vehicle>
    <vehicle id="car537" type="car" depart="375.90" departLane="best" departSpeed="max">
        <route edges="-4523 3919 -2496 -412 426 -719 718 -749" />
    </vehicle>
    <vehicle id="car538" type="car" depart="376.60" departLane="best" departSpeed="max">
        <route edges="-305 -290 436 1468 1502 2993" />
    </vehicle>
    <vehicle id="car539" type="car" depart="377.30" departLane="best" departSpeed="max">
        <route edges="-2779 -2777 1472 1612 1942 -934 928 1485 2993" />
    </vehicle>
    <vehicle id="car540" type="car" depart="378.00" departLane="best" departSpeed="max">
        <route edges="4775 -5228 -3899 -40 -22 -5 7 411 1468 1502 -1485 -805" />
    </vehicle>
    <vehicle id="truck36" type="truck_truck" depart="378.00" departLane="best" departSpeed="max">
        <route edges="-972 -152 -3 7 411 1468 1504 -3404 -3248 -2483 2731 2889 3960 -4204 -3675" />
    </vehicle>
    <vehicle id="moto36" type="moto_motorcycle" depart="378.00" departLane="best" departSpeed="max">
        <route edges="782 -972 -152 -3 17 422 701 927 1095 1607 1610 2751 2776 3675 4206 5016 5488" />
    </vehicle>
    <vehicle id="car541" type="car" depart="378.70" departLane="best" departSpeed="max">
        <route edges="2619 2776 3655 4646 5005 5459" />
    </vehicle>
    <vehicle id="car542" type="car" depart="379.40" departLane="best" departSpeed="max">
        <route edges="3538 -5611 -5352 -4892 -2510 -2373 -552 -307 -290 -174 -159 -280 279 -40" />
    </vehicle>
    <vehicle id="car543" type="car" depart="380.10" departLane="best" departSpeed="max">
        <route edges="-2993 -1502 -1468 793 -807 -426 412 2496 -3919 -3888" />
    </vehicle>
    <vehicle id="car544" type="car" depart="380.80" departLane="best" departSpeed="max">
        <route edges="-793 -411 -7 3 299 2496 -3919 4523 4772" />
    </vehicle>
    <vehicle id="car545" type="car" depart="381.50" departLane="best" departSpeed="max">
        <route edges="1472 -1607 -1095 -927 -701 -422 -17 5 22 40 3899 -3890 -3512" />
    </vehicle>
    <vehicle id="car546" type="car" depart="382.20" departLane="best" departSpeed="max">
        <route edges="2882 -2731 2483 -1951 -805 -735 -703 -422 412 2496 -3919 4523 4772" />
    </vehicle>
    <vehicle id="car547" type="car" depart="382.90" departLane="best" departSpeed="max">
        <route edges="-5847 -4203 -3657 -2776 -2751 -3129 3128 3366 3398 -3514 -3919 3927" />
    </vehicle>
    <vehicle id="car548" type="car" depart="383.60" departLane="best" departSpeed="max">
        <route edges="-968 928 1485 -1502 1504 -2367 -552 558" />
    </vehicle>
    <vehicle id="car549" type="car" depart="384.30" departLane="best" departSpeed="max">
        <route edges="-972 -152 -3 17 422 701 927 1095 1607 1610 -3129" />
    </vehicle>
    <vehicle id="car550" type="car" depart="385.00" departLane="best" departSpeed="max">
        <route edges="-3980 -3934 -1230 -984 -28 40 -279 -154 299 2496 -3919 4523 -4769" />
    </vehicle>
    <vehicle id="bus22" type="bus_bus" depart="385.00" departLane="best" departSpeed="max">
        <route edges="-719 -703 -422 -17 5 22 30 -1222 -984" />
    </vehicle>
    <vehicle id="car551" type="car" depart="385.70" departLane="best" departSpeed="max">
        <route edges="-1725 -1454 -782 280 159 174 436 1468 1502 2993" />
    </vehicle>
    <vehicle id="car552" type="car" depart="386.40" departLane="best" departSpeed="max">
        <route edges="-3982 -3934 -1230 -984 -28 -22 -5 17 422 701 749 752 802 968 2483" />
    </vehicle>
    <vehicle id="car553" type="car" depart="387.10" departLane="best" departSpeed="max">
        <route edges="-1725 -1454 -782 280 -5 17 422 701 927 1095 1607 1610 2751 2776 3675 4206 5016 5484" />
    </vehicle>
    <vehicle id="car554" type="car" depart="387.80" departLane="best" departSpeed="max">
        <route edges="-5847 -4203 -3657 -2776 -2751 -3129 3128 3366 3398 -3514 -3919 3927 3969 5224" />
    </vehicle>
    <vehicle id="car555" type="car" depart="388.50" departLane="best" departSpeed="max">
        <route edges="4646 5005 5459 -4651 4647 -4203 -3657 3675 4204 -3960 -2889 -2731 2483 3248 3404 -2367 2373" />
    </vehicle>
    <vehicle id="truck37" type="truck_truck" depart="388.50" departLane="best" departSpeed="max">
        <route edges="3919 3514 -3398 -3366 -3128 3129 2751 2776 3675 4206 5016 5484" />
    </vehicle>
    <vehicle id="moto37" type="moto_motorcycle" depart="388.50" departLane="best" departSpeed="max">
        <route edges="3137 3398 -3514 -2496 -412 426 807 -793 -436 290 307 552 2373 2510 4892 5352 5615" />
    </vehicle>
    <vehicle id="car556" type="car" depart="389.20" departLane="best" departSpeed="max">
        <route edges="-412 422 701 927 1095 1607 1610 2751" />
    </vehicle>
    <vehicle id="car557" type="car" depart="389.90" departLane="best" departSpeed="max">
        <route edges="-2745 -2506 2510 4892 5352 5615" />
    </vehicle>
    <vehicle id="car558" type="car" depart="390.60" departLane="best" departSpeed="max">
        <route edges="-3883 -1449 -152 -3 5 22" />
    </vehicle>
    <vehicle id="car559" type="car" depart="391.30" departLane="best" departSpeed="max">
        <route edges="-5239 -5228 -3899 -40 -22 159 174 290 307 552 2373 2506 2745 3008" />
    </vehicle>
    <vehicle id="car560" type="car" depart="392.00" departLane="best" departSpeed="max">
        <route edges="-305 -290 436 793 -807 -426 422 701 927 1105" />
    </vehicle>
    <vehicle id="car561" type="car" depart="392.70" departLane="best" departSpeed="max">
        <route edges="-3967 -3927 3919 -2496 -299 154" />
    </vehicle>
    <vehicle id="car562" type="car" depart="393.40" departLane="best" departSpeed="max">
        <route edges="-4523 3919 -2496 -412 426 807 -793 -436 290 307 552 2373 2506 2745 3018 3546" />
    </vehicle>
    <vehicle id="car563" type="car" depart="394.10" departLane="best" departSpeed="max">
        <route edges="3366 3398 -3514 -3919 3927 3967" />
    </vehicle>
    <vehicle id="car564" type="car" depart="394.80" departLane="best" departSpeed="max">
        <route edges="-1951 -928 934 -1942 -1612 1610 2751 -2619" />
    </vehicle>
    <vehicle id="car565" type="car" depart="395.50" departLane="best" departSpeed="max">
        <route edges="1610 2751 -2619 1942 -934 928 1485 -1502 1504 -2367 2373 2506 2745 3008 3532 -4892" />
    </vehicle>
    <vehicle id="car566" type="car" depart="396.20" departLane="best" departSpeed="max">
        <route edges="2510 4892 -3532 -3008 -2745 -2506 -2373 -552 -307 -290 436 793 -807 -426 412 2496 -3919 3927 3967" />
    </vehicle>
    <vehicle id="car567" type="car" depart="396.90" departLane="best" departSpeed="max">
        <route edges="4775 -5228 -3899 -40 -22 159 174 290 307 558" />
    </vehicle>
    <vehicle id="car568" type="car" depart="397.60" departLane="best" departSpeed="max">
        <route edges="-426 -17 7 411 1468 1504 -2367 2373 2506 2745 3018 3540" />
    </vehicle>
    <vehicle id="car569" type="car" depart="398.30" departLane="best" departSpeed="max">
        <route edges="752 802 968 2731 2889 3960 -4204 4206" />
    </vehicle>
    <vehicle id="car570" type="car" depart="399.00" departLane="best" departSpeed="max">
        <route edges="-4772 -4523 3919 -2496 -412 426 807 -793 -436 290 307 552 2373 2506 2745 3018 3546" />
    </vehicle>
    <vehicle id="truck38" type="truck_truck" depart="399.00" departLane="best" departSpeed="max">
        <route edges="-3967 -3927 3919 -2496 -412 422 703 735" />
    </vehicle>
    <vehicle id="moto38" type="moto_motorcycle" depart="399.00" departLane="best" departSpeed="max">
        <route edges="-1942 -1612 -1472 -1105 -927 -701 -422 412 -299" />
    </vehicle>
    <vehicle id="car571" type="car" depart="399.70" departLane="best" departSpeed="max">
        <route edges="5479 -5721 -5001 -4646 -3655 3675 4204 -3960 -2889 -2731 2483 3248 3404 -2367 -552" />
    </vehicle>
    <vehicle id="car572" type="car" depart="400.40" departLane="best" departSpeed="max">
        <route edges="-4659 -3953 -3946 -3655 -2776 -2751 -3129 3128 3366 3398 -3514 -3919 3927 3969 5224" />
    </vehicle>
    <vehicle id="car573" type="car" depart="401.10" departLane="best" departSpeed="max">
        <route edges="3532 -4892 -2510 -2373 -552 -307 -290 -174 -159 22 28 984 1230 3934 3980" />
    </vehicle>
    <vehicle id="car574" type="car" depart="401.80" departLane="best" departSpeed="max">
        <route edges="3888 3919 3514 -3398 -3366 -3128 3129 2751 2776 3655 3946 3953 4659" />
    </vehicle>
    <vehicle id="car575" type="car" depart="402.50" departLane="best" departSpeed="max">
        <route edges="-4651 4647 -4203 -3657 3675 4204 -3960 -2889 -2731 -968" />
    </vehicle>
    <vehicle id="bus23" type="bus_bus" depart="402.50" departLane="best" departSpeed="max">
        <route edges="-3372 3366 3398 -3514 -2496 -412 426 807 -793 -436 290 307 552 2373 2506 2745 3018 3546" />
    </vehicle>
    <vehicle id="car576" type="car" depart="403.20" departLane="best" departSpeed="max">
        <route edges="-3137 -1111 -927 -701 -422 412 2496 -3919 4523 -4769 -3971 -3927" />
    </vehicle>
    <vehicle id="car577" type="car" depart="403.90" departLane="best" departSpeed="max">
        <route edges="-3546 -3018 -2745 -2506 -2373 -552 -307 -290 -174 -159 22 28 984 1222 -30" />
    </vehicle>
    <vehicle id="car578" type="car" depart="404.60" departLane="best" departSpeed="max">
        <route edges="-2367 -552 -307 -290 436 1468 1504 -3404 -3248 -2483 2731 2889 3960 -4204 4206 5016 5488" />
    </vehicle>
    <vehicle id="car579" type="car" depart="405.30" departLane="best" departSpeed="max">
        <route edges="-2731 2483 3248 3404 -2367 2373 2510 4892" />
    </vehicle>
    <vehicle id="car580" type="car" depart="406.00" departLane="best" departSpeed="max">
        <route edges="3899 5228 -4775 -3892 3890 -3899 -40 28 984 1230 3934 3982 5608" />
    </vehicle>
    <vehicle id="car581" type="car" depart="406.70" departLane="best" departSpeed="max">
        <route edges="-152 -3 17 422 703 735 -796 -752" />
    </vehicle>
    <vehicle id="car582" type="car" depart="407.40" departLane="best" departSpeed="max">
        <route edges="3890 -3899 -40 -22 159 174 290 307 552 2373 2510 4892" />
    </vehicle>
    <vehicle id="car583" type="car" depart="408.10" departLane="best" departSpeed="max">
        <route edges="3514 -3398" />
    </vehicle>
    <vehicle id="car584" type="car" depart="408.80" departLane="best" departSpeed="max">
        <route edges="-5239 -4775 -3892 -3512 3508 -3883 -1449 -152 154" />
    </vehicle>
    <vehicle id="car585" type="car" depart="409.50" departLane="best" departSpeed="max">
        <route edges="1607 -1472 -1105 -927 -701 -422 -17 5 -280 279 -40" />
    </vehicle>
    <vehicle id="truck39" type="truck_truck" depart="409.50" departLane="best" departSpeed="max">
        <route edges="-3919 -3888 -3883 -1449 -152 -3 7 411 1468 1502 -1485 -928 934 -1942" />
    </vehicle>
    <vehicle id="moto39" type="moto_motorcycle" depart="409.50" departLane="best" departSpeed="max">
        <route edges="-4772 -4523 3919 -2496 -412 426 807 -793 -436 290 307 552 2373 2506 2745 3018 3546" />
    </vehicle>
    <vehicle id="car586" type="car" depart="410.20" departLane="best" departSpeed="max">
        <route edges="-5345 -3982 -3934 -1230 -984 -28 -22 159 174 290 307 552 2373 2506 2745 3008 3532 -4892" />
    </vehicle>
    <vehicle id="car587" type="car" depart="410.90" departLane="best" departSpeed="max">
        <route edges="279 -40 -22 159 174 290 307 552 2373" />
    </vehicle>
    <vehicle id="car588" type="car" depart="411.60" departLane="best" departSpeed="max">
        <route edges="-5615 -5352 -4892 -2510 -2373 -552" />
    </vehicle>
    <vehicle id="car589" type="car" depart="412.30" departLane="best" departSpeed="max">
        <route edges="3512 3890 -3899 -40 -22 -5 17 422 701 749 752 802 968 2731" />
    </vehicle>
    <vehicle id="car590" type="car" depart="413.00" departLane="best" departSpeed="max">
        <route edges="5721 -5479 -5005 -4646 -3655 -2776 -2619 1942 -934 -802 -752 -749 927" />
    </vehicle>
    <vehicle id="car591" type="car" depart="413.70" departLane="best" departSpeed="max">
        <route edges="-5484 -5016 -4206 -3675 -2776 -2619 -1612 -1472 -1105 -927 -701 -422 -17 5 22 28 984 1230 3934 3982 5345 -4785" />
    </vehicle>
    <vehicle id="car592" type="car" depart="414.40" departLane="best" departSpeed="max">
        <route edges="-4772 -4523 3919 -2496 -412 426 807 -793 -436 290 305" />
    </vehicle>
    <vehicle id="car593" type="car" depart="415.10" departLane="best" departSpeed="max">
        <route edges="752 802 934 -1942 2619 2776 3655 4646 5005 5459" />
    </vehicle>
    <vehicle id="car594" type="car" depart="415.80" departLane="best" departSpeed="max">
        <route edges="3404 -1504 -1468 -411 -7 5 22 28 984 1222 -30" />
    </vehicle>
    <vehicle id="car595" type="car" depart="416.50" departLane="best" departSpeed="max">
        <route edges="-3888 -3883 -1449 -152 -3 17 422 701 927 1095 1607 1610 2751 2776 3655 3946" />
    </vehicle>
    <vehicle id="car596" type="car" depart="417.20" departLane="best" departSpeed="max">
        <route edges="412 2496 3514 -3398 -3137 2725 2779 3128 3366" />
    </vehicle>
    <vehicle id="car597" type="car" depart="417.90" departLane="best" departSpeed="max">
        <route edges="-2745 -2506 -2373 2367 -3404 -3248 -2483 2731 2889 3960 -4204 4206 5016 5488" />
    </vehicle>
    <vehicle id="car598" type="car" depart="418.60" departLane="best" departSpeed="max">
        <route edges="3953 4647 -4203 -3657 3675 4204 -3960 -2889 -2731 2483 3248 3404 -2367 2373 2506 2745 3008 3532 -4892" />
    </vehicle>
    <vehicle id="car599" type="car" depart="419.30" departLane="best" departSpeed="max">
        <route edges="299 2496 -3919 4523 -4769" />
    </vehicle>
    <vehicle id="car600" type="car" depart="420.00" departLane="best" departSpeed="max">
        <route edges="4769 -4523 3919 3514 -3398 -3366 -3128" />
    </vehicle>
    <vehicle id="bus24" type="bus_bus" depart="420.00" departLane="best" departSpeed="max">
        <route edges="782 -972 -152 -3 17 422 703 735 805 1951 3248" />
    </vehicle>
    <vehicle id="truck40" type="truck_truck" depart="420.00" departLane="best" departSpeed="max">
        <route edges="-5608 -3982 -3934 -1230 -984 -28 -22 159 174 290 307 558" />
    </vehicle>
    <vehicle id="moto40" type="moto_motorcycle" depart="420.00" departLane="best" departSpeed="max">
        <route edges="-2483 -968 934 -1942 2619 2776 3675 4204" />
    </vehicle>
    <vehicle id="car601" type="car" depart="420.70" departLane="best" departSpeed="max">
        <route edges="-5239 -5228 -3899 -279 -154 299 2496 3514 -3398 -3366 3372 5852" />
    </vehicle>
    <vehicle id="car602" type="car" depart="421.40" departLane="best" departSpeed="max">
        <route edges="-3540 -3018 -2745 -2506 -2373 2367 -1504 1502 -1485 -928 968 2483" />
    </vehicle>
    <vehicle id="car603" type="car" depart="422.10" departLane="best" departSpeed="max">
        <route edges="-4644 -1504 1502 -1485" />
    </vehicle>
    <vehicle id="car604" type="car" depart="422.80" departLane="best" departSpeed="max">
        <route edges="-3546 -3018 -2745 -2506 -2373 2367 -1504 1502 -1485 -928 968" />
    </vehicle>
    <vehicle id="car605" type="car" depart="423.50" departLane="best" departSpeed="max">
        <route edges="-4659 4647 -4203 -3657 3675 4204 -3960 -2889 -2731 2483 3248 -3402 -1485" />
    </vehicle>
    <vehicle id="car606" type="car" depart="424.20" departLane="best" departSpeed="max">
        <route edges="5345 -4785 4781 -2264 -1733 -279 -154 -3 17 422 701 927 1095 1607 1610 2751 2776 3675 4206 5016 5488" />
    </vehicle>
    <vehicle id="car607" type="car" depart="424.90" departLane="best" departSpeed="max">
        <route edges="1454 1725 3508 3888 3927 3969 5224" />
    </vehicle>
    <vehicle id="car608" type="car" depart="425.60" departLane="best" departSpeed="max">
        <route edges="3888 3919 3514 -3398 -3366 -3128 3129 2751 2776 3675 4204" />
    </vehicle>
    <vehicle id="car609" type="car" depart="426.30" departLane="best" departSpeed="max">
        <route edges="-5459 -5005 -4646 -3655 -2776 -2619 -1612 -1472 2777 -2725 -1111" />
    </vehicle>
    <vehicle id="car610" type="car" depart="427.00" departLane="best" departSpeed="max">
        <route edges="-2373 -552 -307 -290 436 793 -807 -426" />
    </vehicle>
    <vehicle id="car611" type="car" depart="427.70" departLane="best" departSpeed="max">
        <route edges="3892 4775 -5228 -3899 -40 -22 -5 17 422 701 927 1111 3137" />
    </vehicle>
    <vehicle id="car612" type="car" depart="428.40" departLane="best" departSpeed="max">
        <route edges="2619 -2751 -1610 1612 1942 -934 928 1485 -1502 -1468 -436 290 305" />
    </vehicle>
    <vehicle id="car613" type="car" depart="429.10" departLane="best" departSpeed="max">
        <route edges="-2777 1472 1612 2619 2776 3655 4646 5005 5479 -5721 -5001" />
    </vehicle>
    <vehicle id="car614" type="car" depart="429.80" departLane="best" departSpeed="max">
        <route edges="-3980 -3934 -1230 -984 -28 -22 -5 17 422 701 927 1111 2725 2779 3129 -1610" />
    </vehicle>
    <vehicle id="car615" type="car" depart="430.50" departLane="best" departSpeed="max">
        <route edges="-5484 -5016 -4206 -3675 -2776 -2751 -3129 -2779 -2777" />
    </vehicle>
    <vehicle id="truck41" type="truck_truck" depart="430.50" departLane="best" departSpeed="max">
        <route edges="-782 -154 299 2496 3514 -3398 -3366 -3128 3129" />
    </vehicle>
    <vehicle id="moto41" type="moto_motorcycle" depart="430.50" departLane="best" departSpeed="max">
        <route edges="2882 -2731 2483 3248 3404 -1504 -1468 -436 290 307 552 2367" />
    </vehicle>
    <vehicle id="car616" type="car" depart="431.20" departLane="best" departSpeed="max">
        <route edges="4769 -4523 3919 -2496 -412 426 807 -793 -436 290 307 552 2373 2506 2745 3018 3546" />
    </vehicle>
    <vehicle id="car617" type="car" depart="431.90" departLane="best" departSpeed="max">
        <route edges="-1449 -152 -3 7 411 1468 1502 2993" />
    </vehicle>
    <vehicle id="car618" type="car" depart="432.60" departLane="best" departSpeed="max">
        <route edges="-5228 -3899 -40 -22 -5 17 422 701 927 1095 1607 1610 2751 2776 3675" />
    </vehicle>
    <vehicle id="car619" type="car" depart="433.30" departLane="best" departSpeed="max">
        <route edges="1502 -1485 -928 -802 -752 -749 927 1111 3137 3398 -3514 -2496" />
    </vehicle>
    <vehicle id="car620" type="car" depart="434.00" departLane="best" departSpeed="max">
        <route edges="-5615 -5352 -4892 -2510 -2373 2367 -3404 -3402 2993" />
    </vehicle>
    <vehicle id="car621" type="car" depart="434.70" departLane="best" departSpeed="max">
        <route edges="928 -805 -735 -703 701 927 1111 2725 2779 3128 3366" />
    </vehicle>
    <vehicle id="car622" type="car" depart="435.40" departLane="best" departSpeed="max">
        <route edges="-4772 -4523 3919 -2496 -412 422 701 749 752 802 968 2731" />
    </vehicle>
    <vehicle id="car623" type="car" depart="436.10" departLane="best" departSpeed="max">
        <route edges="1105 1472 1612 1942 -934 -802 796 805" />
    </vehicle>
    <vehicle id="car624" type="car" depart="436.80" departLane="best" departSpeed="max">
        <route edges="3366 -3137 -1111 -927 -701 703 735 -796" />
    </vehicle>
    <vehicle id="car625" type="car" depart="437.50" departLane="best" departSpeed="max">
        <route edges="2731 -2882 -934 928 -805 -735 -703 -422 -17 5 22 40 3899" />
    </vehicle>
    <vehicle id="bus25" type="bus_bus" depart="437.50" departLane="best" departSpeed="max">
        <route edges="-2779 -2777 1472 1612 1942 2882 2889" />
    </vehicle>
    <vehicle id="car626" type="car" depart="438.20" departLane="best" departSpeed="max">
        <route edges="3008 3532 -4892 -2510 -2373 2367 -3404 -3248 -2483 2731 2889 3960 -4204 -3675 3657 3910 3953 4659" />
    </vehicle>
    <vehicle id="car627" type="car" depart="438.90" departLane="best" departSpeed="max">
        <route edges="-5723 -5001 -4646 -3655 -2776 -2619 -1612 -1472 -1105 -927 -701 -422 -17 5 22 28 984 1230 3934 3982 5345" />
    </vehicle>
    <vehicle id="car628" type="car" depart="439.60" departLane="best" departSpeed="max">
        <route edges="-3128 3129 2751 2776 3655 4646 5005" />
    </vehicle>
    <vehicle id="car629" type="car" depart="440.30" departLane="best" departSpeed="max">
        <route edges="-5484 -5016 -4206 4204" />
    </vehicle>
    <vehicle id="car630" type="car" depart="441.00" departLane="best" departSpeed="max">
        <route edges="1095 1607 -1472 -1105 -927 -701 -422 -17 5 22 40 3899 5228 5239" />
    </vehicle>
    <vehicle id="truck42" type="truck_truck" depart="441.00" departLane="best" departSpeed="max">
        <route edges="-5493 -3392 -3128 3129 -1610 1612 1942 -934 928 1485 -1502 1504 -2367 2373 2506 2745 3008 3532 -4892" />
    </vehicle>
    <vehicle id="moto42" type="moto_motorcycle" depart="441.00" departLane="best" departSpeed="max">
        <route edges="3946 -3910 -3657 -2776 -2619 -1612 -1472 -1105 -927 -701 -422 -17 5 -280 782 1454" />
    </vehicle>
    <vehicle id="car631" type="car" depart="441.70" departLane="best" departSpeed="max">
        <route edges="-1942 2619 2776 3655 4646 5001" />
    </vehicle>
    <vehicle id="car632" type="car" depart="442.40" departLane="best" departSpeed="max">
        <route edges="-159 -280 279 3899 -3890" />
    </vehicle>
    <vehicle id="car633" type="car" depart="443.10" departLane="best" departSpeed="max">
        <route edges="-159 -5 17 422 701 927 1095 1607 1610 2751 2776 3657 4203 5847" />
    </vehicle>
    <vehicle id="car634" type="car" depart="443.80" departLane="best" departSpeed="max">
        <route edges="-5608 -3982 -3934 -1230 -984 -28 -22 -5 17 422 701 749 752 802 928" />
    </vehicle>
    <vehicle id="car635" type="car" depart="444.50" departLane="best" departSpeed="max">
        <route edges="-5723 -5001 -4646 -3655 -2776 -2619 -1612 -1472 -1105 -927 -701 -422" />
    </vehicle>
    <vehicle id="car636" type="car" depart="445.20" departLane="best" departSpeed="max">
        <route edges="280 159 174 436 1468 1504 -3404 -3248 -2483 2731 2889 3960 -4204 -3675" />
    </vehicle>
    <vehicle id="car637" type="car" depart="445.90" departLane="best" departSpeed="max">
        <route edges="3986 4533 4781 -2264 -1733 -279 -154 -3 17 422 701 749 752 796 -735" />
    </vehicle>
    <vehicle id="car638" type="car" depart="446.60" departLane="best" departSpeed="max">
        <route edges="-2882 -934 928 -805 -735 -703 -422 -17 5 22 30 -1222 -984" />
    </vehicle>
    <vehicle id="car639" type="car" depart="447.30" departLane="best" departSpeed="max">
        <route edges="436 1468 1502 -1485 -928 934 -1942 2619 2776 3655 3946 3953 4659" />
    </vehicle>
    <vehicle id="car640" type="car" depart="448.00" departLane="best" departSpeed="max">
        <route edges="4533 4781 -2264 -1733 -279 -154 152 1449" />
    </vehicle>
    <vehicle id="car641" type="car" depart="448.70" departLane="best" departSpeed="max">
        <route edges="793 -807 -719 735 805 1951 -2483 2731 2889" />
    </vehicle>
    <vehicle id="car642" type="car" depart="449.40" departLane="best" departSpeed="max">
        <route edges="-558 552 2367 -3404 -3248 -2483 2731 2889 3960 -4204 -3675 3657 4203 5847" />
    </vehicle>
    <vehicle id="car643" type="car" depart="450.10" departLane="best" departSpeed="max">
        <route edges="-5608 -3982 -3934 -1230 -984 -28 40 3899 5228 5239" />
    </vehicle>
    <vehicle id="car644" type="car" depart="450.80" departLane="best" departSpeed="max">
        <route edges="2619 2776 3675 4204 -3960 -2889 -2731 2483 3248 3404 -2367 2373 2510 4892 -3532 -3008 -2745 -2506 -2373" />
    </vehicle>
    <vehicle id="car645" type="car" depart="451.50" departLane="best" departSpeed="max">
        <route edges="-793 1468 1504 -3404 -3248 -2483 2731 2889 3960 -4204 4206 5016 5484" />
    </vehicle>
    <vehicle id="truck43" type="truck_truck" depart="451.50" departLane="best" departSpeed="max">
        <route edges="-3980 -3934 -1230 -984 -28 -22 -5 7 411 1468 1502" />
    </vehicle>
    <vehicle id="moto43" type="moto_motorcycle" depart="451.50" departLane="best" departSpeed="max">
        <route edges="3892 4775 -5228 -3899 -40 28 984 1230" />
    </vehicle>
    <vehicle id="car646" type="car" depart="452.20" departLane="best" departSpeed="max">
        <route edges="-5723 -5001 -4646 -3655 -2776 -2619 -1612 -1472 -1105 -927 -701" />
    </vehicle>
    <vehicle id="car647" type="car" depart="452.90" departLane="best" departSpeed="max">
        <route edges="-2373 -552 -307 -290 436 793 -807 -426 412 2496 -3919 3927 3969" />
    </vehicle>
    <vehicle id="car648" type="car" depart="453.60" departLane="best" departSpeed="max">
        <route edges="-3980 -3934 -1230 -984 -28 -22 159 174 290 307 552 2373 2506 2745 3018 3546" />
    </vehicle>
    <vehicle id="car649" type="car" depart="454.30" departLane="best" departSpeed="max">
        <route edges="-5224 -3969 -3927 -3888 -3883 -1449 -152 -3 17 412" />
    </vehicle>
    <vehicle id="car650" type="car" depart="455.00" departLane="best" departSpeed="max">
        <route edges="-4644 -1504 -1468 -436 -174 -159" />
    </vehicle>
    <vehicle id="bus26" type="bus_bus" depart="455.00" departLane="best" departSpeed="max">
        <route edges="3128 3366 -3137 -1111 -927 -701 703" />
    </vehicle>
    <vehicle id="car651" type="car" depart="455.70" departLane="best" departSpeed="max">
        <route edges="984 1222 -30 -22 -5 17 412 2496 -3919 4523 -4769" />
    </vehicle>
    <vehicle id="car652" type="car" depart="456.40" departLane="best" departSpeed="max">
        <route edges="-4651 4647 -4203 -3657 -2776 -2619 -1612 -1472 -1105 -927 -701 -422 -17 5 22 40 3899 5228 5239" />
    </vehicle>
    <vehicle id="car653" type="car" depart="457.10" departLane="best" departSpeed="max">
        <route edges="-2993 -1485 -928 934 -1942 2619 2776 3655" />
    </vehicle>
    <vehicle id="car654" type="car" depart="457.80" departLane="best" departSpeed="max">
        <route edges="3129 -1610 1612 1942 -934 928 1951 3248 3404 -1504" />
    </vehicle>
    <vehicle id="car655" type="car" depart="458.50" departLane="best" departSpeed="max">
        <route edges="-1951 -928 934 -1942 2619 2776 3655 4646 5005" />
    </vehicle>
    <vehicle id="car656" type="car" depart="459.20" departLane="best" departSpeed="max">
        <route edges="-4659 -3953 -3946 -3655 -2776 -2619 1942 -934 928 1485 -1502 -1468 -411 144" />
    </vehicle>
    <vehicle id="car657" type="car" depart="459.90" departLane="best" departSpeed="max">
        <route edges="-5852 -3372 3366 3398 -3514 -2496 -412 426 807 -793 -436 290 307 552 2373 2506 2745 3018 3546" />
    </vehicle>
    <vehicle id="car658" type="car" depart="460.60" departLane="best" departSpeed="max">
        <route edges="1610 -3129 -2779 -2725 -1111 -927 -701 -422 -17 7" />
    </vehicle>
    <vehicle id="car659" type="car" depart="461.30" departLane="best" departSpeed="max">
        <route edges="-4659 -3953 -3946 -3655 -2776 -2751 -3129 3128 3366 3398 -3514 -3919 -3888 -3508 3512 3892 4775" />
    </vehicle>
    <vehicle id="car660" type="car" depart="462.00" departLane="best" departSpeed="max">
        <route edges="-5852 -3372 3366 3398 -3514 -2496 -412 426 807 -793 -436 290 305" />
    </vehicle>
    <vehicle id="truck44" type="truck_truck" depart="462.00" departLane="best" departSpeed="max">
        <route edges="-5723 -5001 -4646 -3655 -2776 -2751 -3129 3128 3372 5852" />
    </vehicle>
    <vehicle id="moto44" type="moto_motorcycle" depart="462.00" departLane="best" departSpeed="max">
        <route edges="-4892 -2510 -2373 -552 -307 -290 -174 -159 22 28 984 1222" />
    </vehicle>
    <vehicle id="car661" type="car" depart="462.70" departLane="best" departSpeed="max">
        <route edges="-4785 4781 -2264 -1733 -279 -154 299 2496 -3919 3927 3967" />
    </vehicle>
    <vehicle id="car662" type="car" depart="463.40" departLane="best" departSpeed="max">
        <route edges="-3888 -3883 -1449 -152 299 2496 3514 -3398 -3366 -3128 -2779" />
    </vehicle>
    <vehicle id="car663" type="car" depart="464.10" departLane="best" departSpeed="max">
        <route edges="2751 -2619 1942 -934 928 1485 -1502 -1468 -436 290" />
    </vehicle>
    <vehicle id="car664" type="car" depart="464.80" departLane="best" departSpeed="max">
        <route edges="-4772 -4523 3919 -2496 -412 422 701 927 1111 3137 3398" />
    </vehicle>
    <vehicle id="car665" type="car" depart="465.50" departLane="best" departSpeed="max">
        <route edges="-3910 -3657 -2776 -2751 -3129 3128 3366 3398 -3514 -3919 3927 3971 4769 -4523" />
    </vehicle>
    <vehicle id="car666" type="car" depart="466.20" departLane="best" departSpeed="max">
        <route edges="-5352 -4892 -2510 -2373 -552 -307 -290 436 -411 -7 3 152 972" />
    </vehicle>
    <vehicle id="car667" type="car" depart="466.90" departLane="best" departSpeed="max">
        <route edges="-3967 -3927 3919 3514 -3398 -3366 -3128 3129 2751 2776 3655 4646 5001 5723" />
    </vehicle>
    <vehicle id="car668" type="car" depart="467.60" departLane="best" departSpeed="max">
        <route edges="-5493 -3392 -3128 -2779 -2725 -1111 -927 -701 -422 -17 5 -280" />
    </vehicle>
    <vehicle id="car669" type="car" depart="468.30" departLane="best" departSpeed="max">
        <route edges="3953 4647 -4203 -3657 3675 4204 -3960 -2889 -2731 2483" />
    </vehicle>
    <vehicle id="car670" type="car" depart="469.00" departLane="best" departSpeed="max">
        <route edges="4647 -4203 -3657 -2776 -2619 1942 -934 928 1485 -1502 -1468 -436 290 307 552 2367" />
    </vehicle>
    <vehicle id="car671" type="car" depart="469.70" departLane="best" departSpeed="max">
        <route edges="3927 3971 4769 -4523 3919 3514 -3398 -3137 -1111 -927 -701" />
    </vehicle>
    <vehicle id="car672" type="car" depart="470.40" departLane="best" departSpeed="max">
        <route edges="-4644 -1504 1502 -1485 -928 934 -1942" />
    </vehicle>
    <vehicle id="car673" type="car" depart="471.10" departLane="best" departSpeed="max">
        <route edges="-5723 -5001 -4646 -3655 3675 4204 -3960 -2889 -2731 2483 3248 3404 -2367 2373 2510 4892 5352 5611" />
    </vehicle>
    <vehicle id="car674" type="car" depart="471.80" departLane="best" departSpeed="max">
        <route edges="3953 4647 -4203 -3657 -2776 -2619 -1612 -1472 -1105 -927 -701 -422 -17 5 22 28 984 1230 3934 3986 4533" />
    </vehicle>
    <vehicle id="car675" type="car" depart="472.50" departLane="best" departSpeed="max">
        <route edges="5228 -4775 -3892 3890 -3899 -40 28 984 1230 3934" />
    </vehicle>
    <vehicle id="bus27" type="bus_bus" depart="472.50" departLane="best" departSpeed="max">
        <route edges="752 802 968 2483 3248 3404 -2367 2373 2506 2745 3018 3546" />
    </vehicle>
    <vehicle id="truck45" type="truck_truck" depart="472.50" departLane="best" departSpeed="max">
        <route edges="-2261 -30 -22 -5 17 426 -719 -703 -422" />
    </vehicle>
    <vehicle id="moto45" type="moto_motorcycle" depart="472.50" departLane="best" departSpeed="max">
        <route edges="2373 2510 4892 -3532 -3008 -2745 -2506 -2373 -552 -307 -290 -174 -159 22 28 984 1230 3934 3982 5608" />
    </vehicle>
    <vehicle id="car676" type="car" depart="473.20" departLane="best" departSpeed="max">
        <route edges="-280 279 3899 -3890" />
    </vehicle>
    <vehicle id="car677" type="car" depart="473.90" departLane="best" departSpeed="max">
        <route edges="-2993 -1502 -1468 793 -807 -426 412 2496 -3919 3927 3969 5224" />
    </vehicle>
    <vehicle id="car678" type="car" depart="474.60" departLane="best" departSpeed="max">
        <route edges="-1485 -928 934 -1942 -1612 1610 -3129 3128 3366" />
    </vehicle>
    <vehicle id="car679" type="car" depart="475.30" departLane="best" departSpeed="max">
        <route edges="-4659 -3953 -3946 -3655 -2776 -2619 -1612 -1472 -1105 -927 -701 -422 -17 5 22 40 3899 5228 5239" />
    </vehicle>
    <vehicle id="car680" type="car" depart="476.00" departLane="best" departSpeed="max">
        <route edges="-5723 -5001 -4646 -3655 3657" />
    </vehicle>
    <vehicle id="car681" type="car" depart="476.70" departLane="best" departSpeed="max">
        <route edges="-2496 -412 426 807 -793 1468 1504 -2367 -552" />
    </vehicle>
    <vehicle id="car682" type="car" depart="477.40" departLane="best" departSpeed="max">
        <route edges="984 1222 -30 -22 -5 7 411 1468 1504 4644" />
    </vehicle>
    <vehicle id="car683" type="car" depart="478.10" departLane="best" departSpeed="max">
        <route edges="-5615 -5352 -4892 -2510 -2373 -552 -307 -290 -174 -159 -280 279 1733 2264 -4781 4785" />
    </vehicle>
    <vehicle id="car684" type="car" depart="478.80" departLane="best" departSpeed="max">
        <route edges="3675 4204 -3960 -2889 -2731 2483 -1951 -805 -735 -703 -422 -17 5 22 28 984 1230 -2500 -2264" />
    </vehicle>
    <vehicle id="car685" type="car" depart="479.50" departLane="best" departSpeed="max">
        <route edges="793 -807 -719 735 805 -928 934 -1942 2619 2776 3655 3946 3953" />
    </vehicle>
    <vehicle id="car686" type="car" depart="480.20" departLane="best" departSpeed="max">
        <route edges="-5459 -5005 -4646 -3655 -2776 -2619 -1612 -1472 -1105 -927 -701 -422 -17 5 22 28 984 1230 3934 3982" />
    </vehicle>
    <vehicle id="car687" type="car" depart="480.90" departLane="best" departSpeed="max">
        <route edges="-4644 -1504 -1468 -411 -7 5 22 28 984 1230 3934 3982 5608" />
    </vehicle>
    <vehicle id="car688" type="car" depart="481.60" departLane="best" departSpeed="max">
        <route edges="3129 2751 2776 3655 3946" />
    </vehicle>
    <vehicle id="car689" type="car" depart="482.30" departLane="best" departSpeed="max">
        <route edges="-3248 -1951 -805 -735 718 752" />
    </vehicle>
    <vehicle id="car690" type="car" depart="483.00" departLane="best" departSpeed="max">
        <route edges="-5239 -5228 -3899 -40 -22 -5 17 422 701 927 1095 1607 1610 2751 2776 3655 4646 5001 5723" />
    </vehicle>
    <vehicle id="truck46" type="truck_truck" depart="483.00" departLane="best" departSpeed="max">
        <route edges="5611 -3538 -3008 -2745 -2506 -2373 -552 -307 -290 436 793 -807 -426 412 2496 -3919 3927 3967" />
    </vehicle>
    <vehicle id="moto46" type="moto_motorcycle" depart="483.00" departLane="best" departSpeed="max">
        <route edges="-2261 -30 -22 159 174 290 307 552 2373 2506 2745 3018 3540" />
    </vehicle>
    <vehicle id="car691" type="car" depart="483.70" departLane="best" departSpeed="max">
        <route edges="-1725 -1454 -782 280 -5 17 422 701 749 752 802 968 2731 -2882" />
    </vehicle>
    <vehicle id="car692" type="car" depart="484.40" departLane="best" departSpeed="max">
        <route edges="-4203 -3657 -2776 -2751 -3129 3128 3366 3398 -3514 -3919 4523" />
    </vehicle>
    <vehicle id="car693" type="car" depart="485.10" departLane="best" departSpeed="max">
        <route edges="-4644 -1504 1502 -1485 -928 934 -1942 -1612 1610 -3129 3128 3372 5852" />
    </vehicle>
    <vehicle id="car694" type="car" depart="485.80" departLane="best" departSpeed="max">
        <route edges="4533 4781 -2264 -1733 -279 -154 -3 17 422 701 927 1095 1607 1610 2751 2776 3675 4206 5016 5488" />
    </vehicle>
    <vehicle id="car695" type="car" depart="486.50" departLane="best" departSpeed="max">
        <route edges="-5723 -5001 -4646 -3655 3675 4204 -3960 -2889 -2882" />
    </vehicle>
    <vehicle id="car696" type="car" depart="487.20" departLane="best" departSpeed="max">
        <route edges="-3980 -3934 -1230 -984 -28 -22 159 174 290 305" />
    </vehicle>
    <vehicle id="car697" type="car" depart="487.90" departLane="best" departSpeed="max">
        <route edges="552 2367 -1504 -1468 793 -807 -426 412 2496 3514 -3398 -3137" />
    </vehicle>
    <vehicle id="car698" type="car" depart="488.60" departLane="best" departSpeed="max">
        <route edges="1485 -1502 1504 4644" />
    </vehicle>
    <vehicle id="car699" type="car" depart="489.30" departLane="best" departSpeed="max">
        <route edges="-796 802 968 2731 2889 3960 -4204 4206 5016 5488" />
    </vehicle>
    <vehicle id="car700" type="car" depart="490.00" departLane="best" departSpeed="max">
        <route edges="-5847 -4203 -3657 3675 4206 5016 5484" />
    </vehicle>
    <vehicle id="bus28" type="bus_bus" depart="490.00" departLane="best" departSpeed="max">
        <route edges="-2496 -299 152 1449 3883 3888 3927 3971" />
    </vehicle>
    <vehicle id="car701" type="car" depart="490.70" departLane="best" departSpeed="max">
        <route edges="-1485 -928 934 -1942 -1612 -1607" />
    </vehicle>
    <vehicle id="car702" type="car" depart="491.40" departLane="best" departSpeed="max">
        <route edges="1230 -2500 -2264 -1733 -279 280 159 174 290 307 552 2373 2506 2745 3008 3532" />
    </vehicle>
    <vehicle id="car703" type="car" depart="492.10" departLane="best" departSpeed="max">
        <route edges="1454 -1488 -1449 -152 -3 5 22 28 984 1230 3934 3986 4533 4781" />
    </vehicle>
    <vehicle id="car704" type="car" depart="492.80" departLane="best" departSpeed="max">
        <route edges="-5224 -3969 -3927 3919 3514 -3398 -3366 -3128 3129 2751 2776 3655 3946" />
    </vehicle>
    <vehicle id="car705" type="car" depart="493.50" departLane="best" departSpeed="max">
        <route edges="-558 -307 -290 -174 -159 -280 279 3899" />
    </vehicle>
    <vehicle id="truck47" type="truck_truck" depart="493.50" departLane="best" departSpeed="max">
        <route edges="1454 -1488 -1449 -152 -3 17 422 701 927 1095 1607 1610 2751 2776 3655 4646 5001 5723" />
    </vehicle>
    <vehicle id="moto47" type="moto_motorcycle" depart="493.50" departLane="best" departSpeed="max">
        <route edges="3899 -3890 -3512 3508 3888 3919 3514 -3398 -3366 -3128 3129 2751 2776 3657 4203" />
    </vehicle>
    <vehicle id="car706" type="car" depart="494.20" departLane="best" departSpeed="max">
        <route edges="-3967 -3927 3919 -2496 -412 426 -719 718" />
    </vehicle>
    <vehicle id="car707" type="car" depart="494.90" departLane="best" departSpeed="max">
        <route edges="-5493 -3392 3366 3398 -3514 -2496 -299 154 279 3899 5228 5239" />
    </vehicle>
    <vehicle id="car708" type="car" depart="495.60" departLane="best" departSpeed="max">
        <route edges="17 412 2496 -3919 -3888 -3508 3512 3892 4775 -5228" />
    </vehicle>
    <vehicle id="car709" type="car" depart="496.30" departLane="best" departSpeed="max">
        <route edges="-5239 -5228 -3899 -40 -22 -5 17 422 701 927 1111 2725 2779" />
    </vehicle>
    <vehicle id="car710" type="car" depart="497.00" departLane="best" departSpeed="max">
        <route edges="-3512 -1725 -1454 -782 280 159 174 290 307 552 2373 2506 2745 3018 3546" />
    </vehicle>
    <vehicle id="car711" type="car" depart="497.70" departLane="best" departSpeed="max">
        <route edges="-3986 -3934 -1230 -984 -28 -22 -5 7 411 1468 1504 4644" />
    </vehicle>
    <vehicle id="car712" type="car" depart="498.40" departLane="best" departSpeed="max">
        <route edges="2745 3008 3532 -4892 -2510 -2373 2367 -1504 1502 -1485 -928 934 -1942 -1612 1610 -3129 3128 3392 5493" />
    </vehicle>
    <vehicle id="car713" type="car" depart="499.10" departLane="best" departSpeed="max">
        <route edges="796 805 1951 3248 3404 -2367 -552 -307 -290" />
    </vehicle>
    <vehicle id="car714" type="car" depart="499.80" departLane="best" departSpeed="max">
        <route edges="-4659 -3953 -3946 -3655 -2776 -2751 -3129 3128 3366 3398" />
    </vehicle>
    <vehicle id="car715" type="car" depart="500.50" departLane="best" departSpeed="max">
        <route edges="-411 -7 17 422 701 927 1111 2725" />
    </vehicle>
    <vehicle id="car716" type="car" depart="501.20" departLane="best" departSpeed="max">
        <route edges="-3934 -1230 -984 -28 -22 -5 17 422 701 749 752 802 968 2731 2889 3960 -4204" />
    </vehicle>
    <vehicle id="car717" type="car" depart="501.90" departLane="best" departSpeed="max">
        <route edges="-2619 -1612 1610 2751 2776 3655 4646 5005 5479 -5721 -5001" />
    </vehicle>
    <vehicle id="car718" type="car" depart="502.60" departLane="best" departSpeed="max">
        <route edges="-3883 -1449 -152 -3 7 411 -436 290 307 558" />
    </vehicle>
    <vehicle id="car719" type="car" depart="503.30" departLane="best" departSpeed="max">
        <route edges="-305 -290 436 793 -807 -719" />
    </vehicle>
    <vehicle id="car720" type="car" depart="504.00" departLane="best" departSpeed="max">
        <route edges="-5852 -3372 3366 3398 -3514 -2496 -412 426 807 -793 -436 290 307 552 2373 2506 2745 3008 3538 -5611" />
    </vehicle>
    <vehicle id="truck48" type="truck_truck" depart="504.00" departLane="best" departSpeed="max">
        <route edges="-2496 -412 426 807 -793 -436 290 307 552 2373 2510 4892 5352 5615" />
    </vehicle>
    <vehicle id="moto48" type="moto_motorcycle" depart="504.00" departLane="best" departSpeed="max">
        <route edges="-3546 -3018 -2745 -2506 -2373 -552 -307 -290 -174 -159 -280 782 -972" />
    </vehicle>
    <vehicle id="car721" type="car" depart="504.70" departLane="best" departSpeed="max">
        <route edges="299 -412 426 807 -793 -436 290" />
    </vehicle>
    <vehicle id="car722" type="car" depart="505.40" departLane="best" departSpeed="max">
        <route edges="-5608 -3982 -3934 -1230 -984 -28 -22 159 174 290" />
    </vehicle>
    <vehicle id="car723" type="car" depart="506.10" departLane="best" departSpeed="max">
        <route edges="-3980 -3934 -1230 -984 -28 -22 -5 17 422 703 735 805 1485 -1502 -1468" />
    </vehicle>
    <vehicle id="car724" type="car" depart="506.80" departLane="best" departSpeed="max">
        <route edges="5721 -5479 -5005 -4646 -3655 -2776 -2619 1942 -934 928 1485 2993" />
    </vehicle>
    <vehicle id="car725" type="car" depart="507.50" departLane="best" departSpeed="max">
        <route edges="752 796 -735 -703 -422 -17 3 154 279 1733 2264 -4781 -4533 -3986 -3934" />
    </vehicle>
    <vehicle id="bus29" type="bus_bus" depart="507.50" departLane="best" departSpeed="max">
        <route edges="-3008 -2745 -2506 -2373 -552 -307 -290 -174 -159 -280 279 3899 5228 5239" />
    </vehicle>
    <vehicle id="car726" type="car" depart="508.20" departLane="best" departSpeed="max">
        <route edges="-4644 -1504 1502 -1485 -928 934 -1942 -1612" />
    </vehicle>
    <vehicle id="car727" type="car" depart="508.90" departLane="best" departSpeed="max">
        <route edges="-558 -307 -290 -174 -159 22 28 984 1230 3934 3982 5608" />
    </vehicle>
    <vehicle id="car728" type="car" depart="509.60" departLane="best" departSpeed="max">
        <route edges="1468 1504 -3404 -3248 -2483 2731" />
    </vehicle>
    <vehicle id="car729" type="car" depart="510.30" departLane="best" departSpeed="max">
        <route edges="-5721 -5001 -4646 -3655 3675 4206 5016 5488" />
    </vehicle>
    <vehicle id="car730" type="car" depart="511.00" departLane="best" departSpeed="max">
        <route edges="-5239 -5228 -3899 -40 28 984 1230 3934 3982 5608" />
    </vehicle>
    <vehicle id="car731" type="car" depart="511.70" departLane="best" departSpeed="max">
        <route edges="2619 -2751 -3129 3128 3366 3398 -3514 -3919 -3888 -3508 3512 3892 4775" />
    </vehicle>
    <vehicle id="car732" type="car" depart="512.40" departLane="best" departSpeed="max">
        <route edges="-4659 4647 -4203 -3657 3675 4204 -3960 -2889 -2731 2483 3248 3404 -1504 1502" />
    </vehicle>
    <vehicle id="car733" type="car" depart="513.10" departLane="best" departSpeed="max">
        <route edges="-5852 -3372 3366 3398 -3514 -3919 -3888 -3883" />
    </vehicle>
    <vehicle id="car734" type="car" depart="513.80" departLane="best" departSpeed="max">
        <route edges="-5847 -4203 -3657 -2776 -2619 -1612 -1472 -1105 -927 -701 -422 -17 5 22 28 984 1230 -2500 -2264" />
    </vehicle>
    <vehicle id="car735" type="car" depart="514.50" departLane="best" departSpeed="max">
        <route edges="-558 -307 -290 -174 -159 22 28 984 1230 3934 3986 4533 4781" />
    </vehicle>
    <vehicle id="truck49" type="truck_truck" depart="514.50" departLane="best" departSpeed="max">
        <route edges="3008 3532 -4892 -2510 -2373 -552 -307 -290 -174 -159 -280 279 1733 2264 -4781" />
    </vehicle>
    <vehicle id="moto49" type="moto_motorcycle" depart="514.50" departLane="best" departSpeed="max">
        <route edges="426 807 -793 -436 -174 -159 -280 279 1733 2264 -4781 -4533 -3986 -3934" />
    </vehicle>
    <vehicle id="car736" type="car" depart="515.20" departLane="best" departSpeed="max">
        <route edges="-3967 -3927 3919 -2496 -412 422 701 749 752 802 928" />
    </vehicle>
    <vehicle id="car737" type="car" depart="515.90" departLane="best" departSpeed="max">
        <route edges="1610 -3129 -2779 -2725 -1111 -927 -701 -422 -17 5 22 30 -1222 -984 -28" />
    </vehicle>
    <vehicle id="car738" type="car" depart="516.60" departLane="best" departSpeed="max">
        <route edges="5479 -5721 -5001 -4646 -3655 -2776 -2751 -3129 3128 3366 3398 -3514 -3919 4523 4772" />
    </vehicle>
    <vehicle id="car739" type="car" depart="517.30" departLane="best" departSpeed="max">
        <route edges="-3508 -1725 -1454 -782 280 159 174 436 1468 1502 2993" />
    </vehicle>
    <vehicle id="car740" type="car" depart="518.00" departLane="best" departSpeed="max">
        <route edges="-558 -307 -290 436 1468 1502 -1485 -928 934 -1942 -1612 -1607" />
    </vehicle>
    <vehicle id="car741" type="car" depart="518.70" departLane="best" departSpeed="max">
        <route edges="-2993 -1485 -928 -802 -752 -749" />
    </vehicle>
    <vehicle id="car742" type="car" depart="519.40" departLane="best" departSpeed="max">
        <route edges="-5488 -5016 -4206 -3675 -2776 -2619 -1612 -1472 -1105 -927 -701 -422 -17 5 22 40 1733 2264 2500" />
    </vehicle>
    <vehicle id="car743" type="car" depart="520.10" departLane="best" departSpeed="max">
        <route edges="-305 -290 436 1468 1502 -1485 -928 934" />
    </vehicle>
    <vehicle id="car744" type="car" depart="520.80" departLane="best" departSpeed="max">
        <route edges="2776 3675 4204 -3960 -2889 -2731 2483 3248 3404 -1504 -1468 -411 -7 3 154 279 1733 2264 -4781 4785 -5345" />
    </vehicle>
    <vehicle id="car745" type="car" depart="521.50" departLane="best" departSpeed="max">
        <route edges="-436 -174 -144 411 1468 1504 -3404 -3248 -2483 2731 2889 3960 -4204 4206 5016 5484" />
    </vehicle>
    <vehicle id="car746" type="car" depart="522.20" departLane="best" departSpeed="max">
        <route edges="-5615 -5352 -4892 -2510 -2373 -552 -307 -290 436 793 -807 -426 412 2496 -3919 4523" />
    </vehicle>
    <vehicle id="car747" type="car" depart="522.90" departLane="best" departSpeed="max">
        <route edges="-3980 -3934 -1230 -984 -28 -22 159 174 290 307 552 2373 2510 4892 5352" />
    </vehicle>
    <vehicle id="car748" type="car" depart="523.60" departLane="best" departSpeed="max">
        <route edges="-4659 -3953 -3946 -3655 -2776 -2619 -1612 -1472 -1105 -927 -701 -422 -17 5 22 28 984 1230 3934 3980" />
    </vehicle>
    <vehicle id="car749" type="car" depart="524.30" departLane="best" departSpeed="max">
        <route edges="805 1951 3248 3404 -2367 2373 2506 2745 3018 3540" />
    </vehicle>
    <vehicle id="car750" type="car" depart="525.00" departLane="best" departSpeed="max">
        <route edges="3398 -3514 -2496 -412 422 701 927 1095 1607 1610 2751 2776 3655 4646" />
    </vehicle>
    <vehicle id="bus30" type="bus_bus" depart="525.00" departLane="best" departSpeed="max">
        <route edges="-2776 -2619 1942 -934 928 1485 -1502 -1468 -436 290 305" />
    </vehicle>
    <vehicle id="truck50" type="truck_truck" depart="525.00" departLane="best" departSpeed="max">
        <route edges="-5615 -5352 -4892 -2510 -2373 2367 -3404 -3248 -2483 2731 2889 3960 -4204 4206 5016 5484" />
    </vehicle>
    <vehicle id="moto50" type="moto_motorcycle" depart="525.00" departLane="best" departSpeed="max">
        <route edges="703 719 807 -793 1468" />
    </vehicle>
    <vehicle id="car751" type="car" depart="525.70" departLane="best" departSpeed="max">
        <route edges="1725 3508 -3883 -1449 -152 -3 7 411 1468 1502 -1485" />
    </vehicle>
    <vehicle id="car752" type="car" depart="526.40" departLane="best" departSpeed="max">
        <route edges="-5488 -5016 -4206 -3675 -2776 -2619 -1612 -1472 -1105 -927 749 752" />
    </vehicle>
    <vehicle id="car753" type="car" depart="527.10" departLane="best" departSpeed="max">
        <route edges="3137 -3366 -3128 3129 2751 2776 3655 4646 5001" />
    </vehicle>
    <vehicle id="car754" type="car" depart="527.80" departLane="best" departSpeed="max">
        <route edges="-5852 -3372 -3128 3129 -1610 1612 1942 -934 928 1485 -1502 1504 4644" />
    </vehicle>
    <vehicle id="car755" type="car" depart="528.50" departLane="best" departSpeed="max">
        <route edges="-701 -422 -17 7 411 1468 1504 -3404" />
    </vehicle>
    <vehicle id="car756" type="car" depart="529.20" departLane="best" departSpeed="max">
        <route edges="-984 -28 40 3899 -3890 -3512 3508 3888" />
    </vehicle>
    <vehicle id="car757" type="car" depart="529.90" departLane="best" departSpeed="max">
        <route edges="3919 3514 -3398 -3366 -3128" />
    </vehicle>
    <vehicle id="car758" type="car" depart="530.60" departLane="best" departSpeed="max">
        <route edges="1612 1942 -934 928 1485 -1502" />
    </vehicle>
    <vehicle id="car759" type="car" depart="531.30" departLane="best" departSpeed="max">
        <route edges="7 411 1468 1504 -3404 -3248 -2483 2731 2889 3960 -4204 -3675 -2776" />
    </vehicle>
    <vehicle id="car760" type="car" depart="532.00" departLane="best" departSpeed="max">
        <route edges="-1454 -782 280 159 174 290 307 552 2373 2506 2745 3008 3538 -5611" />
    </vehicle>
    <vehicle id="car761" type="car" depart="532.70" departLane="best" departSpeed="max">
        <route edges="-30 -22 -5 17 412" />
    </vehicle>
    <vehicle id="car762" type="car" depart="533.40" departLane="best" departSpeed="max">
        <route edges="5001 5721 -5479 -5005 -4646 -3655 3675 4204 -3960 -2889 -2731 2483 3248 3404 -2367 -552 558" />
    </vehicle>
    <vehicle id="car763" type="car" depart="534.10" departLane="best" departSpeed="max">
        <route edges="2751 -2619 1942 -934 928 1485 -1502 -1468 -436 -174" />
    </vehicle>
    <vehicle id="car764" type="car" depart="534.80" departLane="best" departSpeed="max">
        <route edges="-2993 -1485 -928 934 -1942 2619 2776 3655 3946 -3910" />
    </vehicle>
    <vehicle id="car765" type="car" depart="535.50" departLane="best" departSpeed="max">
        <route edges="-4204 -3675 -2776 -2751 -3129 3128 3366 3398 -3514 -3919 3927 3969" />
    </vehicle>
    <vehicle id="truck51" type="truck_truck" depart="535.50" departLane="best" departSpeed="max">
        <route edges="-3657 -2776 -2619 1942 -934 928 -805 -735 719 -426 422" />
    </vehicle>
    <vehicle id="moto51" type="moto_motorcycle" depart="535.50" departLane="best" departSpeed="max">
        <route edges="-5608 -3982 -3934 -1230 -984 -28 40 -279 -154 299 2496 -3919 4523" />
    </vehicle>
    <vehicle id="car766" type="car" depart="536.20" departLane="best" departSpeed="max">
        <route edges="-3128 3129 2751 2776 3655 4646 5001 5723" />
    </vehicle>
    <vehicle id="car767" type="car" depart="536.90" departLane="best" departSpeed="max">
        <route edges="-4533 -3986 -3934 -1230 -984 -28 -22 -5 17 422 701 927 1111 2725 -2777 -1105 -927" />
    </vehicle>
    <vehicle id="car768" type="car" depart="537.60" departLane="best" departSpeed="max">
        <route edges="3008 3532 -4892 -2510 -2373 2367 4644" />
    </vehicle>
    <vehicle id="car769" type="car" depart="538.30" departLane="best" departSpeed="max">
        <route edges="1230 -2500 -2264 -1733 -279 -154 -3 17 422 701 927 1095 1607 1610 2751 2776 3657 4203" />
    </vehicle>
    <vehicle id="car770" type="car" depart="539.00" departLane="best" departSpeed="max">
        <route edges="-805 -796 802 968 2731 2889 3960 -4204 -3675" />
    </vehicle>
    <vehicle id="car771" type="car" depart="539.70" departLane="best" departSpeed="max">
        <route edges="-3883 -1449 -152 299 2496 3514 -3398 -3366 3392" />
    </vehicle>
    <vehicle id="car772" type="car" depart="540.40" departLane="best" departSpeed="max">
        <route edges="-3540 -3018 -2745 -2506 -2373 -552 -307 -290 436 793" />
    </vehicle>
    <vehicle id="car773" type="car" depart="541.10" departLane="best" departSpeed="max">
        <route edges="-3980 -3934 -1230 -984 -28 -22 -5 17 422 701 927 1095 1607 1610 2751 2776 3655 4646 5005 5479 -5721 -5001" />
    </vehicle>
    <vehicle id="car774" type="car" depart="541.80" departLane="best" departSpeed="max">
        <route edges="-3532 -3008 -2745 -2506 -2373 -552 -307 -290 436" />
    </vehicle>
    <vehicle id="car775" type="car" depart="542.50" departLane="best" departSpeed="max">
        <route edges="5352 5611 -3538 -3008 -2745 -2506 -2373 -552 -307 -290 436 793 -807 -426 412 2496 -3919 3927 3969 5224" />
    </vehicle>
    <vehicle id="bus31" type="bus_bus" depart="542.50" departLane="best" departSpeed="max">
        <route edges="-5345 -3982 -3934 -1230 -984 -28 40 -279 782 -972 -152" />
    </vehicle>
    <vehicle id="car776" type="car" depart="543.20" departLane="best" departSpeed="max">
        <route edges="-3953 -3946 -3655 -2776 -2619 -1612 -1472 -1105 -927 -701 -422 -17 5 -280" />
    </vehicle>
    <vehicle id="car777" type="car" depart="543.90" departLane="best" departSpeed="max">
        <route edges="1607 -1472 -1105 -927 -701 -422 -17 5 22 28 984 1230" />
    </vehicle>
    <vehicle id="car778" type="car" depart="544.60" departLane="best" departSpeed="max">
        <route edges="805 -928 934 -1942 2619 2776 3655 4646 5005 5459" />
    </vehicle>
    <vehicle id="car779" type="car" depart="545.30" departLane="best" departSpeed="max">
        <route edges="703 719 -426 -17 5 22 40 3899 5228 5239" />
    </vehicle>
    <vehicle id="car780" type="car" depart="546.00" departLane="best" departSpeed="max">
        <route edges="-3967 -3927 -3888 -3508 -1725 -1454 -782 280 -5" />
    </vehicle>
    <vehicle id="truck52" type="truck_truck" depart="546.00" departLane="best" departSpeed="max">
        <route edges="-5847 -4203 -3657 -2776 -2619 -1612 -1472 -1105 -927 -701 -422 -17 5 22 40 1733 -2261" />
    </vehicle>
    <vehicle id="moto52" type="moto_motorcycle" depart="546.00" departLane="best" departSpeed="max">
        <route edges="1612 1942 -934 928 1485 -1502 1504 -2367 2373 2506 2745 3018 3540" />
    </vehicle>
    <vehicle id="car781" type="car" depart="546.70" departLane="best" departSpeed="max">
        <route edges="-5239 -5228 -3899 -40 -22 -5 17 422 703 719 -426" />
    </vehicle>
    <vehicle id="car782" type="car" depart="547.40" departLane="best" departSpeed="max">
        <route edges="-5493 -3392 3366 3398 -3514 -2496 -299 154 279 3899 5228 -4775 -3892" />
    </vehicle>
    <vehicle id="car783" type="car" depart="548.10" departLane="best" departSpeed="max">
        <route edges="-5721 -5001 -4646 -3655 3657 4203 5847" />
    </vehicle>
    <vehicle id="car784" type="car" depart="548.80" departLane="best" departSpeed="max">
        <route edges="1942 -934 928 -805 -735 -703 -422 -17 5 22 28 984 1222 -30" />
    </vehicle>
    <vehicle id="car785" type="car" depart="549.50" departLane="best" departSpeed="max">
        <route edges="-927 -701 -422 426 807 -793 -436 290 307 552 2373 2506 2745 3018 3540" />
    </vehicle>
    <vehicle id="car786" type="car" depart="550.20" departLane="best" departSpeed="max">
        <route edges="-3657 -2776 -2619 -1612 -1472 -1105 -927 -701 -422 -17 5 22 28 984 1230 3934 3980" />
    </vehicle>
    <vehicle id="car787" type="car" depart="550.90" departLane="best" departSpeed="max">
        <route edges="-5615 -5352 -4892 -2510 -2373 -552 -307 -290 -174 -159 22 28 984 1230 3934" />
    </vehicle>
    <vehicle id="car788" type="car" depart="551.60" departLane="best" departSpeed="max">
        <route edges="2500 -1230 -984 -28 -22 -5 17 422 701 749 752 802 934 2882 -2731" />
    </vehicle>
    <vehicle id="car789" type="car" depart="552.30" departLane="best" departSpeed="max">
        <route edges="3008 3532 -4892 -2510 -2373 2367 -1504 1502 -1485 -928 934 -1942 -1612 -1472 -1105" />
    </vehicle>
    <vehicle id="car790" type="car" depart="553.00" departLane="best" departSpeed="max">
        <route edges="-5723 -5001 -4646 -3655 3657 4203 5847" />
    </vehicle>
    <vehicle id="car791" type="car" depart="553.70" departLane="best" departSpeed="max">
        <route edges="-5001 -4646 -3655 -2776 -2751 -3129 3128 3372 5852" />
    </vehicle>
    <vehicle id="car792" type="car" depart="554.40" departLane="best" departSpeed="max">
        <route edges="-3508 -1725 -1454 -782 280 -5 17 422 701 749" />
    </vehicle>
    <vehicle id="car793" type="car" depart="555.10" departLane="best" departSpeed="max">
        <route edges="-412 422 701 749 752 802 968 2731 2889 3960" />
    </vehicle>
    <vehicle id="car794" type="car" depart="555.80" departLane="best" departSpeed="max">
        <route edges="4775 -5228 -3899 -40 -22 159 174 290 307 552 2373 2510 4892 -3532 -3008 -2745 -2506" />
    </vehicle>
    <vehicle id="car795" type="car" depart="556.50" departLane="best" departSpeed="max">
        <route edges="-5852 -3372 3366 3398 -3514 -2496 -412 426 807 -793 -436 290 305" />
    </vehicle>
    <vehicle id="truck53" type="truck_truck" depart="556.50" departLane="best" departSpeed="max">
        <route edges="-3946 -3655 -2776 -2619 -1612 -1472 -1105 -927 -701 -422 -17 5 159" />
    </vehicle>
    <vehicle id="moto53" type="moto_motorcycle" depart="556.50" departLane="best" departSpeed="max">
        <route edges="40 -279 -154 -3 17 422 701 927 1095 1607 1610 2751 2776 3655 3946" />
    </vehicle>
    <vehicle id="car796" type="car" depart="557.20" departLane="best" departSpeed="max">
        <route edges="2510 4892 -3532 -3008 -2745 -2506 -2373 -552 -307 -290 436 793 -807 -426 412 2496 3514 -3398 -3366 3372 5852" />
    </vehicle>
    <vehicle id="car797" type="car" depart="557.90" departLane="best" departSpeed="max">
        <route edges="4785 -5345 -3982 -3934 -1230 -984 -28 40 -279 -154 152 1449 3883 -3508" />
    </vehicle>
    <vehicle id="car798" type="car" depart="558.60" departLane="best" departSpeed="max">
        <route edges="422 703 719 -426 -17 5 22 40 3899 -3890 -3512" />
    </vehicle>
    <vehicle id="car799" type="car" depart="559.30" departLane="best" departSpeed="max">
        <route edges="5001 5721 -5479 -5005 -4646 -3655 -2776 -2619 -1612 -1472 -1105 -927 -701 -422 -17 3 152 972" />
    </vehicle>
    <vehicle id="car800" type="car" depart="560.00" departLane="best" departSpeed="max">
        <route edges="-4781 -4533 -3986 -3934 -1230 -984 -28 -22 -5 17 422 703 735 805 1951 -2483 2731 2889" />
    </vehicle>
    <vehicle id="bus32" type="bus_bus" depart="560.00" departLane="best" departSpeed="max">
        <route edges="-1095 -927 -701 -422 426 807 -793 -436 290 307 552 2373 2510 4892 5352 5615" />
    </vehicle>
    <vehicle id="car801" type="car" depart="560.70" departLane="best" departSpeed="max">
        <route edges="5459 -4651 4647 -4203 -3657 -2776 -2619 1942 -934 -802 -752 -718 735" />
    </vehicle>
    <vehicle id="car802" type="car" depart="561.40" departLane="best" departSpeed="max">
        <route edges="-1222 -984 -28 -22 -5 7 411 1468 1502 3402 3404" />
    </vehicle>
    <vehicle id="car803" type="car" depart="562.10" departLane="best" departSpeed="max">
        <route edges="-2751 -1610 -1607 -1095 -927 -701 -422 426 807" />
    </vehicle>
    <vehicle id="car804" type="car" depart="562.80" departLane="best" departSpeed="max">
        <route edges="-3967 -3927 3919 -2496 -412 422 701 749 752 802 928" />
    </vehicle>
    <vehicle id="car805" type="car" depart="563.50" departLane="best" departSpeed="max">
        <route edges="-5723 -5001 -4646 -3655 -2776 -2619 1942 2882" />
    </vehicle>
    <vehicle id="car806" type="car" depart="564.20" departLane="best" departSpeed="max">
        <route edges="5479 -5721 -5001 -4646 -3655 -2776 -2751 -3129 3128 3392 5493" />
    </vehicle>
    <vehicle id="car807" type="car" depart="564.90" departLane="best" departSpeed="max">
        <route edges="-5488 -5016 -4206 -3675" />
    </vehicle>
    <vehicle id="car808" type="car" depart="565.60" departLane="best" departSpeed="max">
        <route edges="-5484 -5016 -4206 4204 -3960 -2889 -2731 2483 3248 3404 -1504 -1468 -436" />
    </vehicle>
    <vehicle id="car809" type="car" depart="566.30" departLane="best" departSpeed="max">
        <route edges="2889 3960 -4204 -3675 -2776 -2619 -1612 -1472 -1105 -927 -701 -422 -17 5 22 40 3899 -3890 -3512" />
    </vehicle>
    <vehicle id="car810" type="car" depart="567.00" departLane="best" departSpeed="max">
        <route edges="3883 3888 3919 -2496 -412 422 703 735 805 1485 2993" />
    </vehicle>
    <vehicle id="truck54" type="truck_truck" depart="567.00" departLane="best" departSpeed="max">
        <route edges="-2993 -1485 -928 934 -1942 -1612 1610 -3129 3128 3372 5852" />
    </vehicle>
    <vehicle id="moto54" type="moto_motorcycle" depart="567.00" departLane="best" departSpeed="max">
        <route edges="5 -280 782 1454 1725 3508 3888 3927 3967" />
    </vehicle>
    <vehicle id="car811" type="car" depart="567.70" departLane="best" departSpeed="max">
        <route edges="-3366 -3128 3129 -1610 1612 1942 -934 928 1485 -1502 1504 -2367 2373 2510 4892 -3532 -3008" />
    </vehicle>
    <vehicle id="car812" type="car" depart="568.40" departLane="best" departSpeed="max">
        <route edges="-4203 -3657 -2776 -2619 1942 2882 2889 3960 -4204" />
    </vehicle>
    <vehicle id="car813" type="car" depart="569.10" departLane="best" departSpeed="max">
        <route edges="-3910 -3657 -2776 -2619 -1612 -1472 -1105 -927 -701 -422 -17 5 22 40 1733 2264 -4781 -4533 -3986" />
    </vehicle>
    <vehicle id="car814" type="car" depart="569.80" departLane="best" departSpeed="max">
        <route edges="280 -5 17 422 703" />
    </vehicle>
    <vehicle id="car815" type="car" depart="570.50" departLane="best" departSpeed="max">
        <route edges="-3980 -3934 -1230 -984 -28 -22 -5 7 411 1468 1504 4644" />
    </vehicle>
    <vehicle id="car816" type="car" depart="571.20" departLane="best" departSpeed="max">
        <route edges="-1230 -984 -28 40 3899 -3890 -3512 3508 3888 3927 3967" />
    </vehicle>
    <vehicle id="car817" type="car" depart="571.90" departLane="best" departSpeed="max">
        <route edges="-28 -22 -5 17 422 701 927 1095 1607 1610 2751 2776 3655 4646 5001 5721 -5479" />
    </vehicle>
    <vehicle id="car818" type="car" depart="572.60" departLane="best" departSpeed="max">
        <route edges="4533 4781 -2264 -1733 -279 -154 299 -412 426" />
    </vehicle>
    <vehicle id="car819" type="car" depart="573.30" departLane="best" departSpeed="max">
        <route edges="-3982 -3934 -1230 -984 -28 40 -279" />
    </vehicle>
    <vehicle id="car820" type="car" depart="574.00" departLane="best" departSpeed="max">
        <route edges="-807 -719 735 805 -928 934 -1942 2619 2776 3657 3910 -3946" />
    </vehicle>
    <vehicle id="car821" type="car" depart="574.70" departLane="best" departSpeed="max">
        <route edges="-2993 -1502 -1468 793 -807 -426 412 2496 3514 -3398 -3137" />
    </vehicle>
    <vehicle id="car822" type="car" depart="575.40" departLane="best" departSpeed="max">
        <route edges="279 -40 -22 159 174 290 307 552 2373 2506 2745 3018 3546" />
    </vehicle>
    <vehicle id="car823" type="car" depart="576.10" departLane="best" departSpeed="max">
        <route edges="-5488 -5016 -4206 4204 -3960 -2889 -2731 2483 3248 3404 -2367 -552 -307 305" />
    </vehicle>
    <vehicle id="car824" type="car" depart="576.80" departLane="best" departSpeed="max">
        <route edges="1502 -1485 -928 934 -1942 2619 2776 3657 3910 -3946" />
    </vehicle>
    <vehicle id="car825" type="car" depart="577.50" departLane="best" departSpeed="max">
        <route edges="412 -299 -3 7 411 1468 1504 -3404 -3248 -2483" />
    </vehicle>
    <vehicle id="bus33" type="bus_bus" depart="577.50" departLane="best" departSpeed="max">
        <route edges="2745 3008 3532 -4892 -2510 -2373 2367 -3404 -3248 -2483 -968 928" />
    </vehicle>
    <vehicle id="truck55" type="truck_truck" depart="577.50" departLane="best" departSpeed="max">
        <route edges="-3888 -3508 3512 3890 -3899 1733 2264 -4781 4785 -5345 -3982" />
    </vehicle>
    <vehicle id="moto55" type="moto_motorcycle" depart="577.50" departLane="best" departSpeed="max">
        <route edges="-718 719 -426 412 2496 -3919 -3888 -3508 -1725" />
    </vehicle>
    <vehicle id="car826" type="car" depart="578.20" departLane="best" departSpeed="max">
        <route edges="-5352 -4892 -2510 -2373 -552 -307 -290 436 -411 -7 17 426" />
    </vehicle>
    <vehicle id="car827" type="car" depart="578.90" departLane="best" departSpeed="max">
        <route edges="-174 -159 -5 17 422 701 927 1111 3137" />
    </vehicle>
    <vehicle id="car828" type="car" depart="579.60" departLane="best" departSpeed="max">
        <route edges="-558 -307 -290 -174 -159 -280 782 1454 1725 3512" />
    </vehicle>
    <vehicle id="car829" type="car" depart="580.30" departLane="best" departSpeed="max">
        <route edges="-30 -22 -5 17 426 -719" />
    </vehicle>
    <vehicle id="car830" type="car" depart="581.00" departLane="best" departSpeed="max">
        <route edges="-5608 -3982 -3934 -1230 -984 -28 40 -279" />
    </vehicle>
    <vehicle id="car831" type="car" depart="581.70" departLane="best" departSpeed="max">
        <route edges="-3514 -2496 -412 426 807 -793 -436 290 307 552 2373 2506 2745 3018 3540" />
    </vehicle>
    <vehicle id="car832" type="car" depart="582.40" departLane="best" departSpeed="max">
        <route edges="-2506 -2373 2367 -3404 -3402 2993" />
    </vehicle>
    <vehicle id="car833" type="car" depart="583.10" departLane="best" departSpeed="max">
        <route edges="3512 3890 -3899 -279 -154 299 2496" />
    </vehicle>
    <vehicle id="car834" type="car" depart="583.80" departLane="best" departSpeed="max">
        <route edges="-5608 5345 -4785 4781 2500" />
    </vehicle>
    <vehicle id="car835" type="car" depart="584.50" departLane="best" departSpeed="max">
        <route edges="-1733 -279 280 159 174 290 307 552 2373 2510" />
    </vehicle>
    <vehicle id="car836" type="car" depart="585.20" departLane="best" departSpeed="max">
        <route edges="3512 3890 -3899 -40 -22 -5 7 411 1468 1504 4644" />
    </vehicle>
    <vehicle id="car837" type="car" depart="585.90" departLane="best" departSpeed="max">
        <route edges="-4781 -4533 -3986 -3934 -1230 -984 -28 -22 159 174 290 307 552 2373 2510 4892 5352" />
    </vehicle>
    <vehicle id="car838" type="car" depart="586.60" departLane="best" departSpeed="max">
        <route edges="2779 3129 -1610 1612 1942 -934 928 1485 -1502 1504 -2367 2373 2506 2745 3008 3532" />
    </vehicle>
    <vehicle id="car839" type="car" depart="587.30" departLane="best" departSpeed="max">
        <route edges="5459 -4651 4647 -4203 -3657 -2776 -2619 -1612 -1472 -1105 -927 -701 -422 -17 5 -280 279 -40 -22" />
    </vehicle>
    <vehicle id="car840" type="car" depart="588.00" departLane="best" departSpeed="max">
        <route edges="5352 5611 -3538 -3008 -2745 -2506 -2373 2367 -3404 -3402 -1502" />
    </vehicle>
    <vehicle id="truck56" type="truck_truck" depart="588.00" departLane="best" departSpeed="max">
        <route edges="-752 -718 719 807 -793 -436 290 305" />
    </vehicle>
    <vehicle id="moto56" type="moto_motorcycle" depart="588.00" departLane="best" departSpeed="max">
        <route edges="4781 -2264 -1733 -279 -154 299 2496 -3919 4523 -4769 -3971" />
    </vehicle>
    <vehicle id="car841" type="car" depart="588.70" departLane="best" departSpeed="max">
        <route edges="-5005 -4646 -3655 -2776 -2619 -1612 -1472 -1105 -927 -701 -422 -17 5 -280 279 1733 2264 -4781 4785" />
    </vehicle>
    <vehicle id="car842" type="car" depart="589.40" departLane="best" departSpeed="max">
        <route edges="3 299 -412 422 701 749 752 802" />
    </vehicle>
    <vehicle id="car843" type="car" depart="590.10" departLane="best" departSpeed="max">
        <route edges="144 -159 -5 17 422 701 927 1095 1607 1612" />
    </vehicle>
    <vehicle id="car844" type="car" depart="590.80" departLane="best" departSpeed="max">
        <route edges="968 2483 3248 3404 -1504 -1468 -411 144" />
    </vehicle>
    <vehicle id="car845" type="car" depart="591.50" departLane="best" departSpeed="max">
        <route edges="411 1468 1502 -1485 -928 934 -1942 2619 2776 3655 4646 5001 5721" />
    </vehicle>
    <vehicle id="car846" type="car" depart="592.20" departLane="best" departSpeed="max">
        <route edges="-4659 -3953 -3946 -3655 -2776 -2619 -1612 -1472 -1105 -927 -701 -422 -17 5 22 28 984 1230 3934 3986" />
    </vehicle>
    <vehicle id="car847" type="car" depart="592.90" departLane="best" departSpeed="max">
        <route edges="1488 -1454 -782 280 159 174 290 307" />
    </vehicle>
    <vehicle id="car848" type="car" depart="593.60" departLane="best" departSpeed="max">
        <route edges="1468 1502 -1485 -928 -802" />
    </vehicle>
    <vehicle id="car849" type="car" depart="594.30" departLane="best" departSpeed="max">
        <route edges="-3137 -1111 -927 -701 -422 426 807 -793 -436 290 305" />
    </vehicle>
    <vehicle id="car850" type="car" depart="595.00" departLane="best" departSpeed="max">
        <route edges="-5615 -5352 -4892 -2510 -2373 2367 -3404 -3248 -2483 2731 2889 3960 -4204 -3675 3657 3910 3953 4647" />
    </vehicle>
    <vehicle id="bus34" type="bus_bus" depart="595.00" departLane="best" departSpeed="max">
        <route edges="4769 -4523 3919 -2496 -412 -17 5 22 28 984 1230 3934 3982 5608" />
    </vehicle>
    <vehicle id="car851" type="car" depart="595.70" departLane="best" departSpeed="max">
        <route edges="-3540 -3018 -2745 -2506 -2373 2367 -1504 1502 -1485 -928 934 -1942 -1612 -1472 -1105" />
    </vehicle>
    <vehicle id="car852" type="car" depart="596.40" departLane="best" departSpeed="max">
        <route edges="-1468 -411 -7 3 152 1449 3883 -3508 3512 3892 4775 -5228" />
    </vehicle>
    <vehicle id="car853" type="car" depart="597.10" departLane="best" departSpeed="max">
        <route edges="159 -144 -7 17 422 701 927 1111 2725 2779 3128" />
    </vehicle>
    <vehicle id="car854" type="car" depart="597.80" departLane="best" departSpeed="max">
        <route edges="-5615 -5352 -4892 -2510 -2373 2367 -3404 -3248 -2483 2731 2889 3960 -4204 4206 5016 5484" />
    </vehicle>
    <vehicle id="car855" type="car" depart="598.50" departLane="best" departSpeed="max">
        <route edges="-3883 -1449 -152 -3 7 411 1468 1502 -1485 -928 -802" />
    </vehicle>
    <vehicle id="truck57" type="truck_truck" depart="598.50" departLane="best" departSpeed="max">
        <route edges="-558 -307 -290 436 1468 1502 -1485 -928 934 -1942 2619 2776 3655 4646 5001 5723" />
    </vehicle>
    <vehicle id="moto57" type="moto_motorcycle" depart="598.50" departLane="best" departSpeed="max">
        <route edges="-3546 -3018 -2745 -2506 -2373 2367 -1504 1502 -1485 -928 934 -1942 2619 -2751 -1610" />
    </vehicle>
    <vehicle id="car856" type="car" depart="599.20" departLane="best" departSpeed="max">
        <route edges="-3960 -2889 -2882 -1942 -1612 1610 -3129 3128 3372 5852" />
    </vehicle>
    <vehicle id="car857" type="car" depart="599.90" departLane="best" departSpeed="max">
        <route edges="2510 4892 -3532 -3008 -2745 -2506 -2373 2367 -1504 1502 -1485 -928 934 -1942 -1612 1610 -3129 -2779" />
    </vehicle>
    <vehicle id="car858" type="car" depart="600.60" departLane="best" departSpeed="max">
        <route edges="3514 -3398 -3137 -1111 1095 1607 1612" />
    </vehicle>
    <vehicle id="car859" type="car" depart="601.30" departLane="best" departSpeed="max">
        <route edges="3 154 279 -40 28 984 1230 3934 3982 5608" />
    </vehicle>
    <vehicle id="car860" type="car" depart="602.00" departLane="best" departSpeed="max">
        <route edges="-2731 2483 3248 -3402 -1502" />
    </vehicle>
    <vehicle id="car861" type="car" depart="602.70" departLane="best" departSpeed="max">
        <route edges="-1610 1612 2619 2776 3655 3946 3953 4659" />
    </vehicle>
    <vehicle id="car862" type="car" depart="603.40" departLane="best" departSpeed="max">
        <route edges="-4892 -2510 -2373 -552 -307 -290 -174 -159 -280 279 1733 2264 -4781 -4533 -3986" />
    </vehicle>
    <vehicle id="car863" type="car" depart="604.10" departLane="best" departSpeed="max">
        <route edges="-3540 -3018 -2745 -2506 -2373 2367 -1504 -1468 -436 290 307 552" />
    </vehicle>
    <vehicle id="car864" type="car" depart="604.80" departLane="best" departSpeed="max">
        <route edges="-1725 -1454 -782 280 159 174 436 1468 1502 2993" />
    </vehicle>
    <vehicle id="car865" type="car" depart="605.50" departLane="best" departSpeed="max">
        <route edges="-3967 -3927 3919 -2496 -412 426 807 -793 -436 290 307 552 2373 2510 4892 5352" />
    </vehicle>
    <vehicle id="car866" type="car" depart="606.20" departLane="best" departSpeed="max">
        <route edges="2731 -2882 -934 928 1485 -1502 -1468 -411 -7" />
    </vehicle>
    <vehicle id="car867" type="car" depart="606.90" departLane="best" departSpeed="max">
        <route edges="-752 -749 -701 -422 -17 5 22 28 984 1230 3934 3980" />
    </vehicle>
    <vehicle id="car868" type="car" depart="607.60" departLane="best" departSpeed="max">
        <route edges="-412 426 807 -793 -436 290 307 552 2373 2506 2745 3008 3538 -5611 -5352" />
    </vehicle>
    <vehicle id="car869" type="car" depart="608.30" departLane="best" departSpeed="max">
        <route edges="-2993 -1502 -1468 793 -807 -426 412 2496 -3919 3927 3969" />
    </vehicle>
    <vehicle id="car870" type="car" depart="609.00" departLane="best" departSpeed="max">
        <route edges="-3540 -3018 -2745 -2506 -2373 -552 -307 -290 -174 -159 -280 279 1733 2264 -4781 4785 -5345" />
    </vehicle>
    <vehicle id="truck58" type="truck_truck" depart="609.00" departLane="best" departSpeed="max">
        <route edges="-2373 2367 -3404 -3248 -2483 2731 2889 3960 -4204 -3675 3655 4646 5001 5723" />
    </vehicle>
    <vehicle id="moto58" type="moto_motorcycle" depart="609.00" departLane="best" departSpeed="max">
        <route edges="1468 1502 -1485 -805 -735 -703 -422 -17 5 22 28 984 1230 3934 3982 5345" />
    </vehicle>
    <vehicle id="car871" type="car" depart="609.70" departLane="best" departSpeed="max">
        <route edges="552 2367 -1504 -1468 -411 -7 5 22 28 984 1230 3934 3980" />
    </vehicle>
    <vehicle id="car872" type="car" depart="610.40" departLane="best" departSpeed="max">
        <route edges="3248 3404 -1504 -1468 -411 -7" />
    </vehicle>
    <vehicle id="car873" type="car" depart="611.10" departLane="best" departSpeed="max">
        <route edges="-5224 -3969 -3927 3919 -2496 -412 422 701 927 1095 1607 1610 -3129" />
    </vehicle>
    <vehicle id="car874" type="car" depart="611.80" departLane="best" departSpeed="max">
        <route edges="-4659 -3953 -3946 -3655 -2776 -2751 -3129 3128 3366 3398 -3514 -3919 4523 4772" />
    </vehicle>
    <vehicle id="car875" type="car" depart="612.50" departLane="best" departSpeed="max">
        <route edges="-5488 -5016 -4206 -3675 -2776 -2751 -3129 3128 3392 5493" />
    </vehicle>
    <vehicle id="bus35" type="bus_bus" depart="612.50" departLane="best" departSpeed="max">
        <route edges="-436 -174 -144 411 1468 1504 4644" />
    </vehicle>
    <vehicle id="car876" type="car" depart="613.20" departLane="best" departSpeed="max">
        <route edges="-3980 -3934 -1230 -984 -28 40 -279 -154 299 2496 -3919 4523" />
    </vehicle>
    <vehicle id="car877" type="car" depart="613.90" departLane="best" departSpeed="max">
        <route edges="3508 3888 3919 3514 -3398 -3366 -3128 3129 2751 2776 3655 4646 5001 5723" />
    </vehicle>
    <vehicle id="car878" type="car" depart="614.60" departLane="best" departSpeed="max">
        <route edges="-5847 -4203 -3657 -2776 -2619 -1612 -1472 -1105 -927 749 752" />
    </vehicle>
    <vehicle id="car879" type="car" depart="615.30" departLane="best" departSpeed="max">
        <route edges="-5847 -4203 -3657 -2776 -2619 -1612 -1472 -1105 -927 -701 -422 412 -299 -3" />
    </vehicle>
    <vehicle id="car880" type="car" depart="616.00" departLane="best" departSpeed="max">
        <route edges="-3657 -2776 -2619 -1612 -1472 -1105 -927 -701 -422 -17 5 22 40 3899 5228 -4775 -3892" />
    </vehicle>
    <vehicle id="car881" type="car" depart="616.70" departLane="best" departSpeed="max">
        <route edges="1449 3883 3888 3919 3514 -3398 -3366 -3128 3129 2751 2776 3657 4203 5847" />
    </vehicle>
    <vehicle id="car882" type="car" depart="617.40" departLane="best" departSpeed="max">
        <route edges="3934 3986 4533 4781 -2264 -1733 -279 280 159 174 290 307 552 2373 2506 2745 3008 3532 -4892 -2510" />
    </vehicle>
    <vehicle id="car883" type="car" depart="618.10" departLane="best" departSpeed="max">
        <route edges="2510 4892 -3532 -3008 -2745 -2506 -2373 2367 -3404 -3248 -2483 2731 2889 3960 -4204 -3675 3655 3946 -3910 -3657" />
    </vehicle>
    <vehicle id="car884" type="car" depart="618.80" departLane="best" departSpeed="max">
        <route edges="-3372 3366 3398 -3514 -3919 4523 4772" />
    </vehicle>
    <vehicle id="car885" type="car" depart="619.50" departLane="best" departSpeed="max">
        <route edges="2510 4892 -3532 -3008 -2745 -2506 -2373 2367 -1504 1502 -1485 -928 934 -1942 -1612 1610 -3129 3128 3392" />
    </vehicle>
    <vehicle id="truck59" type="truck_truck" depart="619.50" departLane="best" departSpeed="max">
        <route edges="5479 -5721 -5001 -4646 -3655 -2776 -2619 -1612 -1472 -1105 -927 -701 -422 -17 5 22 40" />
    </vehicle>
    <vehicle id="moto59" type="moto_motorcycle" depart="619.50" departLane="best" departSpeed="max">
        <route edges="552 2367 -1504 -1468 -411 -7 5 22 40 3899 5228 5239" />
    </vehicle>
    <vehicle id="car886" type="car" depart="620.20" departLane="best" departSpeed="max">
        <route edges="-5493 -3392 3366 3398 -3514 -2496 -412 426 807 -793 -436 290 307 558" />
    </vehicle>
    <vehicle id="car887" type="car" depart="620.90" departLane="best" departSpeed="max">
        <route edges="-144 -7 3 299 2496 3514 -3398 -3366 3372 5852" />
    </vehicle>
    <vehicle id="car888" type="car" depart="621.60" departLane="best" departSpeed="max">
        <route edges="735 805 1485 -1502 -1468 -411 -7 5 22 40 -279" />
    </vehicle>
    <vehicle id="car889" type="car" depart="622.30" departLane="best" departSpeed="max">
        <route edges="984 1222 -30 -22 -5 17 422 701 927 1095 1607 1610 2751 2776" />
    </vehicle>
    <vehicle id="car890" type="car" depart="623.00" departLane="best" departSpeed="max">
        <route edges="-3657 3675 4204 -3960 -2889 -2731 2483 3248 3404 -2367 2373 2506 2745 3018 3546" />
    </vehicle>
    <vehicle id="car891" type="car" depart="623.70" departLane="best" departSpeed="max">
        <route edges="-3514 -2496 -412 422 701 927 1095 1607 1610 2751 2776 3655 4646 5001 5723" />
    </vehicle>
    <vehicle id="car892" type="car" depart="624.40" departLane="best" departSpeed="max">
        <route edges="-4772 -4523 3919 -2496 -412 426 807 -793 -436 290 305" />
    </vehicle>
    <vehicle id="car893" type="car" depart="625.10" departLane="best" departSpeed="max">
        <route edges="-4647 -3953 -3946 -3655 -2776 -2751 -3129 3128 3366 3398 -3514 -3919 3927 3971 4769 -4523" />
    </vehicle>
    <vehicle id="car894" type="car" depart="625.80" departLane="best" departSpeed="max">
        <route edges="-5608 -3982 -3934 -1230 -984 -28 -22 -5 17 422 701 749 752 802 968 2731 2889" />
    </vehicle>
    <vehicle id="car895" type="car" depart="626.50" departLane="best" departSpeed="max">
        <route edges="-2725 -1111 -927 -701 703 735 805" />
    </vehicle>
    <vehicle id="car896" type="car" depart="627.20" departLane="best" departSpeed="max">
        <route edges="4892 -3532 -3008 -2745 -2506 -2373 -552 -307 -290 436 793 -807 -426 422 701 927 1095" />
    </vehicle>
    <vehicle id="car897" type="car" depart="627.90" departLane="best" departSpeed="max">
        <route edges="-3540 -3018 -2745 -2506 -2373 -552 -307" />
    </vehicle>
    <vehicle id="car898" type="car" depart="628.60" departLane="best" departSpeed="max">
        <route edges="-3910 -3657 -2776 -2751 -3129 3128 3372 5852" />
    </vehicle>
    <vehicle id="car899" type="car" depart="629.30" departLane="best" departSpeed="max">
        <route edges="-7 17 422 701 927 1095 1607 1610" />
    </vehicle>
    <vehicle id="car900" type="car" depart="630.00" departLane="best" departSpeed="max">
        <route edges="-3008 -2745 -2506 -2373 2367 -3404 -3248 -1951 -805 -735" />
    </vehicle>
    <vehicle id="bus36" type="bus_bus" depart="630.00" departLane="best" departSpeed="max">
        <route edges="-558 -307 -290 436 793 -807 -426 412 2496 3514 -3398 -3366 3372 5852" />
    </vehicle>
    <vehicle id="truck60" type="truck_truck" depart="630.00" departLane="best" departSpeed="max">
        <route edges="3404 -1504 -1468 -411 -7 5 22 28 984 1230" />
    </vehicle>
    <vehicle id="moto60" type="moto_motorcycle" depart="630.00" departLane="best" departSpeed="max">
        <route edges="3910 -3946 -3655 -2776 -2619 -1612 -1472 -1105 -927 -701 -422 -17 5 22 28 984 1230" />
    </vehicle>
    <vehicle id="car901" type="car" depart="630.70" departLane="best" departSpeed="max">
        <route edges="-4772 -4523 3919 3514 -3398 -3366 -3128 3129 2751 2776 3675 4206 5016 5484" />
    </vehicle>
    <vehicle id="car902" type="car" depart="631.40" departLane="best" departSpeed="max">
        <route edges="-558 -307 -290 436 793 -807 -426 412 2496 -3919 3927 3967" />
    </vehicle>
    <vehicle id="car903" type="car" depart="632.10" departLane="best" departSpeed="max">
        <route edges="3657 3910 -3946 -3655 -2776 -2619 -1612 -1472 -1105 -927 749 752" />
    </vehicle>
    <vehicle id="car904" type="car" depart="632.80" departLane="best" departSpeed="max">
        <route edges="-305 -290 436 793 -807 -426 412 2496 -3919 3927 3969 5224" />
    </vehicle>
    <vehicle id="car905" type="car" depart="633.50" departLane="best" departSpeed="max">
        <route edges="-305 307 552 2367 4644" />
    </vehicle>
    <vehicle id="car906" type="car" depart="634.20" departLane="best" departSpeed="max">
        <route edges="-5493 -3392 -3128 3129 2751 2776 3655 4646 5001 5723" />
    </vehicle>
    <vehicle id="car907" type="car" depart="634.90" departLane="best" departSpeed="max">
        <route edges="-5723 -5001 -4646 3946 3953" />
    </vehicle>
    <vehicle id="car908" type="car" depart="635.60" departLane="best" departSpeed="max">
        <route edges="-1733 -279 -154 -3 17 422 703 735 805 1485 -1502" />
    </vehicle>
    <vehicle id="car909" type="car" depart="636.30" departLane="best" departSpeed="max">
        <route edges="3934 3986 4533 4781 -2264 -1733 -279 -154 299 2496 3514 -3398 -3366 3372 5852" />
    </vehicle>
    <vehicle id="car910" type="car" depart="637.00" departLane="best" departSpeed="max">
        <route edges="152 1449 3883 -3508 3512 3892 4775" />
    </vehicle>
    <vehicle id="car911" type="car" depart="637.70" departLane="best" departSpeed="max">
        <route edges="-3546 -3018 -2745 -2506 -2373 -552 -307 -290 436 793 -807 -426 412 2496 -3919 4523" />
    </vehicle>
    <vehicle id="car912" type="car" depart="638.40" departLane="best" departSpeed="max">
        <route edges="-1222 -984 -28 -22 -5 7 411 1468 1502 2993" />
    </vehicle>
    <vehicle id="car913" type="car" depart="639.10" departLane="best" departSpeed="max">
        <route edges="-4659 -3953 -3946 -3655 -2776 -2619 -1612 -1472 -1105 -927 -701 -422 -17 3 152 1449 3883 3888" />
    </vehicle>
    <vehicle id="car914" type="car" depart="639.80" departLane="best" departSpeed="max">
        <route edges="1504 -3404 -3402 -1502 -1468 -411 -7 3 152 1449 3883" />
    </vehicle>
    <vehicle id="car915" type="car" depart="640.50" departLane="best" departSpeed="max">
        <route edges="-5493 -3392 -3128 -2779 -2725 -1111 -927 -701 -422 -17 5 22 28" />
    </vehicle>
    <vehicle id="truck61" type="truck_truck" depart="640.50" departLane="best" departSpeed="max">
        <route edges="735 805 -928 934 -1942 2619 2776 3655 3946 3953 4659" />
    </vehicle>
    <vehicle id="moto61" type="moto_motorcycle" depart="640.50" departLane="best" departSpeed="max">
        <route edges="-17 5 22 40 1733 2264 -4781 4785" />
    </vehicle>
    <vehicle id="car916" type="car" depart="641.20" departLane="best" departSpeed="max">
        <route edges="-1111 -927 749 752 802 968 2483 3248" />
    </vehicle>
    <vehicle id="car917" type="car" depart="641.90" departLane="best" departSpeed="max">
        <route edges="-3953 -3946 -3655 -2776 -2619 1942 -934 928 -805 -796 802" />
    </vehicle>
    <vehicle id="car918" type="car" depart="642.60" departLane="best" departSpeed="max">
        <route edges="-1449 -152 -3 5 22 28 984 1230 3934 3982 5345" />
    </vehicle>
    <vehicle id="car919" type="car" depart="643.30" departLane="best" departSpeed="max">
        <route edges="159 -144 -7 3 154 279 3899 5228 5239" />
    </vehicle>
    <vehicle id="car920" type="car" depart="644.00" departLane="best" departSpeed="max">
        <route edges="4781 -2264 -1733 -279 -154 -3 17 422 701 927 1095 1607 1612 2619 -2751" />
    </vehicle>
    <vehicle id="car921" type="car" depart="644.70" departLane="best" departSpeed="max">
        <route edges="-2619 -1612 -1607 -1095 1111 3137 -3366 -3128" />
    </vehicle>
    <vehicle id="car922" type="car" depart="645.40" departLane="best" departSpeed="max">
        <route edges="-3398 -3137 -1111 -927 -701 -422 426 807 -793 -436 290 305" />
    </vehicle>
    <vehicle id="car923" type="car" depart="646.10" departLane="best" departSpeed="max">
        <route edges="3538 -5611 -5352 -4892 -2510 -2373 2367 -3404 -3248 -2483 2731 2889 3960 -4204 -3675 3657 4203 -4647" />
    </vehicle>
    <vehicle id="car924" type="car" depart="646.80" departLane="best" departSpeed="max">
        <route edges="-4781 -4533 -3986 -3934 -1230 -984 -28 -22 -5 17 422 701 927 1105" />
    </vehicle>
    <vehicle id="car925" type="car" depart="647.50" departLane="best" departSpeed="max">
        <route edges="-5001 -4646 -3655 -2776 -2619 1942 -934 928 1485 3402" />
    </vehicle>
    <vehicle id="bus37" type="bus_bus" depart="647.50" departLane="best" departSpeed="max">
        <route edges="2261 -1733 -279 -154 -3 17 422 701 927 1095 1607 1610 2751 2776 3675 4206 5016 5488" />
    </vehicle>
    <vehicle id="car926" type="car" depart="648.20" departLane="best" departSpeed="max">
        <route edges="17 422 701 927 1095 1607 1610 2751 2776 3675 4206 5016 5488" />
    </vehicle>
    <vehicle id="car927" type="car" depart="648.90" departLane="best" departSpeed="max">
        <route edges="1468 1502 -1485 -928 934 -1942 -1612 1610 -3129 3128 3392 5493" />
    </vehicle>
    <vehicle id="car928" type="car" depart="649.60" departLane="best" departSpeed="max">
        <route edges="290 307 552 2373 2506 2745 3008 3532 -4892 -2510" />
    </vehicle>
    <vehicle id="car929" type="car" depart="650.30" departLane="best" departSpeed="max">
        <route edges="-4769 -3971 -3927 3919 3514 -3398 -3137 2725 2779 3128 3366" />
    </vehicle>
    <vehicle id="car930" type="car" depart="651.00" departLane="best" departSpeed="max">
        <route edges="-1725 -1454 -782 280 22 30 -1222" />
    </vehicle>
    <vehicle id="truck62" type="truck_truck" depart="651.00" departLane="best" departSpeed="max">
        <route edges="1725 3508 -3883 -1449 -152 -3 7 411 1468 1504 -2367 2373" />
    </vehicle>
    <vehicle id="moto62" type="moto_motorcycle" depart="651.00" departLane="best" departSpeed="max">
        <route edges="972 -782 280 159 174 290 307 552 2373 2510" />
    </vehicle>
    <vehicle id="car931" type="car" depart="651.70" departLane="best" departSpeed="max">
        <route edges="-5239 -4775 -3892 -3512 3508 3888 3927 3969 5224" />
    </vehicle>
    <vehicle id="car932" type="car" depart="652.40" departLane="best" departSpeed="max">
        <route edges="-5852 -3372 3392 5493" />
    </vehicle>
    <vehicle id="car933" type="car" depart="653.10" departLane="best" departSpeed="max">
        <route edges="-2619 1942 -934 928 1485 -1502 -1468 -436 290 305" />
    </vehicle>
    <vehicle id="car934" type="car" depart="653.80" departLane="best" departSpeed="max">
        <route edges="-159 -280 -154 299 2496 -3919" />
    </vehicle>
    <vehicle id="car935" type="car" depart="654.50" departLane="best" departSpeed="max">
        <route edges="40 1733 2264 -4781 4785 -5345 5608" />
    </vehicle>
    <vehicle id="car936" type="car" depart="655.20" departLane="best" departSpeed="max">
        <route edges="-5488 -5016 -4206 -3675 -2776 -2619 -1612 -1607" />
    </vehicle>
    <vehicle id="car937" type="car" depart="655.90" departLane="best" departSpeed="max">
        <route edges="-2264 -1733 -279 -154 -3 17 422 701 927 1095 1607 1610 2751 2776 3657 4203 5847" />
    </vehicle>
    <vehicle id="car938" type="car" depart="656.60" departLane="best" departSpeed="max">
        <route edges="4647 -4203 -3657 -2776 -2619 1942 -934 928 1485 3402" />
    </vehicle>
    <vehicle id="car939" type="car" depart="657.30" departLane="best" departSpeed="max">
        <route edges="-1502 1504 -3404 -3248 -2483 2731 2889 3960 -4204 -3675 3657 4203 5847" />
    </vehicle>
    <vehicle id="car940" type="car" depart="658.00" departLane="best" departSpeed="max">
        <route edges="-40 -22 -5 17 422 703 735" />
    </vehicle>
    <vehicle id="car941" type="car" depart="658.70" departLane="best" departSpeed="max">
        <route edges="-718 719 -426 412 2496 -3919 4523 4772" />
    </vehicle>
    <vehicle id="car942" type="car" depart="659.40" departLane="best" departSpeed="max">
        <route edges="2483 3248 3404 -1504 -1468 -411 -7 3 152 1449 1488" />
    </vehicle>
    <vehicle id="car943" type="car" depart="660.10" departLane="best" departSpeed="max">
        <route edges="-4772 -4523 3919 -2496 -412 426 807 -793 -436 290 307 552 2373 2510 4892 5352 5615" />
    </vehicle>
    <vehicle id="car944" type="car" depart="660.80" departLane="best" departSpeed="max">
        <route edges="-422 412 2496 -3919 4523 4772" />
    </vehicle>
    <vehicle id="car945" type="car" depart="661.50" departLane="best" departSpeed="max">
        <route edges="2510 4892 -3532 -3008 -2745 -2506 -2373 -552 -307 -290 436 -411 -7 3 299" />
    </vehicle>
    <vehicle id="truck63" type="truck_truck" depart="661.50" departLane="best" departSpeed="max">
        <route edges="-3540 -3018 -2745 -2506 -2373 2367 -3404 -3248 -2483 2731 2889 3960 -4204 -3675 3657 4203" />
    </vehicle>
    <vehicle id="moto63" type="moto_motorcycle" depart="661.50" departLane="best" departSpeed="max">
        <route edges="4647 -4203 -3657 3675 4204 -3960 -2889 -2731 2483 3248 3404" />
    </vehicle>
    <vehicle id="car946" type="car" depart="662.20" departLane="best" departSpeed="max">
        <route edges="796 -735 -703 -422 -17" />
    </vehicle>
    <vehicle id="car947" type="car" depart="662.90" departLane="best" departSpeed="max">
        <route edges="-5239 -5228 -3899 -40 -22 -5 17 422 701 927 1095 1607 1610 2751 2776 3675 4206 5016 5488" />
    </vehicle>
    <vehicle id="car948" type="car" depart="663.60" departLane="best" departSpeed="max">
        <route edges="703 735 805 1485" />
    </vehicle>
    <vehicle id="car949" type="car" depart="664.30" departLane="best" departSpeed="max">
        <route edges="-3953 -3946 -3655 -2776 -2619 1942 -934 968" />
    </vehicle>
    <vehicle id="car950" type="car" depart="665.00" departLane="best" departSpeed="max">
        <route edges="-5493 -3392 -3128 -2779 -2725 -1111 -927" />
    </vehicle>
    <vehicle id="bus38" type="bus_bus" depart="665.00" departLane="best" departSpeed="max">
        <route edges="2483 3248 3404 -2367 2373 2506 2745 3008 3532 -4892 -2510" />
    </vehicle>
    <vehicle id="car951" type="car" depart="665.70" departLane="best" departSpeed="max">
        <route edges="1610 -3129 3128 3366 3398 -3514 -3919 3927 3969" />
    </vehicle>
    <vehicle id="car952" type="car" depart="666.40" departLane="best" departSpeed="max">
        <route edges="3398 -3514 -2496 -412 426 807 -793 1468 1504 4644" />
    </vehicle>
    <vehicle id="car953" type="car" depart="667.10" departLane="best" departSpeed="max">
        <route edges="-2483 -968 -802 -752 -749 -701 -422 412 2496 3514 -3398 -3137" />
    </vehicle>
    <vehicle id="car954" type="car" depart="667.80" departLane="best" departSpeed="max">
        <route edges="2373 2510 4892 -3532 -3008 -2745 -2506 -2373 -552 -307 -290 436 793 -807 -426 412 2496 -3919 3927" />
    </vehicle>
    <vehicle id="car955" type="car" depart="668.50" departLane="best" departSpeed="max">
        <route edges="2776 3655 4646 5005 5479 -5721" />
    </vehicle>
    <vehicle id="car956" type="car" depart="669.20" departLane="best" departSpeed="max">
        <route edges="-2751 -1610 -1472 -1105" />
    </vehicle>
    <vehicle id="car957" type="car" depart="669.90" departLane="best" departSpeed="max">
        <route edges="-3980 -3934 -1230 -984 -28 -22 -5 17 422 701 927 1095 1607 1612 1942 -934" />
    </vehicle>
    <vehicle id="car958" type="car" depart="670.60" departLane="best" departSpeed="max">
        <route edges="-3946 -3655 -2776 -2619 -1612 -1472 -1105 -927 -701 -422 412 -299" />
    </vehicle>
    <vehicle id="car959" type="car" depart="671.30" departLane="best" departSpeed="max">
        <route edges="-3372 3366 3398 -3514 -2496 -412 426 807 -793 -436 290 307 552 2373" />
    </vehicle>
    <vehicle id="car960" type="car" depart="672.00" departLane="best" departSpeed="max">
        <route edges="-5847 -4203 -3657 -2776 -2619 -1612 -1472 -1105 -927 -701 -422 -17 3 152" />
    </vehicle>
    <vehicle id="truck64" type="truck_truck" depart="672.00" departLane="best" departSpeed="max">
        <route edges="-3982 -3934 -1230 -984 -28 -22 159 174 290 305" />
    </vehicle>
    <vehicle id="moto64" type="moto_motorcycle" depart="672.00" departLane="best" departSpeed="max">
        <route edges="-4772 -4523 3919 3514 -3398 -3366 -3128 3129 2751 2776 3675 4206 5016 5484" />
    </vehicle>
    <vehicle id="car961" type="car" depart="672.70" departLane="best" departSpeed="max">
        <route edges="-1485 -928 934 -1942 -1612 -1472 -1105 -927" />
    </vehicle>
    <vehicle id="car962" type="car" depart="673.40" departLane="best" departSpeed="max">
        <route edges="-2510 2506 2745 3018 3546" />
    </vehicle>
    <vehicle id="car963" type="car" depart="674.10" departLane="best" departSpeed="max">
        <route edges="-4203 -3657 -2776 -2619 -1612 -1472 -1105 -927 -701 -422 -17 3 152 1449" />
    </vehicle>
    <vehicle id="car964" type="car" depart="674.80" departLane="best" departSpeed="max">
        <route edges="-3969 -3927 -3888 -3883 -1449 972 1454" />
    </vehicle>
    <vehicle id="car965" type="car" depart="675.50" departLane="best" departSpeed="max">
        <route edges="-2496 -412 426 807 -793 -436 290 307 552 2373 2510 4892 5352 5615" />
    </vehicle>
    <vehicle id="car966" type="car" depart="676.20" departLane="best" departSpeed="max">
        <route edges="4769 -4523 3919 -2496 -412 422 701 749 752 802" />
    </vehicle>
    <vehicle id="car967" type="car" depart="676.90" departLane="best" departSpeed="max">
        <route edges="-5852 -3372 -3128 3129 -1610 1612 1942 -934 928 1951 3248 -3402" />
    </vehicle>
    <vehicle id="car968" type="car" depart="677.60" departLane="best" departSpeed="max">
        <route edges="-4772 -4523 3919 -2496 -412 426 807 -793 -436 290 307 552 2373 2510 4892 -3532 -3008" />
    </vehicle>
    <vehicle id="car969" type="car" depart="678.30" departLane="best" departSpeed="max">
        <route edges="-3980 -3934 -1230 -984 -28 -22 -5 17 422 701 749 752 802 934 2882" />
    </vehicle>
    <vehicle id="car970" type="car" depart="679.00" departLane="best" departSpeed="max">
        <route edges="-5224 -3969 -3927 3919 3514 -3398 -3137 2725 2779" />
    </vehicle>
    <vehicle id="car971" type="car" depart="679.70" departLane="best" departSpeed="max">
        <route edges="-2367 -552 -307 -290 436 793 -807 -719 -703 -422" />
    </vehicle>
    <vehicle id="car972" type="car" depart="680.40" departLane="best" departSpeed="max">
        <route edges="-3883 1488 1725 3512 3892" />
    </vehicle>
    <vehicle id="car973" type="car" depart="681.10" departLane="best" departSpeed="max">
        <route edges="-735 -703 -422 412 2496 -3919 -3888 -3883" />
    </vehicle>
    <vehicle id="car974" type="car" depart="681.80" departLane="best" departSpeed="max">
        <route edges="-2751 -1610 1612 2619 2776 3657 4203 -4647 4651 -5459" />
    </vehicle>
    <vehicle id="car975" type="car" depart="682.50" departLane="best" departSpeed="max">
        <route edges="-928 -802 -752 -749 -701 -422 -17 5 22 40 3899 5228 5239" />
    </vehicle>
    <vehicle id="bus39" type="bus_bus" depart="682.50" departLane="best" departSpeed="max">
        <route edges="-3514 -2496 -412 422 701 927 1111 3137 -3366 3372 5852" />
    </vehicle>
    <vehicle id="truck65" type="truck_truck" depart="682.50" departLane="best" departSpeed="max">
        <route edges="-3538 -3008 -2745 -2506 -2373 -552 -307 -290" />
    </vehicle>
    <vehicle id="moto65" type="moto_motorcycle" depart="682.50" departLane="best" departSpeed="max">
        <route edges="-174 -144 411 1468 1504 -3404 -3248 -2483 -968" />
    </vehicle>
    <vehicle id="car976" type="car" depart="683.20" departLane="best" departSpeed="max">
        <route edges="-4206 4204 -3960 -2889 -2731 -968 -802 -752 -749" />
    </vehicle>
    <vehicle id="car977" type="car" depart="683.90" departLane="best" departSpeed="max">
        <route edges="3538 -5611 -5352 -4892 -2510 -2373 2367 -1504 1502 -1485 -928 934 -1942 -1612 1610 -3129 3128 3392 5493" />
    </vehicle>
    <vehicle id="car978" type="car" depart="684.60" departLane="best" departSpeed="max">
        <route edges="796 -735 -703 -422 412 -299 -3" />
    </vehicle>
    <vehicle id="car979" type="car" depart="685.30" departLane="best" departSpeed="max">
        <route edges="-412 422 701 927 1111 3137 -3366 3372 5852" />
    </vehicle>
    <vehicle id="car980" type="car" depart="686.00" departLane="best" departSpeed="max">
        <route edges="-3508 -1725 -1454 -782 280 -5 17 422 701 927 1095 1607 1610 2751 2776 3655 4646 5005 5479 -5721" />
    </vehicle>
    <vehicle id="car981" type="car" depart="686.70" departLane="best" departSpeed="max">
        <route edges="749 -718 -703 -422 -17 5 -280 782" />
    </vehicle>
    <vehicle id="car982" type="car" depart="687.40" departLane="best" departSpeed="max">
        <route edges="-3969 -3927 3919 3514 -3398 -3366 -3128 3129 2751 2776 3675 4204" />
    </vehicle>
    <vehicle id="car983" type="car" depart="688.10" departLane="best" departSpeed="max">
        <route edges="-5493 -3392 -3128 -2779 -2725 -1111 -927 -701 -422 412 2496 3514" />
    </vehicle>
    <vehicle id="car984" type="car" depart="688.80" departLane="best" departSpeed="max">
        <route edges="-3657 -2776 -2619 -1612 -1607 -1095 1111" />
    </vehicle>
    <vehicle id="car985" type="car" depart="689.50" departLane="best" departSpeed="max">
        <route edges="3538 -5611 -5352 -4892 -2510 -2373 -552 -307 -290 436 793 -807 -426 422 701 927 1105 1472" />
    </vehicle>
    <vehicle id="car986" type="car" depart="690.20" departLane="best" departSpeed="max">
        <route edges="-2779 -2777 1472 1612 1942 -934 928 1485 3402" />
    </vehicle>
    <vehicle id="car987" type="car" depart="690.90" departLane="best" departSpeed="max">
        <route edges="-735 -703 701 927 1111 2725 2779 3129" />
    </vehicle>
    <vehicle id="car988" type="car" depart="691.60" departLane="best" departSpeed="max">
        <route edges="1612 1942 -934 928 1951 3248" />
    </vehicle>
    <vehicle id="car989" type="car" depart="692.30" departLane="best" departSpeed="max">
        <route edges="703 735 805 1951 3248 3404 -2367 2373 2510" />
    </vehicle>
    <vehicle id="car990" type="car" depart="693.00" departLane="best" departSpeed="max">
        <route edges="2367 -1504 -1468 -411 -7 5 22" />
    </vehicle>
    <vehicle id="truck66" type="truck_truck" depart="693.00" departLane="best" departSpeed="max">
        <route edges="-3372 3366 3398 -3514 -2496 -412 -17 5 159 -144" />
    </vehicle>
    <vehicle id="moto66" type="moto_motorcycle" depart="693.00" departLane="best" departSpeed="max">
        <route edges="1942 -934 928 1951 -2483" />
    </vehicle>
    <vehicle id="car991" type="car" depart="693.70" departLane="best" departSpeed="max">
        <route edges="-3969 -3927 3919 3514 -3398 -3366 -3128 3129 2751 2776 3657 4203" />
    </vehicle>
    <vehicle id="car992" type="car" depart="694.40" departLane="best" departSpeed="max">
        <route edges="3655 3946 -3910 -3657 -2776 -2751 -3129 3128 3366 3398 -3514 -3919 3927 3969 5224" />
    </vehicle>
    <vehicle id="car993" type="car" depart="695.10" departLane="best" departSpeed="max">
        <route edges="-5005 -4646 -3655 -2776 -2619 1942 -934 928 1485 -1502 -1468 -436 290" />
    </vehicle>
    <vehicle id="car994" type="car" depart="695.80" departLane="best" departSpeed="max">
        <route edges="1095 1607 -1472 -1105 -927 -701 -422 -17 3 299 -412" />
    </vehicle>
    <vehicle id="car995" type="car" depart="696.50" departLane="best" departSpeed="max">
        <route edges="1485 -1502 1504 4644" />
    </vehicle>
    <vehicle id="car996" type="car" depart="697.20" departLane="best" departSpeed="max">
        <route edges="3366 3398 -3514 -2496 -412 -17 5 22 28 984 1230 -2500 -2264" />
    </vehicle>
    <vehicle id="car997" type="car" depart="697.90" departLane="best" departSpeed="max">
        <route edges="934 -1942 -1612 -1472 2777" />
    </vehicle>
    <vehicle id="car998" type="car" depart="698.60" departLane="best" departSpeed="max">
        <route edges="-4892 -2510 -2373 2367 -3404 -3402 2993" />
    </vehicle>
    <vehicle id="car999" type="car" depart="699.30" departLane="best" departSpeed="max">
        <route edges="5001 5721 -5479 -5005 -4646 -3655 3657 4203" />
    </vehicle>
    <vehicle id="car1000" type="car" depart="700.00" departLane="best" departSpeed="max">
        <route edges="-5723 -5001 -4646 -3655 -2776 -2751 -3129 3128 3366 3398 -3514 -3919 3927 3969 5224" />
    </vehicle>
    <vehicle id="bus40" type="bus_bus" depart="700.00" departLane="best" departSpeed="max">
        <route edges="-5852 -3372 3366 3398 -3514 -3919 3927 3971 4769 -4523" />
    </vehicle>
    <vehicle id="car1001" type="car" depart="700.70" departLane="best" departSpeed="max">
        <route edges="-4647 -3953 -3910 -3657 3675 4204 -3960 -2889 -2731 2483 3248 3404 -2367 2373 2510 4892 5352 5615" />
    </vehicle>
    <vehicle id="car1002" type="car" depart="701.40" departLane="best" departSpeed="max">
        <route edges="-5721 -5001 -4646 -3655 -2776 -2619 -1612 -1472 -1105 -927 -701 -422 -17 5 22 28 984 1230 3934" />
    </vehicle>
    <vehicle id="car1003" type="car" depart="702.10" departLane="best" departSpeed="max">
        <route edges="-2496 -299 154 279 1733 2264 -4781 4785" />
    </vehicle>
    <vehicle id="car1004" type="car" depart="702.80" departLane="best" departSpeed="max">
        <route edges="1485 3402 -3248 -2483 -968 934 -1942 -1612 -1472 -1105 -927" />
    </vehicle>
    <vehicle id="car1005" type="car" depart="703.50" departLane="best" departSpeed="max">
        <route edges="807 -793 -436 -174 -159 22 28 984 1230 3934 3980" />
    </vehicle>
    <vehicle id="truck67" type="truck_truck" depart="703.50" departLane="best" departSpeed="max">
        <route edges="-280 -154 -3 7 411 1468" />
    </vehicle>
    <vehicle id="moto67" type="moto_motorcycle" depart="703.50" departLane="best" departSpeed="max">
        <route edges="-5847 -4203 -3657 -2776 -2619 -1612 -1472 -1105 -927 -701 -422 -17 5 -280 782 1454" />
    </vehicle>
    <vehicle id="car1006" type="car" depart="704.20" departLane="best" departSpeed="max">
        <route edges="-4785 4781 -2264 -1733 -279 -154 299 2496 -3919 4523 4772" />
    </vehicle>
    <vehicle id="car1007" type="car" depart="704.90" departLane="best" departSpeed="max">
        <route edges="749 -718 -703 -422 -17 5 159 174" />
    </vehicle>
    <vehicle id="car1008" type="car" depart="705.60" departLane="best" departSpeed="max">
        <route edges="-1230 -984 -28 -22 -5 7 411 -436" />
    </vehicle>
    <vehicle id="car1009" type="car" depart="706.30" departLane="best" departSpeed="max">
        <route edges="-5608 -3982 -3934 -1230 -984 -28 30" />
    </vehicle>
    <vehicle id="car1010" type="car" depart="707.00" departLane="best" departSpeed="max">
        <route edges="-7 3 299 2496 3514" />
    </vehicle>
    <vehicle id="car1011" type="car" depart="707.70" departLane="best" departSpeed="max">
        <route edges="-5352 -4892 -2510 -2373 -552 -307 -290 436 1468" />
    </vehicle>
    <vehicle id="car1012" type="car" depart="708.40" departLane="best" departSpeed="max">
        <route edges="-558 -307 -290 436 793 -807 -719 735 -796" />
    </vehicle>
    <vehicle id="car1013" type="car" depart="709.10" departLane="best" departSpeed="max">
        <route edges="-1472 -1105 -927 -701 -422 426 807 -793 -436 290 307 552 2373 2510 4892 -3532 -3008 -2745" />
    </vehicle>
    <vehicle id="car1014" type="car" depart="709.80" departLane="best" departSpeed="max">
        <route edges="-5224 -3969 -3927 3919 -2496 -412 422 703 735" />
    </vehicle>
    <vehicle id="car1015" type="car" depart="710.50" departLane="best" departSpeed="max">
        <route edges="-279 -154 299 2496 3514 -3398 -3366 3372 5852" />
    </vehicle>
    <vehicle id="car1016" type="car" depart="711.20" departLane="best" departSpeed="max">
        <route edges="-2993 3402 3404 -2367 2373 2506 2745 3008 3538 -5611" />
    </vehicle>
    <vehicle id="car1017" type="car" depart="711.90" departLane="best" departSpeed="max">
        <route edges="-5484 -5016 -4206 -3675 3655 3946 -3910" />
    </vehicle>
    <vehicle id="car1018" type="car" depart="712.60" departLane="best" departSpeed="max">
        <route edges="-5493 -3392 -3128 3129 2751" />
    </vehicle>
    <vehicle id="car1019" type="car" depart="713.30" departLane="best" departSpeed="max">
        <route edges="-5239 -5228 -3899 -40 -22 -5 17 422 701 927 1095 1607 1610 2751 2776 3675 4206" />
    </vehicle>
    <vehicle id="car1020" type="car" depart="714.00" departLane="best" departSpeed="max">
        <route edges="-411 -7 3 154 279 1733 2264 -4781 4785 -5345" />
    </vehicle>
    <vehicle id="truck68" type="truck_truck" depart="714.00" departLane="best" departSpeed="max">
        <route edges="-558 -307 -290 -174 -159 22 28 984 1230 3934" />
    </vehicle>
    <vehicle id="moto68" type="moto_motorcycle" depart="714.00" departLane="best" departSpeed="max">
        <route edges="-3540 -3018 -2745 -2506 -2373 -552 -307 -290 436 -411 -7 3 152" />
    </vehicle>
    <vehicle id="car1021" type="car" depart="714.70" departLane="best" departSpeed="max">
        <route edges="3514 -3398 -3366 -3128 -2779" />
    </vehicle>
    <vehicle id="car1022" type="car" depart="715.40" departLane="best" departSpeed="max">
        <route edges="3946 -3910 -3657 -2776 -2751 -3129 3128 3366 3398 -3514 -3919 3927 3967" />
    </vehicle>
    <vehicle id="car1023" type="car" depart="716.10" departLane="best" departSpeed="max">
        <route edges="807 -793 1468 1502 -1485 -928 934 -1942 2619 2776 3655 3946 3953 4647 -4203" />
    </vehicle>
    <vehicle id="car1024" type="car" depart="716.80" departLane="best" departSpeed="max">
        <route edges="-5847 -4203 -3657 -2776 -2619 1942 -934 928 -805 -735 719" />
    </vehicle>
    <vehicle id="car1025" type="car" depart="717.50" departLane="best" departSpeed="max">
        <route edges="-3546 -3018 -2745 -2506 -2373 -552 -307 -290 436 1468 1504" />
    </vehicle>
    <vehicle id="bus41" type="bus_bus" depart="717.50" departLane="best" departSpeed="max">
        <route edges="-703 701 927 1095 1607 1610 2751 2776 3655 4646 5001 5723" />
    </vehicle>
    <vehicle id="car1026" type="car" depart="718.20" departLane="best" departSpeed="max">
        <route edges="-3366 -3128 3129 2751 2776 3655 3946" />
    </vehicle>
    <vehicle id="car1027" type="car" depart="718.90" departLane="best" departSpeed="max">
        <route edges="-5239 -4775 -3892 -3512 -1725 -1488" />
    </vehicle>
    <vehicle id="car1028" type="car" depart="719.60" departLane="best" departSpeed="max">
        <route edges="-807 -426 412 2496 -3919 -3888" />
    </vehicle>
    <vehicle id="car1029" type="car" depart="720.30" departLane="best" departSpeed="max">
        <route edges="-735 -703 -422 -17 5 -280 782 1454" />
    </vehicle>
    <vehicle id="car1030" type="car" depart="721.00" departLane="best" departSpeed="max">
        <route edges="280 22 40 3899 5228 5239" />
    </vehicle>
    <vehicle id="car1031" type="car" depart="721.70" departLane="best" departSpeed="max">
        <route edges="-174 -144 411 1468 1502 -1485 -928 934 2882 -2731" />
    </vehicle>
    <vehicle id="car1032" type="car" depart="722.40" departLane="best" departSpeed="max">
        <route edges="412 2496 3514 -3398 -3366 -3128 3129 2751 2776 3657 3910 -3946 -3655" />
    </vehicle>
    <vehicle id="car1033" type="car" depart="723.10" departLane="best" departSpeed="max">
        <route edges="-4204 -3675 -2776 -2619 -1612 -1472 -1105 -927 -701 -422 -17 5 22 40 1733 2264 2500" />
    </vehicle>
    <vehicle id="car1034" type="car" depart="723.80" departLane="best" departSpeed="max">
        <route edges="-3919 -3888 -3883 -1449 -152 -3 7 411 -436 290 307 552" />
    </vehicle>
    <vehicle id="car1035" type="car" depart="724.50" departLane="best" departSpeed="max">
        <route edges="-5615 -5352 -4892 -2510 -2373 2367 -3404 -3248 -2483 2731 2889 3960 -4204 -3675 3655 3946" />
    </vehicle>
    <vehicle id="truck69" type="truck_truck" depart="724.50" departLane="best" departSpeed="max">
        <route edges="-3980 -3934 -1230 -984 -28 -22 -5 17 422 701 927 1095 1607 1610 2751 2776 3675 4204 -3960 -2889" />
    </vehicle>
    <vehicle id="moto69" type="moto_motorcycle" depart="724.50" departLane="best" departSpeed="max">
        <route edges="2779 3129 -1610 -1607 -1095 -927 -701 -422 -17 5 22 28 984 1230 3934 3980" />
    </vehicle>
    <vehicle id="car1036" type="car" depart="725.20" departLane="best" departSpeed="max">
        <route edges="-752 -749 927 1095 1607 1610 2751 2776 3657" />
    </vehicle>
    <vehicle id="car1037" type="car" depart="725.90" departLane="best" departSpeed="max">
        <route edges="3532 -4892 -2510 -2373 -552 -307 -290 436" />
    </vehicle>
    <vehicle id="car1038" type="car" depart="726.60" departLane="best" departSpeed="max">
        <route edges="-3980 -3934 -1230 -984 -28 -22 -5 17 422 701 927 1095 1607 1610 2751 2776 3675" />
    </vehicle>
    <vehicle id="car1039" type="car" depart="727.30" departLane="best" departSpeed="max">
        <route edges="-28 -22 -5 17 422 701 927 1095 1607 1610 2751 2776 3657 4203 -4647 4651 -5459" />
    </vehicle>
    <vehicle id="car1040" type="car" depart="728.00" departLane="best" departSpeed="max">
        <route edges="-3248 -2483 2731 2889 3960 -4204 -3675 3657 4203" />
    </vehicle>
    <vehicle id="car1041" type="car" depart="728.70" departLane="best" departSpeed="max">
        <route edges="-5608 -3982 -3934 -1230 -984 -28 -22 -5 17 422 701 927 1095 1607 1610" />
    </vehicle>
    <vehicle id="car1042" type="car" depart="729.40" departLane="best" departSpeed="max">
        <route edges="-3366 -3128 -2779 -2725 3137 3398 -3514 -3919 3927" />
    </vehicle>
    <vehicle id="car1043" type="car" depart="730.10" departLane="best" departSpeed="max">
        <route edges="174 436 1468 1504 -3404 -3248 -2483 2731 2889 3960" />
    </vehicle>
    <vehicle id="car1044" type="car" depart="730.80" departLane="best" departSpeed="max">
        <route edges="984 1222 -30 -22 -5 17 422 701 927 1111 2725 2779 3128 3366" />
    </vehicle>
    <vehicle id="car1045" type="car" depart="731.50" departLane="best" departSpeed="max">
        <route edges="-5493 -3392 -3128 3129 -1610 1612 1942 -934 928 1485 -1502 1504 -2367 2373 2510 4892 -3532 -3008" />
    </vehicle>
    <vehicle id="car1046" type="car" depart="732.20" departLane="best" departSpeed="max">
        <route edges="-40 -22 -5 17 422 701 749 752 802 968 2483" />
    </vehicle>
    <vehicle id="car1047" type="car" depart="732.90" departLane="best" departSpeed="max">
        <route edges="-17 7 411 1468 1504 -3404 -3248 -2483 2731 -2882 -934" />
    </vehicle>
    <vehicle id="car1048" type="car" depart="733.60" departLane="best" departSpeed="max">
        <route edges="3538 -5611 -5352 -4892 -2510 -2373 -552 -307 -290 436 793 -807 -426 422 701 749" />
    </vehicle>
    <vehicle id="car1049" type="car" depart="734.30" departLane="best" departSpeed="max">
        <route edges="-558 552 2367 -3404 -3248 -2483 2731 2889" />
    </vehicle>
    <vehicle id="car1050" type="car" depart="735.00" departLane="best" departSpeed="max">
        <route edges="17 422 701 927 1095 1607" />
    </vehicle>
    <vehicle id="bus42" type="bus_bus" depart="735.00" departLane="best" departSpeed="max">
        <route edges="-4206 4204 -3960 -2889 -2731 -968 -802" />
    </vehicle>
    <vehicle id="truck70" type="truck_truck" depart="735.00" departLane="best" departSpeed="max">
        <route edges="5001 5721 -5479 -5005 -4646 -3655 -2776 -2619 -1612 -1472 -1105 -927 -701 -422 -17 3 152 1449 3883 3888 3919" />
    </vehicle>
    <vehicle id="moto70" type="moto_motorcycle" depart="735.00" departLane="best" departSpeed="max">
        <route edges="-719 735 805 -928 934 -1942 2619 2776 3655 4646 5001" />
    </vehicle>
    <vehicle id="car1051" type="car" depart="735.70" departLane="best" departSpeed="max">
        <route edges="3910 -3946 -3655 -2776 -2619 -1612 -1472 -1105 -927 -701 -422 -17 5 22 28" />
    </vehicle>
    <vehicle id="car1052" type="car" depart="736.40" departLane="best" departSpeed="max">
        <route edges="-2483 -968 -802 -752 -749 -701 -422 -17 5 -280 782 1454 -1488" />
    </vehicle>
    <vehicle id="car1053" type="car" depart="737.10" departLane="best" departSpeed="max">
        <route edges="290 307 552 2367 -3404 -3248 -2483 2731 2889 3960 -4204 -3675 3657 4203 -4647 4651 -5459 -5005" />
    </vehicle>
    <vehicle id="car1054" type="car" depart="737.80" departLane="best" departSpeed="max">
        <route edges="-3953 -3946 -3655 -2776 -2619 1942 -934 928 1485 -1502 -1468 -436 290 305" />
    </vehicle>
    <vehicle id="car1055" type="car" depart="738.50" departLane="best" departSpeed="max">
        <route edges="2777 -2725 -1111 -927 -701 -422 -17 5 22 28 984 1230 3934 3986 4533 4781" />
    </vehicle>
    <vehicle id="car1056" type="car" depart="739.20" departLane="best" departSpeed="max">
        <route edges="-5723 -5001 -4646 -3655 -2776 -2751 -3129 -2779" />
    </vehicle>
    <vehicle id="car1057" type="car" depart="739.90" departLane="best" departSpeed="max">
        <route edges="-2779 -2777 1472 1612 2619 2776 3655 4646 5001" />
    </vehicle>
    <vehicle id="car1058" type="car" depart="740.60" departLane="best" departSpeed="max">
        <route edges="3675 4204 -3960 -2889 -2731 2483 -1951 -805 -735 -703 -422 -17 5 22 30 -1222 -984" />
    </vehicle>
    <vehicle id="car1059" type="car" depart="741.30" departLane="best" departSpeed="max">
        <route edges="3675 4204 -3960 -2889 -2731 2483 -1951 -805 -735 -703 -422 -17 5 -280 -154" />
    </vehicle>
    <vehicle id="car1060" type="car" depart="742.00" departLane="best" departSpeed="max">
        <route edges="2500 -1230 -984 -28 -22 -5 17 422 701 927 1111 2725 2779 3129" />
    </vehicle>
    <vehicle id="car1061" type="car" depart="742.70" departLane="best" departSpeed="max">
        <route edges="934 2882 -2731 2483 3248 3404 -2367 2373 2510 4892 -3532 -3008 -2745" />
    </vehicle>
    <vehicle id="car1062" type="car" depart="743.40" departLane="best" departSpeed="max">
        <route edges="3890 5228 -4775 -3892 -3512 3508 3888 4523 4772" />
    </vehicle>
    <vehicle id="car1063" type="car" depart="744.10" departLane="best" departSpeed="max">
        <route edges="-5459 -5005 -4646 -3655 -2776 -2619 1942 -934 928 -805" />
    </vehicle>
    <vehicle id="car1064" type="car" depart="744.80" departLane="best" departSpeed="max">
        <route edges="3538 -5611 -5352 -4892 -2510 -2373 -552 -307 -290 -174 -159 22" />
    </vehicle>
    <vehicle id="car1065" type="car" depart="745.50" departLane="best" departSpeed="max">
        <route edges="968 2731 2889 3960 -4204 -3675 3655 4646 5001" />
    </vehicle>
    <vehicle id="truck71" type="truck_truck" depart="745.50" departLane="best" departSpeed="max">
        <route edges="1610 -3129 -2779 -2725 -1111 -927 -701 -422 412" />
    </vehicle>
    <vehicle id="moto71" type="moto_motorcycle" depart="745.50" departLane="best" departSpeed="max">
        <route edges="-5005 -4646 -3655 3675 4204 -3960 -2889 -2731 2483 3248 3404 -2367 2373 2506 2745 3008 3538" />
    </vehicle>
    <vehicle id="car1066" type="car" depart="746.20" departLane="best" departSpeed="max">
        <route edges="-3546 -3018 -2745 -2506 -2373 -552 -307 -290 -174 -159 -280 279 3899 5228 5239" />
    </vehicle>
    <vehicle id="car1067" type="car" depart="746.90" departLane="best" departSpeed="max">
        <route edges="2373 2510 4892 -3532 -3008 -2745 -2506 -2373 2367 -1504 -1468 -411 -7 3 152 1449 3883 3888 3919" />
    </vehicle>
    <vehicle id="car1068" type="car" depart="747.60" departLane="best" departSpeed="max">
        <route edges="-305 307 552 2373 2510 4892 -3532 -3008" />
    </vehicle>
    <vehicle id="car1069" type="car" depart="748.30" departLane="best" departSpeed="max">
        <route edges="-3514 -2496 -412 422 701 927 1095 1607 1610 2751 2776 3655 3946 -3910" />
    </vehicle>
    <vehicle id="car1070" type="car" depart="749.00" departLane="best" departSpeed="max">
        <route edges="-1733 -279 280 159 174 436 793 -807" />
    </vehicle>
    <vehicle id="car1071" type="car" depart="749.70" departLane="best" departSpeed="max">
        <route edges="-3967 -3927 3919 -2496 -412 426 807 -793 -436 290 305" />
    </vehicle>
    <vehicle id="car1072" type="car" depart="750.40" departLane="best" departSpeed="max">
        <route edges="-4203 -3657 -2776 -2619 -1612 -1472 -1105 -927 -701 -422 426" />
    </vehicle>
    <vehicle id="car1073" type="car" depart="751.10" departLane="best" departSpeed="max">
        <route edges="-3967 -3927 3919 3514 -3398 -3366 -3128 3129 2751 2776 3657 4203 -4647" />
    </vehicle>
    <vehicle id="car1074" type="car" depart="751.80" departLane="best" departSpeed="max">
        <route edges="735 -796 -752 -749 -701 -422 412 2496 -3919 3927 3969 5224" />
    </vehicle>
    <vehicle id="car1075" type="car" depart="752.50" departLane="best" departSpeed="max">
        <route edges="5 159 174 436 1468 1502 -1485 -928 968" />
    </vehicle>
    <vehicle id="bus43" type="bus_bus" depart="752.50" departLane="best" departSpeed="max">
        <route edges="-3366 -3128 -2779 -2725 -1111 -927 -701 -422 -17 5 22 40 3899 -3890 -3512" />
    </vehicle>
    <vehicle id="car1076" type="car" depart="753.20" departLane="best" departSpeed="max">
        <route edges="40 -279 -154 -3 17 422 701 927 1095 1607 1610 2751 2776 3675 4204 -3960 -2889" />
    </vehicle>
    <vehicle id="car1077" type="car" depart="753.90" departLane="best" departSpeed="max">
        <route edges="2373 2510 4892 -3532 -3008 -2745 -2506 -2373 2367 -3404 -3248 -2483 2731 2889 3960 -4204 4206 5016 5484" />
    </vehicle>
    <vehicle id="car1078" type="car" depart="754.60" departLane="best" departSpeed="max">
        <route edges="290 307 552 2367 -1504 -1468 -411 -7 5 22 28 984 1230 3934 3980" />
    </vehicle>
    <vehicle id="car1079" type="car" depart="755.30" departLane="best" departSpeed="max">
        <route edges="-5493 -3392 -3128 3129 -1610 1612 1942 -934 928 1485 -1502 1504 -2367 2373 2506 2745 3008 3532" />
    </vehicle>
    <vehicle id="car1080" type="car" depart="756.00" departLane="best" departSpeed="max">
        <route edges="-3934 -1230 -984 -28 -22 -5 17 422 701 927 1095 1607" />
    </vehicle>
    <vehicle id="truck72" type="truck_truck" depart="756.00" departLane="best" departSpeed="max">
        <route edges="-412 426 807 -793 -436 290 307 552 2373 2506 2745 3018 3540" />
    </vehicle>
    <vehicle id="moto72" type="moto_motorcycle" depart="756.00" departLane="best" departSpeed="max">
        <route edges="-2725 3137 3398 -3514 -3919 3927 3969" />
    </vehicle>
    <vehicle id="car1081" type="car" depart="756.70" departLane="best" departSpeed="max">
        <route edges="-5479 -5005 -4646 -3655 -2776 -2751 -3129 3128 3366 3398 -3514 -3919 3927" />
    </vehicle>
    <vehicle id="car1082" type="car" depart="757.40" departLane="best" departSpeed="max">
        <route edges="-5608 -3982 -3934 -2500 -4781" />
    </vehicle>
    <vehicle id="car1083" type="car" depart="758.10" departLane="best" departSpeed="max">
        <route edges="5459 -4651 4647 -4203 -3657 -2776 -2619 -1612 -1472 -1105 -927 -701 -422 -17 5 22 30 -1222 -984" />
    </vehicle>
    <vehicle id="car1084" type="car" depart="758.80" departLane="best" departSpeed="max">
        <route edges="-1095 -927 -701 -422 -17 5" />
    </vehicle>
    <vehicle id="car1085" type="car" depart="759.50" departLane="best" departSpeed="max">
        <route edges="2731 2889 3960 -4204 -3675 3657 4203 -4647 4651" />
    </vehicle>
    <vehicle id="car1086" type="car" depart="760.20" departLane="best" departSpeed="max">
        <route edges="-5484 -5016 -4206 -3675 -2776 -2751 -3129 3128 3366 3398 -3514 -3919 3927 3971" />
    </vehicle>
    <vehicle id="car1087" type="car" depart="760.90" departLane="best" departSpeed="max">
        <route edges="-4646 -3655 3675 4204 -3960 -2889 -2882 -1942" />
    </vehicle>
    <vehicle id="car1088" type="car" depart="761.60" departLane="best" departSpeed="max">
        <route edges="-5615 -5352 -4892 -2510 -2373 2367 -3404 -3248 -2483 2731 2889 3960 -4204 -3675 3657 3910 -3946" />
    </vehicle>
    <vehicle id="car1089" type="car" depart="762.30" departLane="best" departSpeed="max">
        <route edges="-5239 -5228 -3899 -279 -154 299 2496 -3919" />
    </vehicle>
    <vehicle id="car1090" type="car" depart="763.00" departLane="best" departSpeed="max">
        <route edges="-3934 -1230 -984 -28 -22 -5 17 422 701 927 1095 1607 1610 2751 2776 3675 4206 5016 5484" />
    </vehicle>
    <vehicle id="car1091" type="car" depart="763.70" departLane="best" departSpeed="max">
        <route edges="-4523 3919 -2496 -412 426 807 -793 -436 290 307 552 2373 2506 2745 3008 3532" />
    </vehicle>
    <vehicle id="car1092" type="car" depart="764.40" departLane="best" departSpeed="max">
        <route edges="-5852 -3372 3366 3398 -3514 -2496 -299 154 279" />
    </vehicle>
    <vehicle id="car1093" type="car" depart="765.10" departLane="best" departSpeed="max">
        <route edges="-4644 -1504 -1468 -411 -7 5 22 28 984 1230 3934 3986" />
    </vehicle>
    <vehicle id="car1094" type="car" depart="765.80" departLane="best" departSpeed="max">
        <route edges="-1610 1612 1942 2882 -2731" />
    </vehicle>
    <vehicle id="car1095" type="car" depart="766.50" departLane="best" departSpeed="max">
        <route edges="3137 3398 -3514 -2496 -412 426 807 -793 -436 290 307 552 2373 2506" />
    </vehicle>
    <vehicle id="truck73" type="truck_truck" depart="766.50" departLane="best" departSpeed="max">
        <route edges="-411 -7 3 152 1449 3883 3888 3927 3967" />
    </vehicle>
    <vehicle id="moto73" type="moto_motorcycle" depart="766.50" departLane="best" departSpeed="max">
        <route edges="1504 -2367 -552 -307 -290 -174 -159 -280 279 3899" />
    </vehicle>
    <vehicle id="car1096" type="car" depart="767.20" departLane="best" departSpeed="max">
        <route edges="-2882 -1942 -1612 1610 -3129 3128 3392 5493" />
    </vehicle>
    <vehicle id="car1097" type="car" depart="767.90" departLane="best" departSpeed="max">
        <route edges="-5239 -5228 -3899 -40 -22 -5 17 422 701 927 1105 1472 -1607 -1095" />
    </vehicle>
    <vehicle id="car1098" type="car" depart="768.60" departLane="best" departSpeed="max">
        <route edges="718 -749 -701 -422 -17 5 22 40 3899 5228 -4775 -3892" />
    </vehicle>
    <vehicle id="car1099" type="car" depart="769.30" departLane="best" departSpeed="max">
        <route edges="1454 1725 3508 3888 3919 3514 -3398 -3366" />
    </vehicle>
    <vehicle id="car1100" type="car" depart="770.00" departLane="best" departSpeed="max">
        <route edges="5352 5611 -3538 -3008 -2745 -2506 -2373 -552 -307 -290 436 793 -807 -426 412 2496 -3919 4523 -4769" />
    </vehicle>
    <vehicle id="bus44" type="bus_bus" depart="770.00" departLane="best" departSpeed="max">
        <route edges="3888 3919 -2496 -412 -17 5 159 174 436" />
    </vehicle>
    <vehicle id="car1101" type="car" depart="770.70" departLane="best" departSpeed="max">
        <route edges="-4659 4647 -4203 -3657 3675 4204 -3960 -2889 -2731 2483 3248 3404 -2367 2373 2510 4892 5352 5615" />
    </vehicle>
    <vehicle id="car1102" type="car" depart="771.40" departLane="best" departSpeed="max">
        <route edges="-305 -290 436 793 -807 -719 735 805 1485" />
    </vehicle>
    <vehicle id="car1103" type="car" depart="772.10" departLane="best" departSpeed="max">
        <route edges="-3980 -3934 -1230 -984 -28 -22 -5 17 422" />
    </vehicle>
    <vehicle id="car1104" type="car" depart="772.80" departLane="best" departSpeed="max">
        <route edges="-3546 -3018 -2745 -2506 -2373 -552 -307 -290 436 793 -807 -426 412 2496 -3919 3927 3967" />
    </vehicle>
    <vehicle id="car1105" type="car" depart="773.50" departLane="best" departSpeed="max">
        <route edges="2261 -1733 -279 -154 -3 17 422 701 927 1105 1472 -1607 -1095" />
    </vehicle>
    <vehicle id="car1106" type="car" depart="774.20" departLane="best" departSpeed="max">
        <route edges="-5488 -5016 -4206 -3675 -2776 -2619 -1612 -1472 -1105 -927 -701 -422 412 -299" />
    </vehicle>
    <vehicle id="car1107" type="car" depart="774.90" departLane="best" departSpeed="max">
        <route edges="-3546 -3018 -2745 -2506 -2373 -552 -307 -290 -174 -159 22 28 984 1230 3934 3982" />
    </vehicle>
    <vehicle id="car1108" type="car" depart="775.60" departLane="best" departSpeed="max">
        <route edges="-1222 -984 -28 -22 -5 17 422 701 927 1095 1607 1610 2751 2776 3675 4204" />
    </vehicle>
    <vehicle id="car1109" type="car" depart="776.30" departLane="best" departSpeed="max">
        <route edges="3655 3946 -3910 -3657 -2776 -2619 1942 -934 928" />
    </vehicle>
    <vehicle id="car1110" type="car" depart="777.00" departLane="best" departSpeed="max">
        <route edges="-5224 -3969 -3927 3919 -2496 -299" />
    </vehicle>
    <vehicle id="truck74" type="truck_truck" depart="777.00" departLane="best" departSpeed="max">
        <route edges="3655 3946 -3910 -3657 -2776 -2619 -1612 -1472 -1105 -927 -701 -422 -17 5 -280 782 1454 -1488 -1449" />
    </vehicle>
    <vehicle id="moto74" type="moto_motorcycle" depart="777.00" departLane="best" departSpeed="max">
        <route edges="2510 4892 -3532 -3008 -2745 -2506 -2373 2367 -3404 -3248 -2483 -968 -802 796" />
    </vehicle>
    <vehicle id="car1111" type="car" depart="777.70" departLane="best" departSpeed="max">
        <route edges="-2261 -30 -22 -5 7 144" />
    </vehicle>
    <vehicle id="car1112" type="car" depart="778.40" departLane="best" departSpeed="max">
        <route edges="2731 -2882 -934 928 1485 -1502 1504 -2367 2373 2510 4892 -3532 -3008 -2745" />
    </vehicle>
    <vehicle id="car1113" type="car" depart="779.10" departLane="best" departSpeed="max">
        <route edges="-2993 -1502 -1468 -411 -7 5" />
    </vehicle>
    <vehicle id="car1114" type="car" depart="779.80" departLane="best" departSpeed="max">
        <route edges="-5615 -5352 -4892 -2510 -2373 -552 -307 -290 -174 -159 22 30 -1222" />
    </vehicle>
    <vehicle id="car1115" type="car" depart="780.50" departLane="best" departSpeed="max">
        <route edges="2506 2745 3008 3532 -4892 -2510 -2373 -552 -307 -290 -174 -159 -280 279 3899" />
    </vehicle>
    <vehicle id="car1116" type="car" depart="781.20" departLane="best" departSpeed="max">
        <route edges="1725 3508 3888 3919 3514 -3398 -3366 3392 5493" />
    </vehicle>
    <vehicle id="car1117" type="car" depart="781.90" departLane="best" departSpeed="max">
        <route edges="-2500 -2264 -1733 -279 -154 -3 7 411 1468 1502 -1485 -928 934 2882 -2731" />
    </vehicle>
    <vehicle id="car1118" type="car" depart="782.60" departLane="best" departSpeed="max">
        <route edges="280 159 174 290 307 552 2373 2506 2745 3018 3540" />
    </vehicle>
    <vehicle id="car1119" type="car" depart="783.30" departLane="best" departSpeed="max">
        <route edges="-4772 -4523 3919 -2496 -412 422 703 735" />
    </vehicle>
    <vehicle id="car1120" type="car" depart="784.00" departLane="best" departSpeed="max">
        <route edges="-40 -22 159 174 290 307 552 2373 2510 4892 -3532 -3008" />
    </vehicle>
    <vehicle id="car1121" type="car" depart="784.70" departLane="best" departSpeed="max">
        <route edges="-3960 -2889 -2882 -1942 -1612 -1607 -1095 1111 3137 3398 -3514 -2496" />
    </vehicle>
    <vehicle id="car1122" type="car" depart="785.40" departLane="best" departSpeed="max">
        <route edges="-5847 -4203 -3657 3675 4204 -3960 -2889 -2731 2483 3248 3404 -2367 2373 2506 2745 3018 3546" />
    </vehicle>
    <vehicle id="car1123" type="car" depart="786.10" departLane="best" departSpeed="max">
        <route edges="-802 796 805 -928 934 -1942 2619 2776 3655 4646 5005" />
    </vehicle>
    <vehicle id="car1124" type="car" depart="786.80" departLane="best" departSpeed="max">
        <route edges="1733 -2261 -30 -22 -5 17 422 701 927 1095 1607 1610 2751 2776 3675 4206 5016 5488" />
    </vehicle>
    <vehicle id="car1125" type="car" depart="787.50" departLane="best" departSpeed="max">
        <route edges="1485 -1502 1504 -2367 2373 2506 2745 3008 3538 -5611 -5352" />
    </vehicle>
    <vehicle id="bus45" type="bus_bus" depart="787.50" departLane="best" departSpeed="max">
        <route edges="749 -718 -703 -422 -17 5 22 28 984 1230 3934 3980" />
    </vehicle>
    <vehicle id="truck75" type="truck_truck" depart="787.50" departLane="best" departSpeed="max">
        <route edges="-1449 -152 -3 5 22 28 984 1230 -2500 -2264" />
    </vehicle>
    <vehicle id="moto75" type="moto_motorcycle" depart="787.50" departLane="best" departSpeed="max">
        <route edges="1468 1504 -2367 -552 -307 -290 -174 -159 -280 279 1733 2264 -4781" />
    </vehicle>
    <vehicle id="car1126" type="car" depart="788.20" departLane="best" departSpeed="max">
        <route edges="-5608 -3982 -3934 -1230 -984 -28 -22 -5 7 411 1468 1502 2993" />
    </vehicle>
    <vehicle id="car1127" type="car" depart="788.90" departLane="best" departSpeed="max">
        <route edges="-17 7 411 1468 1504 -2367 2373 2510 4892 5352 5615" />
    </vehicle>
    <vehicle id="car1128" type="car" depart="789.60" departLane="best" departSpeed="max">
        <route edges="703 735 805 1951 -2483 2731 2889" />
    </vehicle>
    <vehicle id="car1129" type="car" depart="790.30" departLane="best" departSpeed="max">
        <route edges="-2779 -2725 -1111 -927 -701 -422 426 807 -793 -436 290" />
    </vehicle>
    <vehicle id="car1130" type="car" depart="791.00" departLane="best" departSpeed="max">
        <route edges="-735 719 807 -793 -436 290 305" />
    </vehicle>
    <vehicle id="car1131" type="car" depart="791.70" departLane="best" departSpeed="max">
        <route edges="5352 5611 -3538 -3008 -2745 -2506 -2373 -552 -307 -290 436 793 -807 -426 412 -299" />
    </vehicle>
    <vehicle id="car1132" type="car" depart="792.40" departLane="best" departSpeed="max">
        <route edges="-4659 -3953 -3946 -3655 -2776 -2619 -1612 -1472 -1105 -927 -701 -422 -17 5 22 28 984 1230 3934 3986" />
    </vehicle>
    <vehicle id="car1133" type="car" depart="793.10" departLane="best" departSpeed="max">
        <route edges="299 -412 422 703" />
    </vehicle>
    <vehicle id="car1134" type="car" depart="793.80" departLane="best" departSpeed="max">
        <route edges="3008 3532 -4892 -2510 -2373 -552 -307 -290 -174 -159 -280 782 1454 -1488 -1449" />
    </vehicle>
    <vehicle id="car1135" type="car" depart="794.50" departLane="best" departSpeed="max">
        <route edges="-1951 -805 -735 -703 -422 -17 3 154 279 1733 2264 -4781 -4533" />
    </vehicle>
    <vehicle id="car1136" type="car" depart="795.20" departLane="best" departSpeed="max">
        <route edges="3366 -3137 -1111 -927 -701 703 735 805 1485 2993" />
    </vehicle>
    <vehicle id="car1137" type="car" depart="795.90" departLane="best" departSpeed="max">
        <route edges="-984 -28 40 -279 -154 299" />
    </vehicle>
    <vehicle id="car1138" type="car" depart="796.60" departLane="best" departSpeed="max">
        <route edges="-5224 -3969 -3927 3919 -2496 -412 426" />
    </vehicle>
    <vehicle id="car1139" type="car" depart="797.30" departLane="best" departSpeed="max">
        <route edges="-2483 -968 928 1485 -1502 -1468 -436 290 305" />
    </vehicle>
    <vehicle id="car1140" type="car" depart="798.00" departLane="best" departSpeed="max">
        <route edges="-927 -701 -422 -17 5 22 40 3899 5228 -4775" />
    </vehicle>
    <vehicle id="truck76" type="truck_truck" depart="798.00" departLane="best" departSpeed="max">
        <route edges="-5847 -4203 -3657 -2776 -2751 -3129 3128 3392 5493" />
    </vehicle>
    <vehicle id="moto76" type="moto_motorcycle" depart="798.00" departLane="best" departSpeed="max">
        <route edges="-972 -152 -3 7 411 1468 1504 -2367 -552 -307" />
    </vehicle>
    <vehicle id="car1141" type="car" depart="798.70" departLane="best" departSpeed="max">
        <route edges="-3982 -3934 -1230 -984 -28 -22 -5 7 411 1468 1502 2993" />
    </vehicle>
    <vehicle id="car1142" type="car" depart="799.40" departLane="best" departSpeed="max">
        <route edges="-5615 -5352 -4892 -2510 -2373 -552 -307 -290 436 1468" />
    </vehicle>
    <vehicle id="car1143" type="car" depart="800.10" departLane="best" departSpeed="max">
        <route edges="1105 1472 1612 2619 2776 3675 4206 5016 5484" />
    </vehicle>
    <vehicle id="car1144" type="car" depart="800.80" departLane="best" departSpeed="max">
        <route edges="1612 1942 -934 968 2483 -1951" />
    </vehicle>
    <vehicle id="car1145" type="car" depart="801.50" departLane="best" departSpeed="max">
        <route edges="1951 -2483 2731 2889 3960 -4204 -3675 3657 3910 3953 4647" />
    </vehicle>
    <vehicle id="car1146" type="car" depart="802.20" departLane="best" departSpeed="max">
        <route edges="3934 3986 4533 4781 -2264 -1733" />
    </vehicle>
    <vehicle id="car1147" type="car" depart="802.90" departLane="best" departSpeed="max">
        <route edges="-2496 -412 422 701 927 1095 1607 1612 1942" />
    </vehicle>
    <vehicle id="car1148" type="car" depart="803.60" departLane="best" departSpeed="max">
        <route edges="-3982 -3934 -1230 -984 -28 -22 -5 17 422 701 927 1095 1607 1610 2751 2776 3655 3946 3953 4659" />
    </vehicle>
    <vehicle id="car1149" type="car" depart="804.30" departLane="best" departSpeed="max">
        <route edges="2776 3675 4204 -3960 -2889 -2731 2483 -1951 -805 -735 -703 -422 -17 5 22 30 -1222 -984 -28" />
    </vehicle>
    <vehicle id="car1150" type="car" depart="805.00" departLane="best" departSpeed="max">
        <route edges="2367 -1504 -1468 -411 -7 17 422" />
    </vehicle>
    <vehicle id="bus46" type="bus_bus" depart="805.00" departLane="best" departSpeed="max">
        <route edges="719 -426 422 701 927 1095 1607 1610 2751 2776 3657 4203 -4647 -3953" />
    </vehicle>
    <vehicle id="car1151" type="car" depart="805.70" departLane="best" departSpeed="max">
        <route edges="-305 -290 436 793 -807 -426 422 703" />
    </vehicle>
    <vehicle id="car1152" type="car" depart="806.40" departLane="best" departSpeed="max">
        <route edges="-5611 -5352 -4892 -2510 -2373 -552 -307 -290 436 793 -807 -426 412 2496 -3919 3927 3969 5224" />
    </vehicle>
    <vehicle id="car1153" type="car" depart="807.10" departLane="best" departSpeed="max">
        <route edges="2506 2745 3008 3532 -4892 -2510 -2373 -552 -307 -290 436 793 -807 -426 412 2496 3514 -3398" />
    </vehicle>
    <vehicle id="car1154" type="car" depart="807.80" departLane="best" departSpeed="max">
        <route edges="-2889 -2882 -1942 2619 2776 3675 4206 5016" />
    </vehicle>
    <vehicle id="car1155" type="car" depart="808.50" departLane="best" departSpeed="max">
        <route edges="3008 3532 -4892 -2510 -2373 -552 -307 -290 -174 -159 -280 782 1454 -1488" />
    </vehicle>
    <vehicle id="truck77" type="truck_truck" depart="808.50" departLane="best" departSpeed="max">
        <route edges="-5228 -3899 -279 -154 299 2496 3514 -3398 -3366 3372 5852" />
    </vehicle>
    <vehicle id="moto77" type="moto_motorcycle" depart="808.50" departLane="best" departSpeed="max">
        <route edges="-5847 -4203 -3657 -2776 -2619 -1612 -1472 -1105 -927 -701 -422 -17 3 152 972 -782" />
    </vehicle>
    <vehicle id="car1156" type="car" depart="809.20" departLane="best" departSpeed="max">
        <route edges="3512 3890 -3899 -40 -22 -5 17 422 701 927 1095 1607 1610 2751 2776 3655 4646 5005 5459 -4651" />
    </vehicle>
    <vehicle id="car1157" type="car" depart="809.90" departLane="best" departSpeed="max">
        <route edges="-1942 2619 2776 3675 4204 -3960 -2889 -2731 2483 3248 3404 4644" />
    </vehicle>
    <vehicle id="car1158" type="car" depart="810.60" departLane="best" departSpeed="max">
        <route edges="-5852 -3372 -3128 3129 -1610 1612 1942 -934 928 1485 -1502 1504 -2367" />
    </vehicle>
    <vehicle id="car1159" type="car" depart="811.30" departLane="best" departSpeed="max">
        <route edges="-5484 -5016 -4206 4204 -3960 -2889 -2882 -934" />
    </vehicle>
    <vehicle id="car1160" type="car" depart="812.00" departLane="best" departSpeed="max">
        <route edges="-4659 -3953 -3946 -3655 -2776 -2619 1942 -934 928 -805 -735 719 -426" />
    </vehicle>
    <vehicle id="car1161" type="car" depart="812.70" departLane="best" departSpeed="max">
        <route edges="-2745 -2506 -2373 -552 -307 -290 436 793 -807 -426 412 2496 3514" />
    </vehicle>
    <vehicle id="car1162" type="car" depart="813.40" departLane="best" departSpeed="max">
        <route edges="2510 4892 -3532 -3008 -2745 -2506 -2373 -552 -307 -290 436 793 -807 -426 412 2496 -3919 4523 -4769 -3971" />
    </vehicle>
    <vehicle id="car1163" type="car" depart="814.10" departLane="best" departSpeed="max">
        <route edges="-5608 -3982 -3934 -1230 -984 -28 -22 -5 7 144 -159" />
    </vehicle>
    <vehicle id="car1164" type="car" depart="814.80" departLane="best" departSpeed="max">
        <route edges="3982 5345 -4785 4781 -2264 -1733 -279 -154 -3 17 422 701 927 1095 1607 1610 2751 2776 3655 3946 3953 4647 -4203" />
    </vehicle>
    <vehicle id="car1165" type="car" depart="815.50" departLane="best" departSpeed="max">
        <route edges="-5488 -5016 -4206 4204 -3960 -2889 -2731 2483 3248 3404 -1504 -1468 -411 144" />
    </vehicle>
    <vehicle id="car1166" type="car" depart="816.20" departLane="best" departSpeed="max">
        <route edges="-30 -22 -5 17 422 701 927 1095 1607 1610 2751 2776 3657 4203 5847" />
    </vehicle>
    <vehicle id="car1167" type="car" depart="816.90" departLane="best" departSpeed="max">
        <route edges="4892 -3532 -3008 -2745 -2506 -2373 2367 -3404 -3248 -2483 2731 2889 3960 -4204 -3675 3657 3910 3953 4659" />
    </vehicle>
    <vehicle id="car1168" type="car" depart="817.60" departLane="best" departSpeed="max">
        <route edges="-5224 -3969 -3927 3919 3514 -3398 -3137 -1111 -927 -701" />
    </vehicle>
    <vehicle id="car1169" type="car" depart="818.30" departLane="best" departSpeed="max">
        <route edges="-5224 -3969 -3927 -3888 -3883 -1449 -152 -3 7 411 1468 1504 4644" />
    </vehicle>
    <vehicle id="car1170" type="car" depart="819.00" departLane="best" departSpeed="max">
        <route edges="-3946 -3655 3675 4204 -3960 -2889 -2731 2483 3248 3404 -2367" />
    </vehicle>
    <vehicle id="truck78" type="truck_truck" depart="819.00" departLane="best" departSpeed="max">
        <route edges="436 1468 1504 -3404 -3248 -2483 2731 2889 3960 -4204 4206 5016 5484" />
    </vehicle>
    <vehicle id="moto78" type="moto_motorcycle" depart="819.00" departLane="best" departSpeed="max">
        <route edges="-4772 -4523 -3888 -3508 -1725 -1454" />
    </vehicle>
    <vehicle id="car1171" type="car" depart="819.70" departLane="best" departSpeed="max">
        <route edges="-4659 -3953 -3946 -3655 -2776 -2619 -1612 -1472 -1105 -927 -701 -422 -17 3 299" />
    </vehicle>
    <vehicle id="car1172" type="car" depart="820.40" departLane="best" departSpeed="max">
        <route edges="4651 -5459 -5005 -4646 -3655 -2776 -2751 -3129 3128 3366 3398 -3514" />
    </vehicle>
    <vehicle id="car1173" type="car" depart="821.10" departLane="best" departSpeed="max">
        <route edges="3508 3888 3919 -2496 -412 422 703 735 805" />
    </vehicle>
    <vehicle id="car1174" type="car" depart="821.80" departLane="best" departSpeed="max">
        <route edges="703 719 -426 412 -299 154 279 -40 -22" />
    </vehicle>
    <vehicle id="car1175" type="car" depart="822.50" departLane="best" departSpeed="max">
        <route edges="-5484 -5016 -4206 -3675 -2776 -2619 -1612 -1472 -1105 -927 -701 -422 -17 5 22 28 984 1230 3934 3982 5345 -4785" />
    </vehicle>
    <vehicle id="bus47" type="bus_bus" depart="822.50" departLane="best" departSpeed="max">
        <route edges="-3372 3366 3398 -3514 -2496 -299 154 279 1733 2264 -4781 -4533 -3986 -3934" />
    </vehicle>
    <vehicle id="car1176" type="car" depart="823.20" departLane="best" departSpeed="max">
        <route edges="3927 3971 4769 -4523 3919 -2496 -412 426 -719" />
    </vehicle>
    <vehicle id="car1177" type="car" depart="823.90" departLane="best" departSpeed="max">
        <route edges="-5847 -4203 -3657 -2776 -2619 -1612 -1472 -1105 -927 -701 -422 -17 5 22 30 -1222" />
    </vehicle>
    <vehicle id="car1178" type="car" depart="824.60" departLane="best" departSpeed="max">
        <route edges="-3508 -1725 -1454 -782 280 159 174 436 1468 1502 3402" />
    </vehicle>
    <vehicle id="car1179" type="car" depart="825.30" departLane="best" departSpeed="max">
        <route edges="-3980 -3934 -1230 -984 -28 40 3899 5228 -4775 -3892 3890" />
    </vehicle>
    <vehicle id="car1180" type="car" depart="826.00" departLane="best" departSpeed="max">
        <route edges="-5484 -5016 -4206 4204 -3960 -2889 -2731 2483 3248 3404 -2367 2373 2506 2745 3018 3540" />
    </vehicle>
    <vehicle id="car1181" type="car" depart="826.70" departLane="best" departSpeed="max">
        <route edges="-552 -307 -290 436 -411 -7 5" />
    </vehicle>
    <vehicle id="car1182" type="car" depart="827.40" departLane="best" departSpeed="max">
        <route edges="290 307 552 2367 -3404 -3248 -2483 2731 2889 3960 -4204 -3675 3657 3910 3953 4647 -4203" />
    </vehicle>
    <vehicle id="car1183" type="car" depart="828.10" departLane="best" departSpeed="max">
        <route edges="-1111 -927 -701 -422 -17 3 154" />
    </vehicle>
    <vehicle id="car1184" type="car" depart="828.80" departLane="best" departSpeed="max">
        <route edges="-3546 -3018 -2745 -2506 -2373 2367 -3404 -3248 -2483 -968 -802" />
    </vehicle>
    <vehicle id="car1185" type="car" depart="829.50" departLane="best" departSpeed="max">
        <route edges="3910 -3946 -3655 -2776 -2619 -1612 -1472 -1105 -927 -701 -422 -17 5 22 28 984 1230 3934 3982 5608" />
    </vehicle>
    <vehicle id="truck79" type="truck_truck" depart="829.50" departLane="best" departSpeed="max">
        <route edges="-3 5 22 40 1733 2264 -4781 -4533" />
    </vehicle>
    <vehicle id="moto79" type="moto_motorcycle" depart="829.50" departLane="best" departSpeed="max">
        <route edges="3927 3971 4769 -4523 3919 3514 -3398 -3366 -3128 3129 -1610" />
    </vehicle>
    <vehicle id="car1186" type="car" depart="830.20" departLane="best" departSpeed="max">
        <route edges="1485 -1502 -1468 793 -807 -426 412 2496 3514 -3398 -3366 3392 5493" />
    </vehicle>
    <vehicle id="car1187" type="car" depart="830.90" departLane="best" departSpeed="max">
        <route edges="2619 2776 3675 4204 -3960 -2889 -2731 2483 3248 3404 -2367 2373 2510 4892 -3532 -3008 -2745" />
    </vehicle>
    <vehicle id="car1188" type="car" depart="831.60" departLane="best" departSpeed="max">
        <route edges="-5615 -5352 -4892 -2510 -2373 -552 -307 -290 -174 -159 -280 279 -40" />
    </vehicle>
    <vehicle id="car1189" type="car" depart="832.30" departLane="best" departSpeed="max">
        <route edges="-5493 -3392 -3128 -2779 -2725 -1111 -927 -701 -422 -17 5 22 30 2261 -1733" />
    </vehicle>
    <vehicle id="car1190" type="car" depart="833.00" departLane="best" departSpeed="max">
        <route edges="972 -782 280 22 28 984 1230 3934 3986 4533" />
    </vehicle>
    <vehicle id="car1191" type="car" depart="833.70" departLane="best" departSpeed="max">
        <route edges="-2510 -2373 2367 -3404 -3248 -2483 2731 2889 3960 -4204 -3675 3655 4646 5001 5723" />
    </vehicle>
    <vehicle id="car1192" type="car" depart="834.40" departLane="best" departSpeed="max">
        <route edges="4646 5005 5479 -5721 -5001 -4646 -3655 -2776 -2619 -1612 -1472 -1105 -927 -701 -422 -17 5 22 30" />
    </vehicle>
    <vehicle id="car1193" type="car" depart="835.10" departLane="best" departSpeed="max">
        <route edges="22 40 -279 -154 -3 17 422 701 927 1105" />
    </vehicle>
    <vehicle id="car1194" type="car" depart="835.80" departLane="best" departSpeed="max">
        <route edges="796 -735 -703 701 927 1111 3137 3398 -3514 -2496" />
    </vehicle>
    <vehicle id="car1195" type="car" depart="836.50" departLane="best" departSpeed="max">
        <route edges="-2619 -1612 -1472 -1105 -927 -701 -422 412 -299 -3" />
    </vehicle>
    <vehicle id="car1196" type="car" depart="837.20" departLane="best" departSpeed="max">
        <route edges="3657 3910 -3946 -3655 -2776 -2619 -1612 -1472 -1105 -927 -701 -422 -17 5 22 28 984 1230 -2500 -2264" />
    </vehicle>
    <vehicle id="car1197" type="car" depart="837.90" departLane="best" departSpeed="max">
        <route edges="-5852 -3372 -3128 3129 -1610 1612 1942 -934 928 1951" />
    </vehicle>
    <vehicle id="car1198" type="car" depart="838.60" departLane="best" departSpeed="max">
        <route edges="749 -718 -703 -422 -17 5 -280 279 -40" />
    </vehicle>
    <vehicle id="car1199" type="car" depart="839.30" departLane="best" departSpeed="max">
        <route edges="3402 3404 -1504 -1468 -411 -7 17 422" />
    </vehicle>
    <vehicle id="car1200" type="car" depart="840.00" departLane="best" departSpeed="max">
        <route edges="2745 3008 3532 -4892 -2510 -2373 -552 -307 -290 436 -411 -7" />
    </vehicle>
    <vehicle id="bus48" type="bus_bus" depart="840.00" departLane="best" departSpeed="max">
        <route edges="-4772 -4523 3919 -2496 -412 422 701 749 752 802 934" />
    </vehicle>
    <vehicle id="truck80" type="truck_truck" depart="840.00" departLane="best" departSpeed="max">
        <route edges="-5 3 154 279 3899 5228" />
    </vehicle>
    <vehicle id="moto80" type="moto_motorcycle" depart="840.00" departLane="best" departSpeed="max">
        <route edges="-5016 -4206 -3675 -2776 -2619 -1612 -1472 -1105 -927 -701 -422 -17 3 152 972 -782" />
    </vehicle>
    <vehicle id="car1201" type="car" depart="840.70" departLane="best" departSpeed="max">
        <route edges="-3946 -3655 -2776 -2619 -1612 -1472 -1105 -927 -701 -422 -17 5 22 28 984 1230 -2500 -2264" />
    </vehicle>
    <vehicle id="car1202" type="car" depart="841.40" departLane="best" departSpeed="max">
        <route edges="-3512 3508 3888 3919 3514 -3398 -3366 -3128 3129 2751 2776 3655 4646 5005" />
    </vehicle>
    <vehicle id="car1203" type="car" depart="842.10" departLane="best" departSpeed="max">
        <route edges="-703 -422 -17 7 411 1468 1504 -3404 -3248" />
    </vehicle>
    <vehicle id="car1204" type="car" depart="842.80" departLane="best" departSpeed="max">
        <route edges="-305 -290 436 793 -807 -426 422 701 927 1111 2725" />
    </vehicle>
    <vehicle id="car1205" type="car" depart="843.50" departLane="best" departSpeed="max">
        <route edges="-5001 -4646 -3655 -2776 -2619 1942 -934 928 1485 -1502 -1468 -436 290 305" />
    </vehicle>
    <vehicle id="car1206" type="car" depart="844.20" departLane="best" departSpeed="max">
        <route edges="749 752 802 934 -1942 2619 2776 3655 3946 -3910" />
    </vehicle>
    <vehicle id="car1207" type="car" depart="844.90" departLane="best" departSpeed="max">
        <route edges="-3980 -3934 -1230 -984 -28 -22 -5 17 422 701 927 1095 1607 1610 2751 2776 3657 4203 -4647 4651 -5459 -5005 -4646" />
    </vehicle>
    <vehicle id="car1208" type="car" depart="845.60" departLane="best" departSpeed="max">
        <route edges="-28 40 -279 -154 299 2496 3514 -3398 -3366" />
    </vehicle>
    <vehicle id="car1209" type="car" depart="846.30" departLane="best" departSpeed="max">
        <route edges="1725 3508 3888 3919 3514 -3398 -3366 -3128 3129 2751 2776 3675 4206 5016 5484" />
    </vehicle>
    <vehicle id="car1210" type="car" depart="847.00" departLane="best" departSpeed="max">
        <route edges="1951 3248 3404 -1504 -1468 -411 -7 5 -280 -154" />
    </vehicle>
    <vehicle id="car1211" type="car" depart="847.70" departLane="best" departSpeed="max">
        <route edges="3899 -3890 -3512 3508 3888 3919 -2496 -412 426 -719" />
    </vehicle>
    <vehicle id="car1212" type="car" depart="848.40" departLane="best" departSpeed="max">
        <route edges="-2506 -2373 2367 -3404 -3248 -2483 2731 2889 3960 -4204" />
    </vehicle>
    <vehicle id="car1213" type="car" depart="849.10" departLane="best" departSpeed="max">
        <route edges="-4644 -1504 1502 2993" />
    </vehicle>
    <vehicle id="car1214" type="car" depart="849.80" departLane="best" departSpeed="max">
        <route edges="1607 -1472 -1105 -927 -701 -422 412 2496 -3919 3927 3971 4769 -4523" />
    </vehicle>
    <vehicle id="car1215" type="car" depart="850.50" departLane="best" departSpeed="max">
        <route edges="934 -1942 -1612 -1472 -1105 -927 -701 -422 -17 5 -280 782 1454 -1488" />
    </vehicle>
    <vehicle id="truck81" type="truck_truck" depart="850.50" departLane="best" departSpeed="max">
        <route edges="1488 -1454 -782 280 159 174 436 1468 1504 -3404" />
    </vehicle>
    <vehicle id="moto81" type="moto_motorcycle" depart="850.50" departLane="best" departSpeed="max">
        <route edges="-558 -307 -290 436 1468 1502 -1485 -928 934 -1942 2619 2776 3655 4646 5005 5459 -4651" />
    </vehicle>
    <vehicle id="car1216" type="car" depart="851.20" departLane="best" departSpeed="max">
        <route edges="-5 17 422 701 749 752 802 968 2483" />
    </vehicle>
    <vehicle id="car1217" type="car" depart="851.90" departLane="best" departSpeed="max">
        <route edges="-5484 -5016 -4206 -3675 -2776 -2619 -1612 -1472 -1105 -927 -701 -422 -17 5 22 40 3899 5228 5239" />
    </vehicle>
    <vehicle id="car1218" type="car" depart="852.60" departLane="best" departSpeed="max">
        <route edges="-2993 -1502 -1468 -411 -7 3 154 279 1733 2264 2500 -1230" />
    </vehicle>
    <vehicle id="car1219" type="car" depart="853.30" departLane="best" departSpeed="max">
        <route edges="3890 -3899 -40 -22 -5 17 426 807" />
    </vehicle>
    <vehicle id="car1220" type="car" depart="854.00" departLane="best" departSpeed="max">
        <route edges="-290 436 1468 1504 -3404 -3248 -2483 2731 2889 3960 -4204 4206 5016 5484" />
    </vehicle>
    <vehicle id="car1221" type="car" depart="854.70" departLane="best" departSpeed="max">
        <route edges="144 174 290 307 552 2373 2506 2745 3018 3540" />
    </vehicle>
    <vehicle id="car1222" type="car" depart="855.40" departLane="best" departSpeed="max">
        <route edges="-3899 -40 28 984 1230 3934 3982 5345" />
    </vehicle>
    <vehicle id="car1223" type="car" depart="856.10" departLane="best" departSpeed="max">
        <route edges="-1468 793 -807 -719 735 805 -928 934 -1942" />
    </vehicle>
    <vehicle id="car1224" type="car" depart="856.80" departLane="best" departSpeed="max">
        <route edges="4651 -5459 -5005 -4646 -3655 -2776 -2619 -1612 -1472 -1105 -927 -701 -422 -17 3 154 279 1733 2264" />
    </vehicle>
    <vehicle id="car1225" type="car" depart="857.50" departLane="best" departSpeed="max">
        <route edges="-290 436 1468 1504 -2367 2373 2510 4892 5352 5615" />
    </vehicle>
    <vehicle id="bus49" type="bus_bus" depart="857.50" departLane="best" departSpeed="max">
        <route edges="-3540 -3018 3008 3532 -4892 -2510 2506" />
    </vehicle>
    <vehicle id="car1226" type="car" depart="858.20" departLane="best" departSpeed="max">
        <route edges="3888 3919 -2496 -412 422 701 749 752 796 -735" />
    </vehicle>
    <vehicle id="car1227" type="car" depart="858.90" departLane="best" departSpeed="max">
        <route edges="-159 -5 7 411 1468 1504 -2367 2373 2510" />
    </vehicle>
    <vehicle id="car1228" type="car" depart="859.60" departLane="best" departSpeed="max">
        <route edges="-305 -290 436 793 -807 -426 412 2496 3514" />
    </vehicle>
    <vehicle id="car1229" type="car" depart="860.30" departLane="best" departSpeed="max">
        <route edges="-1488 -1449 -152 -3 5 22 28 984 1230 3934 3986" />
    </vehicle>
    <vehicle id="car1230" type="car" depart="861.00" departLane="best" departSpeed="max">
        <route edges="-3128 -2779 -2725 -1111 -927 -701 -422 -17 5 22 40 1733 2264 -4781 -4533 -3986 -3934" />
    </vehicle>
    <vehicle id="truck82" type="truck_truck" depart="861.00" departLane="best" departSpeed="max">
        <route edges="-3137 -1111 -927 749 752 802 968 2483" />
    </vehicle>
    <vehicle id="moto82" type="moto_motorcycle" depart="861.00" departLane="best" departSpeed="max">
        <route edges="411 -436 -174 -159 -280 279 3899 5228 5239" />
    </vehicle>
    <vehicle id="car1231" type="car" depart="861.70" departLane="best" departSpeed="max">
        <route edges="-3372 3366 3398 -3514 -2496 -299 154 279 1733 2264 -4781" />
    </vehicle>
    <vehicle id="car1232" type="car" depart="862.40" departLane="best" departSpeed="max">
        <route edges="422 703 735 805 1951 3248 3404 -1504" />
    </vehicle>
    <vehicle id="car1233" type="car" depart="863.10" departLane="best" departSpeed="max">
        <route edges="-928 934 -1942 2619 2776 3655 3946 3953 4647 -4203" />
    </vehicle>
    <vehicle id="car1234" type="car" depart="863.80" departLane="best" departSpeed="max">
        <route edges="-3971 -3927 -3888 -3508 -1725 -1454 -782 280 159" />
    </vehicle>
    <vehicle id="car1235" type="car" depart="864.50" departLane="best" departSpeed="max">
        <route edges="-5723 -5001 -4646 -3655 -2776 -2619 1942 -934 928 1485 -1502 -1468 -436 -174" />
    </vehicle>
    <vehicle id="car1236" type="car" depart="865.20" departLane="best" departSpeed="max">
        <route edges="-3967 -3927 3919 -2496 -299 154 279 1733 -2261 -30" />
    </vehicle>
    <vehicle id="car1237" type="car" depart="865.90" departLane="best" departSpeed="max">
        <route edges="-3508 3512 3890 -3899 -40 28 984 1230 3934 3982 5608" />
    </vehicle>
    <vehicle id="car1238" type="car" depart="866.60" departLane="best" departSpeed="max">
        <route edges="-5615 -5352 -4892 -2510 -2373 2367 -3404 -3248 -2483 2731 2889 3960 -4204 -3675 3657 3910" />
    </vehicle>
    <vehicle id="car1239" type="car" depart="867.30" departLane="best" departSpeed="max">
        <route edges="3404 -1504 -1468 793 -807 -426 412 2496 -3919 3927 3969 5224" />
    </vehicle>
    <vehicle id="car1240" type="car" depart="868.00" departLane="best" departSpeed="max">
        <route edges="928 1951 -2483 2731 2889 3960 -4204 4206 5016" />
    </vehicle>
    <vehicle id="car1241" type="car" depart="868.70" departLane="best" departSpeed="max">
        <route edges="-5493 -3392 -3128 3129 2751 2776 3655 4646 5001 5723" />
    </vehicle>
    <vehicle id="car1242" type="car" depart="869.40" departLane="best" departSpeed="max">
        <route edges="-558 -307 -290 -174 -159 -280 782 1454" />
    </vehicle>
    <vehicle id="car1243" type="car" depart="870.10" departLane="best" departSpeed="max">
        <route edges="-3137 -1111 -927 -701 -422 426 807 -793 -411 -7" />
    </vehicle>
    <vehicle id="car1244" type="car" depart="870.80" departLane="best" departSpeed="max">
        <route edges="-3540 -3018 3008 3538 -5611 5615" />
    </vehicle>
    <vehicle id="car1245" type="car" depart="871.50" departLane="best" departSpeed="max">
        <route edges="3128 3366 3398 -3514 -2496 -412 -17 5 22 30 2261 -1733" />
    </vehicle>
    <vehicle id="truck83" type="truck_truck" depart="871.50" departLane="best" departSpeed="max">
        <route edges="4523 -4769 -3971 -3927 3919 -2496 -412 426 807 -793 -436 290 307 552 2373 2506 2745" />
    </vehicle>
    <vehicle id="moto83" type="moto_motorcycle" depart="871.50" departLane="best" departSpeed="max">
        <route edges="4646 5005 5459 -4651 4647 -4203 -3657 3675 4204 -3960 -2889" />
    </vehicle>
    <vehicle id="car1246" type="car" depart="872.20" departLane="best" departSpeed="max">
        <route edges="934 2882 -2731 2483 3248 3404 -2367 -552 -307 305" />
    </vehicle>
    <vehicle id="car1247" type="car" depart="872.90" departLane="best" departSpeed="max">
        <route edges="3 154 279 -40 28 984" />
    </vehicle>
    <vehicle id="car1248" type="car" depart="873.60" departLane="best" departSpeed="max">
        <route edges="1472 1612 2619 2776 3657 4203 -4647 4651 -5459 -5005 -4646" />
    </vehicle>
    <vehicle id="car1249" type="car" depart="874.30" departLane="best" departSpeed="max">
        <route edges="3538 -5611 -5352 -4892 -2510 -2373 2367 -3404 -3248 -2483 2731 2889 3960 -4204 -3675 3655 4646 5001 5723" />
    </vehicle>
    <vehicle id="car1250" type="car" depart="875.00" departLane="best" departSpeed="max">
        <route edges="-3540 -3018 -2745 -2506 -2373 2367 -3404 -3248 -2483 2731 2889 3960 -4204 4206 5016 5488" />
    </vehicle>
    <vehicle id="bus50" type="bus_bus" depart="875.00" departLane="best" departSpeed="max">
        <route edges="-174 -144 411 1468 1502 -1485" />
    </vehicle>
    <vehicle id="car1251" type="car" depart="875.70" departLane="best" departSpeed="max">
        <route edges="3910 -3946 -3655 3675 4206 5016 5488" />
    </vehicle>
    <vehicle id="car1252" type="car" depart="876.40" departLane="best" departSpeed="max">
        <route edges="-3129 -2779 -2777 1472 1612 1942 -934 928 1485 -1502 1504 -2367 2373 2506 2745 3018 3540" />
    </vehicle>
    <vehicle id="car1253" type="car" depart="877.10" departLane="best" departSpeed="max">
        <route edges="3508 3888 3919 3514 -3398 -3366 -3128 3129 2751 2776 3675 4206" />
    </vehicle>
    <vehicle id="car1254" type="car" depart="877.80" departLane="best" departSpeed="max">
        <route edges="4892 -3532 -3008 -2745 -2506 -2373 2367 -1504 1502 -1485" />
    </vehicle>
    <vehicle id="car1255" type="car" depart="878.50" departLane="best" departSpeed="max">
        <route edges="22 40 -279 -154 299 2496 3514 -3398 -3366 3372 5852" />
    </vehicle>
    <vehicle id="car1256" type="car" depart="879.20" departLane="best" departSpeed="max">
        <route edges="-5847 -4203 -3657 -2776 -2619 1942 -934 928 1485 3402" />
    </vehicle>
    <vehicle id="car1257" type="car" depart="879.90" departLane="best" departSpeed="max">
        <route edges="-3372 -3128 3129 -1610 1612 1942 -934 928" />
    </vehicle>
    <vehicle id="car1258" type="car" depart="880.60" departLane="best" departSpeed="max">
        <route edges="-3982 -3934 -1230 -984 -28 40 -279 280" />
    </vehicle>
    <vehicle id="car1259" type="car" depart="881.30" departLane="best" departSpeed="max">
        <route edges="-2506 -2373 -552 -307 -290 -174 -159 -280 279 1733 2264 -4781 4785 -5345 -3982" />
    </vehicle>
    <vehicle id="car1260" type="car" depart="882.00" departLane="best" departSpeed="max">
        <route edges="-3540 -3018 -2745 -2506 -2373 -552 -307 305" />
    </vehicle>
    <vehicle id="truck84" type="truck_truck" depart="882.00" departLane="best" departSpeed="max">
        <route edges="3366 -3137 -1111 -927 -701 -422 412" />
    </vehicle>
    <vehicle id="moto84" type="moto_motorcycle" depart="882.00" departLane="best" departSpeed="max">
        <route edges="-5615 -5352 -4892 -2510 -2373 -552 -307 -290 -174 -159 -280 279 -40" />
    </vehicle>
    <vehicle id="car1261" type="car" depart="882.70" departLane="best" departSpeed="max">
        <route edges="-1095 1105 1472 1612 2619 2776 3655 4646 5001 5723" />
    </vehicle>
    <vehicle id="car1262" type="car" depart="883.40" departLane="best" departSpeed="max">
        <route edges="-3508 -1725 -1454 -782 280 159 174 436 1468 1504 -2367 -552 -307 -290" />
    </vehicle>
    <vehicle id="car1263" type="car" depart="884.10" departLane="best" departSpeed="max">
        <route edges="2496 3514 -3398 -3366 -3128 3129 2751 2776 3655 4646 5001 5723" />
    </vehicle>
    <vehicle id="car1264" type="car" depart="884.80" departLane="best" departSpeed="max">
        <route edges="3927 3971 4769 -4523 3919 -2496 -412 426 -719 -703" />
    </vehicle>
    <vehicle id="car1265" type="car" depart="885.50" departLane="best" departSpeed="max">
        <route edges="-1468 -436 290 307 552 2373 2506 2745 3018 3540" />
    </vehicle>
    <vehicle id="car1266" type="car" depart="886.20" departLane="best" departSpeed="max">
        <route edges="3934 3986 4533 4781 -2264 -1733 -279 -154 299 2496 3514 -3398 -3366 3392 5493" />
    </vehicle>
    <vehicle id="car1267" type="car" depart="886.90" departLane="best" departSpeed="max">
        <route edges="719 -426 422 701 927 1105" />
    </vehicle>
    <vehicle id="car1268" type="car" depart="887.60" departLane="best" departSpeed="max">
        <route edges="552 2367 -3404 -3248 -1951 1485" />
    </vehicle>
    <vehicle id="car1269" type="car" depart="888.30" departLane="best" departSpeed="max">
        <route edges="-2731 2483 3248 3404 -2367 2373 2506 2745 3008 3538 -5611 -5352" />
    </vehicle>
    <vehicle id="car1270" type="car" depart="889.00" departLane="best" departSpeed="max">
        <route edges="-2993 -1485 -805 -735 -703 701 927 1111 3137 -3366" />
    </vehicle>
    <vehicle id="car1271" type="car" depart="889.70" departLane="best" departSpeed="max">
        <route edges="7 411 793 -807 -426 412 2496 -3919 3927 3969 5224" />
    </vehicle>
    <vehicle id="car1272" type="car" depart="890.40" departLane="best" departSpeed="max">
        <route edges="719 -426 412 2496 -3919 3927 3967" />
    </vehicle>
    <vehicle id="car1273" type="car" depart="891.10" departLane="best" departSpeed="max">
        <route edges="-3128 -2779 -2725 -1111 -927 -701 -422 -17 5 -280 782" />
    </vehicle>
    <vehicle id="car1274" type="car" depart="891.80" departLane="best" departSpeed="max">
        <route edges="174 436 1468 1502 -1485 -928 934 -1942 2619 2776 3657 4203 5847" />
    </vehicle>
    <vehicle id="car1275" type="car" depart="892.50" departLane="best" departSpeed="max">
        <route edges="3248 -3402 -1485 -928 934 -1942 2619 2776 3675 4204 -3960" />
    </vehicle>
    <vehicle id="bus51" type="bus_bus" depart="892.50" departLane="best" departSpeed="max">
        <route edges="-5723 -5001 -4646 -3655 3675" />
    </vehicle>
    <vehicle id="truck85" type="truck_truck" depart="892.50" departLane="best" departSpeed="max">
        <route edges="-4769 -3971 -3927 3919 -2496 -299 154 279 1733 2264 2500" />
    </vehicle>
    <vehicle id="moto85" type="moto_motorcycle" depart="892.50" departLane="best" departSpeed="max">
        <route edges="-2619 -1612 1610 2751 2776 3657 4203 5847" />
    </vehicle>
    <vehicle id="car1276" type="car" depart="893.20" departLane="best" departSpeed="max">
        <route edges="-718 719 -426 412 2496 -3919 -3888 -3508" />
    </vehicle>
    <vehicle id="car1277" type="car" depart="893.90" departLane="best" departSpeed="max">
        <route edges="-3980 -3934 -1230 -984 -28 -22 -5 17 412" />
    </vehicle>
    <vehicle id="car1278" type="car" depart="894.60" departLane="best" departSpeed="max">
        <route edges="-2889 -2882 -1942 2619 2776 3655 3946 3953 4647" />
    </vehicle>
    <vehicle id="car1279" type="car" depart="895.30" departLane="best" departSpeed="max">
        <route edges="-4772 -4523 3919 -2496 -412 422 701 749 752 802 968" />
    </vehicle>
    <vehicle id="car1280" type="car" depart="896.00" departLane="best" departSpeed="max">
        <route edges="749 752 802 928 1485 -1502" />
    </vehicle>
    <vehicle id="car1281" type="car" depart="896.70" departLane="best" departSpeed="max">
        <route edges="-793 1468 1502 -1485 -928 934 -1942 2619 2776 3655 4646 5001 5723" />
    </vehicle>
    <vehicle id="car1282" type="car" depart="897.40" departLane="best" departSpeed="max">
        <route edges="752 802 934 -1942 2619 2776 3657 4203 -4647 -3953" />
    </vehicle>
    <vehicle id="car1283" type="car" depart="898.10" departLane="best" departSpeed="max">
        <route edges="-2993 -1485 -928 934 -1942 2619 2776 3655 3946 3953 4659" />
    </vehicle>
    <vehicle id="car1284" type="car" depart="898.80" departLane="best" departSpeed="max">
        <route edges="-3546 -3018 -2745 -2506 -2373 -552 -307 -290 436 -411 -7 17 426 807" />
    </vehicle>
    <vehicle id="car1285" type="car" depart="899.50" departLane="best" departSpeed="max">
        <route edges="-305 -290 -174 -159 22 28 984 1230 3934 3982 5608" />
    </vehicle>
    <vehicle id="car1286" type="car" depart="900.20" departLane="best" departSpeed="max">
        <route edges="-2500 -2264 -1733 -279 -154 299 2496 -3919 4523" />
    </vehicle>
    <vehicle id="car1287" type="car" depart="900.90" departLane="best" departSpeed="max">
        <route edges="1222 -30 28 984 1230 3934 3982 5608" />
    </vehicle>
    <vehicle id="car1288" type="car" depart="901.60" departLane="best" departSpeed="max">
        <route edges="-5352 -4892 -2510 -2373 2367 -3404 -3248 -2483 2731 2889 3960 -4204 -3675 3657 4203 -4647 4651 -5459 -5005 -4646" />
    </vehicle>
    <vehicle id="car1289" type="car" depart="902.30" departLane="best" departSpeed="max">
        <route edges="-3888 -3883 -1449 -152 -3 7 411 1468 1504 -3404 -3248 -1951" />
    </vehicle>
    <vehicle id="car1290" type="car" depart="903.00" departLane="best" departSpeed="max">
        <route edges="-3899 -40 -22 -5 17 422 701 749 752 802 968 2731 2889 3960 -4204 -3675 -2776" />
    </vehicle>
    <vehicle id="truck86" type="truck_truck" depart="903.00" departLane="best" departSpeed="max">
        <route edges="3404 -1504 -1468 -411 -7 3 154 279 1733 2264 -4781" />
    </vehicle>
    <vehicle id="moto86" type="moto_motorcycle" depart="903.00" departLane="best" departSpeed="max">
        <route edges="1485 -1502 -1468 -411 -7 3 154 279 1733 2264 2500" />
    </vehicle>
    <vehicle id="car1291" type="car" depart="903.70" departLane="best" departSpeed="max">
        <route edges="-1095 -927 -701 -422 -17 3 152 1449" />
    </vehicle>
    <vehicle id="car1292" type="car" depart="904.40" departLane="best" departSpeed="max">
        <route edges="2731 -2882 -934 928 -805 -735 -703 -422 -17 5 -280 782" />
    </vehicle>
    <vehicle id="car1293" type="car" depart="905.10" departLane="best" departSpeed="max">
        <route edges="422 701 749 752 802 934 2882" />
    </vehicle>
    <vehicle id="car1294" type="car" depart="905.80" departLane="best" departSpeed="max">
        <route edges="-4769 -3971 -3927 3919 3514 -3398 -3366 -3128 3129" />
    </vehicle>
    <vehicle id="car1295" type="car" depart="906.50" departLane="best" departSpeed="max">
        <route edges="-2731 -968 934 -1942 -1612 -1472 2777" />
    </vehicle>
    <vehicle id="car1296" type="car" depart="907.20" departLane="best" departSpeed="max">
        <route edges="3986 4533 4781 -2264 -1733 -279 -154 299 2496 -3919 3927 3967" />
    </vehicle>
    <vehicle id="car1297" type="car" depart="907.90" departLane="best" departSpeed="max">
        <route edges="-2264 -1733 -279 -154 -3 17 422 701 927 1095 1607 1610 2751 2776 3675 4206 5016 5488" />
    </vehicle>
    <vehicle id="car1298" type="car" depart="908.60" departLane="best" departSpeed="max">
        <route edges="-3971 -3927 3919 -2496 -412 426 807 -793 -411 -7" />
    </vehicle>
    <vehicle id="car1299" type="car" depart="909.30" departLane="best" departSpeed="max">
        <route edges="701 749 -718 -703 -422 -17 5 22 28 984 1230 -2500 -2264" />
    </vehicle>
    <vehicle id="car1300" type="car" depart="910.00" departLane="best" departSpeed="max">
        <route edges="-305 -290 436 793 -807 -426 422 701 927 1111" />
    </vehicle>
    <vehicle id="bus52" type="bus_bus" depart="910.00" departLane="best" departSpeed="max">
        <route edges="-5608 -3982 -3934 -1230 -984 -28 -22 -5 17 422 701 927 1095 1607 1610 2751 2776 3655 4646 5001 5723" />
    </vehicle>
    <vehicle id="car1301" type="car" depart="910.70" departLane="best" departSpeed="max">
        <route edges="2731 -2882 -1942 -1612 -1472 2777 2779 3129" />
    </vehicle>
    <vehicle id="car1302" type="car" depart="911.40" departLane="best" departSpeed="max">
        <route edges="4647 -4203 -3657 3675 4204 -3960 -2889 -2731 2483 3248 3404 -2367 2373 2506 2745 3008 3532 -4892 -2510" />
    </vehicle>
    <vehicle id="car1303" type="car" depart="912.10" departLane="best" departSpeed="max">
        <route edges="-735 718 752 802 934 -1942 2619 2776 3675" />
    </vehicle>
    <vehicle id="car1304" type="car" depart="912.80" departLane="best" departSpeed="max">
        <route edges="-5493 -3392 3366 3398 -3514 -2496 -299 154 782 1454 -1488" />
    </vehicle>
    <vehicle id="car1305" type="car" depart="913.50" departLane="best" departSpeed="max">
        <route edges="5611 -3538 -3008 -2745 -2506 -2373 -552 -307 -290 436 793 -807 -426 412 2496 3514 -3398" />
    </vehicle>
    <vehicle id="truck87" type="truck_truck" depart="913.50" departLane="best" departSpeed="max">
        <route edges="-3398 -3366 -3128 3129 2751 2776 3675 4206 5016 5488" />
    </vehicle>
    <vehicle id="moto87" type="moto_motorcycle" depart="913.50" departLane="best" departSpeed="max">
        <route edges="3 299 2496 3514 -3398 -3366 3392 5493" />
    </vehicle>
    <vehicle id="car1306" type="car" depart="914.20" departLane="best" departSpeed="max">
        <route edges="436 793 -807 -426 412 2496 3514 -3398 -3366" />
    </vehicle>
    <vehicle id="car1307" type="car" depart="914.90" departLane="best" departSpeed="max">
        <route edges="-2731 2483 3248 3404 -1504 -1468 -411 -7 3 152 1449 3883 -3508 3512 3890 -3899" />
    </vehicle>
    <vehicle id="car1308" type="car" depart="915.60" departLane="best" departSpeed="max">
        <route edges="-3392 -3128 3129 2751 2776 3675 4206" />
    </vehicle>
    <vehicle id="car1309" type="car" depart="916.30" departLane="best" departSpeed="max">
        <route edges="2506 2745 3008 3532 -4892 -2510 -2373 2367 -3404 -3248 -2483 2731 2889 3960 -4204 -3675 3657 3910 3953 4647" />
    </vehicle>
    <vehicle id="car1310" type="car" depart="917.00" departLane="best" departSpeed="max">
        <route edges="-3927 -3888 -3508 3512 3890 -3899 -40 28 984 1230 3934 3982 5345 -4785" />
    </vehicle>
    <vehicle id="car1311" type="car" depart="917.70" departLane="best" departSpeed="max">
        <route edges="-3546 -3018 -2745 -2506 -2373 2367 -1504 1502 -1485 -928 934 -1942 2619 -2751 -1610" />
    </vehicle>
    <vehicle id="car1312" type="car" depart="918.40" departLane="best" departSpeed="max">
        <route edges="-5852 -3372 -3128 3129 2751 2776 3675 4206 5016 5488" />
    </vehicle>
    <vehicle id="car1313" type="car" depart="919.10" departLane="best" departSpeed="max">
        <route edges="-3008 -2745 -2506 -2373 2367 -3404 -3248 -2483 2731 -2882 -934" />
    </vehicle>
    <vehicle id="car1314" type="car" depart="919.80" departLane="best" departSpeed="max">
        <route edges="1488 -1454 -782 280 159 174 290 307 552 2373 2506 2745 3018 3546" />
    </vehicle>
    <vehicle id="car1315" type="car" depart="920.50" departLane="best" departSpeed="max">
        <route edges="-3508 -1725 -1454 -782 280 -5 17 422 701 927 1095 1607 -1472" />
    </vehicle>
    <vehicle id="car1316" type="car" depart="921.20" departLane="best" departSpeed="max">
        <route edges="-307 -290 436 1468 1502 -1485 -928 934 -1942 2619 2776 3657 4203 -4647 4651 -5459 -5005" />
    </vehicle>
    <vehicle id="car1317" type="car" depart="921.90" departLane="best" departSpeed="max">
        <route edges="-2483 2731 2889 3960 -4204 4206 5016 5488" />
    </vehicle>
    <vehicle id="car1318" type="car" depart="922.60" departLane="best" departSpeed="max">
        <route edges="-3980 -3934 -1230 -984 -28 -22 -5 17 422 703 735 805 1485" />
    </vehicle>
    <vehicle id="car1319" type="car" depart="923.30" departLane="best" departSpeed="max">
        <route edges="-5493 -3392 3366 3398 -3514 -3919 3927 3969" />
    </vehicle>
    <vehicle id="car1320" type="car" depart="924.00" departLane="best" departSpeed="max">
        <route edges="-2506 -2373 2367 -1504 1502 -1485 -928 934 -1942 -1612 1610 -3129 3128" />
    </vehicle>
    <vehicle id="truck88" type="truck_truck" depart="924.00" departLane="best" departSpeed="max">
        <route edges="-5493 -3392 -3128 3129 2751 2776 3655 3946 3953" />
    </vehicle>
    <vehicle id="moto88" type="moto_motorcycle" depart="924.00" departLane="best" departSpeed="max">
        <route edges="-5484 -5016 -4206 -3675 -2776" />
    </vehicle>
    <vehicle id="car1321" type="car" depart="924.70" departLane="best" departSpeed="max">
        <route edges="-3366 -3128 -2779 -2725 -1111 -927 -701 -422 -17 5 22 28 984 1230 3934 3982 5608" />
    </vehicle>
    <vehicle id="car1322" type="car" depart="925.40" departLane="best" departSpeed="max">
        <route edges="-4659 -3953 -3946 -3655 -2776 -2619 1942 -934 928 1485 -1502 -1468 -436 290 307 552 2367" />
    </vehicle>
    <vehicle id="car1323" type="car" depart="926.10" departLane="best" departSpeed="max">
        <route edges="-3919 -3888 -3883 -1449 -152 -3 17 422 701 927 1095 1607 1612 2619" />
    </vehicle>
    <vehicle id="car1324" type="car" depart="926.80" departLane="best" departSpeed="max">
        <route edges="-3546 -3018 -2745 -2506 -2373 2367 -3404 -3248 -2483 2731 2889 3960 -4204 -3675 3657 4203 -4647" />
    </vehicle>
    <vehicle id="car1325" type="car" depart="927.50" departLane="best" departSpeed="max">
        <route edges="-174 -159 -280 -154 299 2496 -3919 4523 4772" />
    </vehicle>
    <vehicle id="bus53" type="bus_bus" depart="927.50" departLane="best" departSpeed="max">
        <route edges="3971 4769 -4523 3919 -2496 -412 422 701" />
    </vehicle>
    <vehicle id="car1326" type="car" depart="928.20" departLane="best" departSpeed="max">
        <route edges="1504 -3404 -3402 -1502 -1468 -411 -7 3 152 1449 3883 3888 3919 -2496" />
    </vehicle>
    <vehicle id="car1327" type="car" depart="928.90" departLane="best" departSpeed="max">
        <route edges="-4644 -1504 -1468 -436 290 307" />
    </vehicle>
    <vehicle id="car1328" type="car" depart="929.60" departLane="best" departSpeed="max">
        <route edges="782 -972 -152 -3 7 411 1468 1504 -2367 2373 2506 2745 3018 3540" />
    </vehicle>
    <vehicle id="car1329" type="car" depart="930.30" departLane="best" departSpeed="max">
        <route edges="-5847 -4203 -3657 3675 4206 5016 5488" />
    </vehicle>
    <vehicle id="car1330" type="car" depart="931.00" departLane="best" departSpeed="max">
        <route edges="-5615 -5352 -4892 -2510 -2373 -552 558" />
    </vehicle>
    <vehicle id="car1331" type="car" depart="931.70" departLane="best" departSpeed="max">
        <route edges="-5488 -5016 -4206 -3675 -2776 -2619 -1612 -1472 -1105 -927 -701 -422 -17 5 22 28 984 1230 3934 3982 5608" />
    </vehicle>
    <vehicle id="car1332" type="car" depart="932.40" departLane="best" departSpeed="max">
        <route edges="-5488 -5016 -4206 4204 -3960 -2889 -2731 2483 3248 3404 -2367 2373 2510 4892 -3532 -3008 -2745 -2506 -2373" />
    </vehicle>
    <vehicle id="car1333" type="car" depart="933.10" departLane="best" departSpeed="max">
        <route edges="4651 -5459 -5005 -4646 -3655 -2776 -2619 1942 -934 928 1485 -1502 1504 4644" />
    </vehicle>
    <vehicle id="car1334" type="car" depart="933.80" departLane="best" departSpeed="max">
        <route edges="-558 552 2373 2510 4892 5352 5615" />
    </vehicle>
    <vehicle id="car1335" type="car" depart="934.50" departLane="best" departSpeed="max">
        <route edges="3402 3404 -1504 -1468 -411 -7 5 22 28 984 1230 3934 3980" />
    </vehicle>
    <vehicle id="truck89" type="truck_truck" depart="934.50" departLane="best" departSpeed="max">
        <route edges="-3128 -2779 -2725 -1111 -927 -701 -422 -17 5 -280 -154" />
    </vehicle>
    <vehicle id="moto89" type="moto_motorcycle" depart="934.50" departLane="best" departSpeed="max">
        <route edges="4651 -5459 -5005 -4646 -3655 -2776 -2619 1942 -934 928 1485 2993" />
    </vehicle>
    <vehicle id="car1336" type="car" depart="935.20" departLane="best" departSpeed="max">
        <route edges="-928 -802 -752 -749 -701 -422 -17 5 22 30 -1222 -984 -28" />
    </vehicle>
    <vehicle id="car1337" type="car" depart="935.90" departLane="best" departSpeed="max">
        <route edges="2889 3960 -4204 -3675 -2776 -2751 -3129 3128 3366 3398 -3514 -3919 -3888 -3508" />
    </vehicle>
    <vehicle id="car1338" type="car" depart="936.60" departLane="best" departSpeed="max">
        <route edges="927 1095 1607 1612 1942 -934 928 1485 -1502 -1468 793" />
    </vehicle>
    <vehicle id="car1339" type="car" depart="937.30" departLane="best" departSpeed="max">
        <route edges="3512 3890 -3899 -40 -22 -5 17 422 701 927 1095 1607 1610 2751 2776 3675 4204 -3960 -2889" />
    </vehicle>
    <vehicle id="car1340" type="car" depart="938.00" departLane="best" departSpeed="max">
        <route edges="-5224 -3969 -3927 3919 -2496 -412 422 701 749 752 802 928" />
    </vehicle>
    <vehicle id="car1341" type="car" depart="938.70" departLane="best" departSpeed="max">
        <route edges="-5239 -4775 -3892 -3512 3508 -3883 -1449 972" />
    </vehicle>
    <vehicle id="car1342" type="car" depart="939.40" departLane="best" departSpeed="max">
        <route edges="-972 -152 -3 17 422 701 927 1095 1607 1610 2751 2776 3675 4206 5016 5484" />
    </vehicle>
    <vehicle id="car1343" type="car" depart="940.10" departLane="best" departSpeed="max">
        <route edges="-3899 -40 -22 -5 17 422 701 927 1095 1607 1610 2751 2776 3655 4646 5001 5723" />
    </vehicle>
    <vehicle id="car1344" type="car" depart="940.80" departLane="best" departSpeed="max">
        <route edges="4892 -3532 -3008 -2745 -2506 -2373 2367 -3404 -3248 -1951" />
    </vehicle>
    <vehicle id="car1345" type="car" depart="941.50" departLane="best" departSpeed="max">
        <route edges="-4772 -4523 3919 -2496 -412 422 703 735 805 1485" />
    </vehicle>
    <vehicle id="car1346" type="car" depart="942.20" departLane="best" departSpeed="max">
        <route edges="-4204 -3675 -2776 -2619 -1612 -1472 -1105 -927 -701 -422 -17 5 22 40 3899 5228 -4775" />
    </vehicle>
    <vehicle id="car1347" type="car" depart="942.90" departLane="best" departSpeed="max">
        <route edges="-5484 -5016 -4206 4204 -3960 -2889 -2731 2483 3248 3404 -2367 -552 558" />
    </vehicle>
    <vehicle id="car1348" type="car" depart="943.60" departLane="best" departSpeed="max">
        <route edges="3248 3404 -1504 -1468 -411 -7 3 152 1449 3883 -3508 3512 3892" />
    </vehicle>
    <vehicle id="car1349" type="car" depart="944.30" departLane="best" departSpeed="max">
        <route edges="-5611 -5352 -4892 -2510 -2373 -552 -307 -290 436 793 -807 -426 422 701 927 1095 1607 1612" />
    </vehicle>
    <vehicle id="car1350" type="car" depart="945.00" departLane="best" departSpeed="max">
        <route edges="-5224 -3969 -3927 3919 3514 -3398 -3366 -3128" />
    </vehicle>
    <vehicle id="bus54" type="bus_bus" depart="945.00" departLane="best" departSpeed="max">
        <route edges="-7 3 154 279 1733 2264 -4781 -4533" />
    </vehicle>
    <vehicle id="truck90" type="truck_truck" depart="945.00" departLane="best" departSpeed="max">
        <route edges="-3540 -3018 -2745 -2506 -2373 -552 -307 -290 436 -411 144 174" />
    </vehicle>
    <vehicle id="moto90" type="moto_motorcycle" depart="945.00" departLane="best" departSpeed="max">
        <route edges="-5224 -3969 -3927 -3888 -3883" />
    </vehicle>
    <vehicle id="car1351" type="car" depart="945.70" departLane="best" departSpeed="max">
        <route edges="-718 719 -426 412 2496 -3919 4523 4772" />
    </vehicle>
    <vehicle id="car1352" type="car" depart="946.40" departLane="best" departSpeed="max">
        <route edges="5479 -5721 -5001 -4646 -3655 3657 4203 5847" />
    </vehicle>
    <vehicle id="car1353" type="car" depart="947.10" departLane="best" departSpeed="max">
        <route edges="-5847 -4203 -3657 3675 4204 -3960 -2889 -2731" />
    </vehicle>
    <vehicle id="car1354" type="car" depart="947.80" departLane="best" departSpeed="max">
        <route edges="-3967 -3927 3919 -2496 -412 426 807 -793 -436 290 305" />
    </vehicle>
    <vehicle id="car1355" type="car" depart="948.50" departLane="best" departSpeed="max">
        <route edges="-4644 -1504 -1468 -411 -7 3 154" />
    </vehicle>
    <vehicle id="car1356" type="car" depart="949.20" departLane="best" departSpeed="max">
        <route edges="-4772 -4523 3919 -2496 -299 154 279" />
    </vehicle>
    <vehicle id="car1357" type="car" depart="949.90" departLane="best" departSpeed="max">
        <route edges="-802 -752 -749 -701 -422 -17 5 -280 782 -972 -152" />
    </vehicle>
    <vehicle id="car1358" type="car" depart="950.60" departLane="best" departSpeed="max">
        <route edges="-802 796 805 -928 934 -1942 2619 2776 3657 4203" />
    </vehicle>
    <vehicle id="car1359" type="car" depart="951.30" departLane="best" departSpeed="max">
        <route edges="-152 -3 5 22 28 984 1230 3934 3982 5608" />
    </vehicle>
    <vehicle id="car1360" type="car" depart="952.00" departLane="best" departSpeed="max">
        <route edges="-422 -17 5 -280 279 -40" />
    </vehicle>
    <vehicle id="car1361" type="car" depart="952.70" departLane="best" departSpeed="max">
        <route edges="2779 3129 2751 2776 3655 4646 5001 5723" />
    </vehicle>
    <vehicle id="car1362" type="car" depart="953.40" departLane="best" departSpeed="max">
        <route edges="4646 5005 5479 -5721 -5001 -4646 -3655 -2776 -2619 -1612 -1472 -1105 -927 -701 -422 -17 3 152 1449 1488 -1454" />
    </vehicle>
    <vehicle id="car1363" type="car" depart="954.10" departLane="best" departSpeed="max">
        <route edges="3655 3946 -3910 -3657 3675 4204 -3960 -2889 -2731 2483 3248 3404 -2367 2373 2506 2745 3008 3538 -5611 -5352" />
    </vehicle>
    <vehicle id="car1364" type="car" depart="954.80" departLane="best" departSpeed="max">
        <route edges="-3967 -3927 -3888 -3508 -1725 -1454 -782 280" />
    </vehicle>
    <vehicle id="car1365" type="car" depart="955.50" departLane="best" departSpeed="max">
        <route edges="1942 -934 -802 -752 -749 927 1105 2777 -2725" />
    </vehicle>
    <vehicle id="truck91" type="truck_truck" depart="955.50" departLane="best" departSpeed="max">
        <route edges="-1502 -1468 793 -807 -426 412 2496 -3919 4523 -4769" />
    </vehicle>
    <vehicle id="moto91" type="moto_motorcycle" depart="955.50" departLane="best" departSpeed="max">
        <route edges="-5608 -3982 -3934 -1230 -984 -28 -22 159 174 290 307 558" />
    </vehicle>
    <vehicle id="car1366" type="car" depart="956.20" departLane="best" departSpeed="max">
        <route edges="796 -735 -703 -422 -17 5 -280 279 1733 2264" />
    </vehicle>
    <vehicle id="car1367" type="car" depart="956.90" departLane="best" departSpeed="max">
        <route edges="3883 3888 3919 3514 -3398 -3366 -3128 3129 2751 2776 3657 4203 -4647" />
    </vehicle>
    <vehicle id="car1368" type="car" depart="957.60" departLane="best" departSpeed="max">
        <route edges="-5224 -3969 -3927 3919 -2496 -412 422 701 749 752 802 968 2731 2889 3960" />
    </vehicle>
    <vehicle id="car1369" type="car" depart="958.30" departLane="best" departSpeed="max">
        <route edges="-3372 3366 3398 -3514 -3919" />
    </vehicle>
    <vehicle id="car1370" type="car" depart="959.00" departLane="best" departSpeed="max">
        <route edges="3675 4204 -3960 -2889 -2882 -1942 2619 2776 3655 3946 3953 4659" />
    </vehicle>
    <vehicle id="car1371" type="car" depart="959.70" departLane="best" departSpeed="max">
        <route edges="3657 3910 -3946 -3655 -2776 -2619 1942 -934 928 1485 2993" />
    </vehicle>
    <vehicle id="car1372" type="car" depart="960.40" departLane="best" departSpeed="max">
        <route edges="-558 -307 -290 -174 -159 -280 -154 -3" />
    </vehicle>
    <vehicle id="car1373" type="car" depart="961.10" departLane="best" departSpeed="max">
        <route edges="3953 4647 -4203 -3657 -2776 -2619 -1612 -1472 -1105 -927 -701 -422 -17 5 22 28 984 1230 3934 3982 5608" />
    </vehicle>
    <vehicle id="car1374" type="car" depart="961.80" departLane="best" departSpeed="max">
        <route edges="-1488 -1449 -152 -3 7 411 1468 1504 -3404 -3248 -2483 2731 2889 3960 -4204 -3675" />
    </vehicle>
    <vehicle id="car1375" type="car" depart="962.50" departLane="best" departSpeed="max">
        <route edges="3892 4775 -5228 -3899 -40 -22 -5 17 422 701 927 1095 1607 1610 2751 2776 3675 4206 5016 5488" />
    </vehicle>
    <vehicle id="bus55" type="bus_bus" depart="962.50" departLane="best" departSpeed="max">
        <route edges="-290 -174 -159 -280 782 1454 1725 3512 3892 4775" />
    </vehicle>
    <vehicle id="car1376" type="car" depart="963.20" departLane="best" departSpeed="max">
        <route edges="-3888 -3508 3512 3890 -3899 1733 2264 2500" />
    </vehicle>
    <vehicle id="car1377" type="car" depart="963.90" departLane="best" departSpeed="max">
        <route edges="-3953 -3910 -3657 3675 4206 5016 5484" />
    </vehicle>
    <vehicle id="car1378" type="car" depart="964.60" departLane="best" departSpeed="max">
        <route edges="-558 -307 -290 436 793 -807 -426 412 2496 -3919 3927" />
    </vehicle>
    <vehicle id="car1379" type="car" depart="965.30" departLane="best" departSpeed="max">
        <route edges="-2882 -934 928 -805 -735 -703 -422 -17 5 -280 782 1454 -1488" />
    </vehicle>
    <vehicle id="car1380" type="car" depart="966.00" departLane="best" departSpeed="max">
        <route edges="-4659 4647 -4203 -3657 3675 4204 -3960 -2889 -2731 2483 3248 3404 -2367 2373 2506 2745 3018 3540" />
    </vehicle>
    <vehicle id="truck92" type="truck_truck" depart="966.00" departLane="best" departSpeed="max">
        <route edges="5611 -3538 -3008 -2745 -2506 -2373 2367 -1504 1502 -1485 1951" />
    </vehicle>
    <vehicle id="moto92" type="moto_motorcycle" depart="966.00" departLane="best" departSpeed="max">
        <route edges="5345 -4785 4781 -2264 -1733 -279 280 159 174 290 307 552 2373 2510 4892 -3532 -3008" />
    </vehicle>
    <vehicle id="car1381" type="car" depart="966.70" departLane="best" departSpeed="max">
        <route edges="-3129 -2779 -2725 -1111 -927 -701 -422 426 807 -793 -436 290 307 558" />
    </vehicle>
    <vehicle id="car1382" type="car" depart="967.40" departLane="best" departSpeed="max">
        <route edges="-305 307 552 2373 2510 4892 5352 5615" />
    </vehicle>
    <vehicle id="car1383" type="car" depart="968.10" departLane="best" departSpeed="max">
        <route edges="28 984 1222 -30 -22 -5 17 412" />
    </vehicle>
    <vehicle id="car1384" type="car" depart="968.80" departLane="best" departSpeed="max">
        <route edges="-305 -290 -174 -159 -280 782 1454 1725 3512" />
    </vehicle>
    <vehicle id="car1385" type="car" depart="969.50" departLane="best" departSpeed="max">
        <route edges="749 -718 -703 701 927 1111 2725 2779 3128 3392 5493" />
    </vehicle>
    <vehicle id="car1386" type="car" depart="970.20" departLane="best" departSpeed="max">
        <route edges="1449 1488 -1454 -782 279 1733 2264 -4781 -4533 -3986 3980" />
    </vehicle>
    <vehicle id="car1387" type="car" depart="970.90" departLane="best" departSpeed="max">
        <route edges="-3934 -1230 -984 -28 -22 -5 3 154" />
    </vehicle>
    <vehicle id="car1388" type="car" depart="971.60" departLane="best" departSpeed="max">
        <route edges="-1454 -782 280 -5 17 422 701 927 1095 1607 1610 2751 2776 3675 4206 5016" />
    </vehicle>
    <vehicle id="car1389" type="car" depart="972.30" departLane="best" departSpeed="max">
        <route edges="4785 -5345 -3982 -3934 -1230 -984 -28 40 3899 -3890 -3512 3508 3888 3927 3967" />
    </vehicle>
    <vehicle id="car1390" type="car" depart="973.00" departLane="best" departSpeed="max">
        <route edges="-782 280 22 30 -1222" />
    </vehicle>
    <vehicle id="car1391" type="car" depart="973.70" departLane="best" departSpeed="max">
        <route edges="-3980 -3934 -1230 -984 -28 -22 -5 17 422 701 749 752" />
    </vehicle>
    <vehicle id="car1392" type="car" depart="974.40" departLane="best" departSpeed="max">
        <route edges="1230 -2500 -2264 -1733 -279 -154 -3 17" />
    </vehicle>
    <vehicle id="car1393" type="car" depart="975.10" departLane="best" departSpeed="max">
        <route edges="-4659 -3953 -3946 -3655 -2776 -2619 1942 -934 928 -805" />
    </vehicle>
    <vehicle id="car1394" type="car" depart="975.80" departLane="best" departSpeed="max">
        <route edges="-3890 -3512 3508 3888 3919 3514 -3398 -3137 2725" />
    </vehicle>
    <vehicle id="car1395" type="car" depart="976.50" departLane="best" departSpeed="max">
        <route edges="1607 1610 2751 2776 3675 4206 5016 5484" />
    </vehicle>
    <vehicle id="truck93" type="truck_truck" depart="976.50" departLane="best" departSpeed="max">
        <route edges="-1105 -927 -701 -422 -17 5 22 40 3899 5228 5239" />
    </vehicle>
    <vehicle id="moto93" type="moto_motorcycle" depart="976.50" departLane="best" departSpeed="max">
        <route edges="-28 -22 -5 17 422 701 749 752 802 934" />
    </vehicle>
    <vehicle id="car1396" type="car" depart="977.20" departLane="best" departSpeed="max">
        <route edges="-4781 -4533 -3986 -3934 -1230 -984 -28 -22 159 174 290 307 552 2373 2510 4892 -3532 -3008 -2745" />
    </vehicle>
    <vehicle id="car1397" type="car" depart="977.90" departLane="best" departSpeed="max">
        <route edges="-5608 -3982 -3934 -1230 -984 -28 40 3899 -3890 -3512 3508 3888 3927 3971" />
    </vehicle>
    <vehicle id="car1398" type="car" depart="978.60" departLane="best" departSpeed="max">
        <route edges="3927 3971 4769 -4523 3919 -2496 -412 422 701 927 1105" />
    </vehicle>
    <vehicle id="car1399" type="car" depart="979.30" departLane="best" departSpeed="max">
        <route edges="1449 3883 3888 3919 3514 -3398 -3366 -3128 3129 2751 2776 3655" />
    </vehicle>
    <vehicle id="car1400" type="car" depart="980.00" departLane="best" departSpeed="max">
        <route edges="-3980 -3934 -1230 -984 -28 -22 -5 17 422 701 749 752 802 968 2731 2889 3960 -4204 -3675 -2776" />
    </vehicle>
    <vehicle id="bus56" type="bus_bus" depart="980.00" departLane="best" departSpeed="max">
        <route edges="-3018 -2745 -2506 -2373 -552 -307 -290 436 793 -807 -426 412 2496 3514 -3398 -3137 -1111" />
    </vehicle>
    <vehicle id="car1401" type="car" depart="980.70" departLane="best" departSpeed="max">
        <route edges="1222 -30 -22 159 174 290 307 552" />
    </vehicle>
    <vehicle id="car1402" type="car" depart="981.40" departLane="best" departSpeed="max">
        <route edges="-3910 -3657 -2776 -2619 -1612 -1472 -1105 -927 -701 -422 -17 5 22 28 984 1230 3934 3986 4533" />
    </vehicle>
    <vehicle id="car1403" type="car" depart="982.10" departLane="best" departSpeed="max">
        <route edges="4523 -4769 -3971 -3927 3919 -2496 -299 154 279 1733 2264 -4781 4785 -5345" />
    </vehicle>
    <vehicle id="car1404" type="car" depart="982.80" departLane="best" departSpeed="max">
        <route edges="4647 -4203 -3657 -2776 -2619 -1612 -1472 -1105 -927 -701 -422 -17 5 22 40 3899 5228 5239" />
    </vehicle>
    <vehicle id="car1405" type="car" depart="983.50" departLane="best" departSpeed="max">
        <route edges="3404 -2367 2373 2506 2745 3018 3546" />
    </vehicle>
    <vehicle id="car1406" type="car" depart="984.20" departLane="best" departSpeed="max">
        <route edges="1488 -1454 -782 280 22 28 984 1230 3934 3986" />
    </vehicle>
    <vehicle id="car1407" type="car" depart="984.90" departLane="best" departSpeed="max">
        <route edges="2506 2745 3008 3532 -4892 -2510 -2373 -552 -307 -290 436 793 -807 -426 412 2496 -3919 3927 3967" />
    </vehicle>
    <vehicle id="car1408" type="car" depart="985.60" departLane="best" departSpeed="max">
        <route edges="984 1222 -30 -22 -5 17 412 2496 -3919 3927 3971 4769 -4523" />
    </vehicle>
    <vehicle id="car1409" type="car" depart="986.30" departLane="best" departSpeed="max">
        <route edges="-5224 -3969 -3927 -3888 -3883 -1449 972 1454" />
    </vehicle>
    <vehicle id="car1410" type="car" depart="987.00" departLane="best" departSpeed="max">
        <route edges="-1504 -1468 793 -807 -426 412 2496 -3919 4523" />
    </vehicle>
    <vehicle id="truck94" type="truck_truck" depart="987.00" departLane="best" departSpeed="max">
        <route edges="-3980 -3934 -1230 -984 -28 -22 -5 3 152 1449 3883 -3508" />
    </vehicle>
    <vehicle id="moto94" type="moto_motorcycle" depart="987.00" departLane="best" departSpeed="max">
        <route edges="-5611 -5352 -4892 -2510 -2373 -552 -307 -290 436 793 -807 -426 412 2496 -3919 3927" />
    </vehicle>
    <vehicle id="car1411" type="car" depart="987.70" departLane="best" departSpeed="max">
        <route edges="-5852 -3372 -3128 3129 2751 2776 3655 3946 -3910 -3657" />
    </vehicle>
    <vehicle id="car1412" type="car" depart="988.40" departLane="best" departSpeed="max">
        <route edges="2619 2776 3657 4203 -4647 -3953" />
    </vehicle>
    <vehicle id="car1413" type="car" depart="989.10" departLane="best" departSpeed="max">
        <route edges="-5615 -5352 -4892 -2510 -2373 -552 -307 -290 436 793 -807 -426 412 2496 -3919 3927 3969 5224" />
    </vehicle>
    <vehicle id="car1414" type="car" depart="989.80" departLane="best" departSpeed="max">
        <route edges="4775 -5228 -3899 -40 28 984 1230 3934 3980" />
    </vehicle>
    <vehicle id="car1415" type="car" depart="990.50" departLane="best" departSpeed="max">
        <route edges="-558 552 2367 -3404 -3248 -2483 2731 2889 3960 -4204 4206 5016 5488" />
    </vehicle>
    <vehicle id="car1416" type="car" depart="991.20" departLane="best" departSpeed="max">
        <route edges="3919 -2496 -412 426 807 -793 -436 290 307 558" />
    </vehicle>
    <vehicle id="car1417" type="car" depart="991.90" departLane="best" departSpeed="max">
        <route edges="-3248 -2483 -968 934 -1942 -1612 -1472 2777 -2725" />
    </vehicle>
    <vehicle id="car1418" type="car" depart="992.60" departLane="best" departSpeed="max">
        <route edges="-2889 -2731 2483 3248 3404 -1504 -1468 -436" />
    </vehicle>
    <vehicle id="car1419" type="car" depart="993.30" departLane="best" departSpeed="max">
        <route edges="-3248 -1951 -805 -735 -703 -422 -17 5 22 28 984 1230 3934 3982" />
    </vehicle>
    <vehicle id="car1420" type="car" depart="994.00" departLane="best" departSpeed="max">
        <route edges="-436 290 307 552 2373 2510 4892 -3532 -3008 -2745 -2506" />
    </vehicle>
    <vehicle id="car1421" type="car" depart="994.70" departLane="best" departSpeed="max">
        <route edges="-4644 -3404 -3248 -2483 2731 2889 3960 -4204 -3675 3657 3910 3953 4659" />
    </vehicle>
    <vehicle id="car1422" type="car" depart="995.40" departLane="best" departSpeed="max">
        <route edges="-3980 -3934 -1230 -984 -28 40 3899 -3890 -3512 3508 3888 3927 3969 5224" />
    </vehicle>
    <vehicle id="car1423" type="car" depart="996.10" departLane="best" departSpeed="max">
        <route edges="-422 412 2496 -3919 3927 3971 4769 -4523" />
    </vehicle>
    <vehicle id="car1424" type="car" depart="996.80" departLane="best" departSpeed="max">
        <route edges="-3971 -3927 3919 3514 -3398 -3366 3392 5493" />
    </vehicle>
    <vehicle id="car1425" type="car" depart="997.50" departLane="best" departSpeed="max">
        <route edges="-5488 -5016 -4206 4204 -3960 -2889 -2731 2483 3248 3404 -2367 -552 558" />
    </vehicle>
    <vehicle id="bus57" type="bus_bus" depart="997.50" departLane="best" departSpeed="max">
        <route edges="22 40 -279 -154 -3 7 411 1468 1504 -3404 -3248 -2483 2731 -2882" />
    </vehicle>
    <vehicle id="truck95" type="truck_truck" depart="997.50" departLane="best" departSpeed="max">
        <route edges="1111 3137 3398 -3514 -3919 3927 3971" />
    </vehicle>
    <vehicle id="moto95" type="moto_motorcycle" depart="997.50" departLane="best" departSpeed="max">
        <route edges="1942 -934 928 -805 -735 -703 -422 -17 5 159" />
    </vehicle>
    <vehicle id="car1426" type="car" depart="998.20" departLane="best" departSpeed="max">
        <route edges="-701 -422 412 2496 3514 -3398 -3366 3372 5852" />
    </vehicle>
    <vehicle id="car1427" type="car" depart="998.90" departLane="best" departSpeed="max">
        <route edges="-2261 -1222 1230 3934 3982 5608" />
    </vehicle>
    <vehicle id="car1428" type="car" depart="999.60" departLane="best" departSpeed="max">
        <route edges="-4772 -4523 -3888 -3508 3512 3892 4775 -5228" />
    </vehicle>
    <vehicle id="car1429" type="car" depart="1000.30" departLane="best" departSpeed="max">
        <route edges="-17 3 299 2496 3514 -3398 -3366 3392 5493" />
    </vehicle>
    <vehicle id="car1430" type="car" depart="1001.00" departLane="best" departSpeed="max">
        <route edges="-2993 -1502 -1468 -411 -7 3 154 279 3899 -3890" />
    </vehicle>
    <vehicle id="car1431" type="car" depart="1001.70" departLane="best" departSpeed="max">
        <route edges="-5005 -4646 -3655 -2776 -2619 -1612 -1472 -1105 -927 -701 -422 -17 5 -280 782 1454 1725 3508" />
    </vehicle>
    <vehicle id="car1432" type="car" depart="1002.40" departLane="best" departSpeed="max">
        <route edges="4775 -5228 -3899 1733 2264 2500" />
    </vehicle>
    <vehicle id="car1433" type="car" depart="1003.10" departLane="best" departSpeed="max">
        <route edges="-40 -22 -5 7 411 1468 1504 4644" />
    </vehicle>
    <vehicle id="car1434" type="car" depart="1003.80" departLane="best" departSpeed="max">
        <route edges="3128 3366 3398 -3514 -2496 -412 -17 5 22 28" />
    </vehicle>
    <vehicle id="car1435" type="car" depart="1004.50" departLane="best" departSpeed="max">
        <route edges="1095 1607 -1472 -1105 -927 -701 -422 -17 5 22 40 3899 -3890 -3512" />
    </vehicle>
    <vehicle id="car1436" type="car" depart="1005.20" departLane="best" departSpeed="max">
        <route edges="-3953 -3946 -3655 -2776 -2751 -3129 3128 3366 3398 -3514 -3919 4523 4772" />
    </vehicle>
    <vehicle id="car1437" type="car" depart="1005.90" departLane="best" departSpeed="max">
        <route edges="-305 -290 -174 -159 22 28 984 1230 3934 3986 4533 4781" />
    </vehicle>
    <vehicle id="car1438" type="car" depart="1006.60" departLane="best" departSpeed="max">
        <route edges="-5493 -3392 3366 3398 -3514 -3919 -3888 -3508 3512 3892 4775" />
    </vehicle>
    <vehicle id="car1439" type="car" depart="1007.30" departLane="best" departSpeed="max">
        <route edges="-2500 -2264 -1733 -279 -154 -3 17 422 701 927 1095 1607 1610 2751 2776 3675" />
    </vehicle>
    <vehicle id="car1440" type="car" depart="1008.00" departLane="best" departSpeed="max">
        <route edges="1095 1607 1612 1942 -934 928 1485 -1502 1504" />
    </vehicle>
    <vehicle id="truck96" type="truck_truck" depart="1008.00" departLane="best" departSpeed="max">
        <route edges="-4203 -3657 -2776 -2619 -1612 -1472 -1105 -927 -701 -422 -17 5 22 28 984 1230 3934 3986 4533" />
    </vehicle>
    <vehicle id="moto96" type="moto_motorcycle" depart="1008.00" departLane="best" departSpeed="max">
        <route edges="-4775 -3892 -3512 -1725 -1454 -782 280 159 174 290 307 558" />
    </vehicle>
    <vehicle id="car1441" type="car" depart="1008.70" departLane="best" departSpeed="max">
        <route edges="749 -718 -703 -422 -17 7 144" />
    </vehicle>
    <vehicle id="car1442" type="car" depart="1009.40" departLane="best" departSpeed="max">
        <route edges="-152 154 279 3899 -3890" />
    </vehicle>
    <vehicle id="car1443" type="car" depart="1010.10" departLane="best" departSpeed="max">
        <route edges="-4659 -3953 -3946 -3655 -2776 -2619 1942 -934 928 1485 -1502 -1468 -436 -174 -144" />
    </vehicle>
    <vehicle id="car1444" type="car" depart="1010.80" departLane="best" departSpeed="max">
        <route edges="-4203 -3657 3675 4206 5016 5484" />
    </vehicle>
    <vehicle id="car1445" type="car" depart="1011.50" departLane="best" departSpeed="max">
        <route edges="-3392 3366 3398 -3514 -2496 -299 154 279 1733 2264 -4781 -4533 -3986 3980" />
    </vehicle>
    <vehicle id="car1446" type="car" depart="1012.20" departLane="best" departSpeed="max">
        <route edges="174 436 793 -807 -719 735 -796" />
    </vehicle>
    <vehicle id="car1447" type="car" depart="1012.90" departLane="best" departSpeed="max">
        <route edges="-718 719 -426 412 2496 3514 -3398" />
    </vehicle>
    <vehicle id="car1448" type="car" depart="1013.60" departLane="best" departSpeed="max">
        <route edges="3675 4204 -3960 -2889 -2731 2483 3248 3404 -1504 -1468 -411 -7 3 152 1449 3883 -3508 3512 3892 4775 -5228" />
    </vehicle>
    <vehicle id="car1449" type="car" depart="1014.30" departLane="best" departSpeed="max">
        <route edges="-3969 -3927 3919 3514 -3398 -3366 -3128 3129 2751 2776 3655 3946 3953 4647" />
    </vehicle>
    <vehicle id="car1450" type="car" depart="1015.00" departLane="best" departSpeed="max">
        <route edges="-749 -701 -422 -17 3 152 972 -782" />
    </vehicle>
    <vehicle id="bus58" type="bus_bus" depart="1015.00" departLane="best" departSpeed="max">
        <route edges="-934 928 -805 -735 -703 -422 -17 5 22 40 3899 -3890" />
    </vehicle>
    <vehicle id="car1451" type="car" depart="1015.70" departLane="best" departSpeed="max">
        <route edges="436 -411 -7 3 152 972" />
    </vehicle>
    <vehicle id="car1452" type="car" depart="1016.40" departLane="best" departSpeed="max">
        <route edges="-4533 -3986 -3934 -1230 -984 -28 -22 159 174 290 307 552 2373 2510 4892 5352 5615" />
    </vehicle>
    <vehicle id="car1453" type="car" depart="1017.10" departLane="best" departSpeed="max">
        <route edges="7 411 1468 1502 -1485 -928 934 -1942 2619 2776 3655 4646 5001 5723" />
    </vehicle>
    <vehicle id="car1454" type="car" depart="1017.80" departLane="best" departSpeed="max">
        <route edges="-5 17 412 2496 -3919 4523 -4769 -3971" />
    </vehicle>
    <vehicle id="car1455" type="car" depart="1018.50" departLane="best" departSpeed="max">
        <route edges="2619 -2751 -1610 -1607 -1095 -927 -701 -422 412 -299" />
    </vehicle>
    <vehicle id="truck97" type="truck_truck" depart="1018.50" departLane="best" departSpeed="max">
        <route edges="4203 -4647 -3953 -3946 -3655 -2776 -2619 -1612 -1472 -1105 -927 -701 -422 -17 3 152 972 -782" />
    </vehicle>
    <vehicle id="moto97" type="moto_motorcycle" depart="1018.50" departLane="best" departSpeed="max">
        <route edges="-968 928 1485 -1502 -1468" />
    </vehicle>
    <vehicle id="car1456" type="car" depart="1019.20" departLane="best" departSpeed="max">
        <route edges="2745 3018 3540" />
    </vehicle>
    <vehicle id="car1457" type="car" depart="1019.90" departLane="best" departSpeed="max">
        <route edges="4203 -4647 -3953 -3946 -3655 -2776 -2619 1942 -934 928 -805 -735 719 -426" />
    </vehicle>
    <vehicle id="car1458" type="car" depart="1020.60" departLane="best" departSpeed="max">
        <route edges="-5615 -5352 -4892 -2510 -2373 2367 -1504 1502 -1485 -928 934 -1942 2619 -2751 -1610" />
    </vehicle>
    <vehicle id="car1459" type="car" depart="1021.30" departLane="best" departSpeed="max">
        <route edges="968 2483 -1951 -805 -735 -703 -422 412 2496 -3919 3927 3969" />
    </vehicle>
    <vehicle id="car1460" type="car" depart="1022.00" departLane="best" departSpeed="max">
        <route edges="1468 1502 3402 3404 -1504 -1468 -411 -7 3 152 1449 1488 -1454" />
    </vehicle>
    <vehicle id="car1461" type="car" depart="1022.70" departLane="best" departSpeed="max">
        <route edges="1733 -2261 -30 -22 -5 17 422 701 927 1095 1607 1610" />
    </vehicle>
    <vehicle id="car1462" type="car" depart="1023.40" departLane="best" departSpeed="max">
        <route edges="-4772 -4523 3919 -2496 -412 422 701 927 1111 3137" />
    </vehicle>
    <vehicle id="car1463" type="car" depart="1024.10" departLane="best" departSpeed="max">
        <route edges="-5488 -5016 -4206 -3675 -2776 -2751 -3129 3128 3366 -3137" />
    </vehicle>
    <vehicle id="car1464" type="car" depart="1024.80" departLane="best" departSpeed="max">
        <route edges="1942 2882 2889 3960 -4204 -3675 3657 3910" />
    </vehicle>
    <vehicle id="car1465" type="car" depart="1025.50" departLane="best" departSpeed="max">
        <route edges="-3980 -3934 -1230 -984 -28 40 3899 -3890 -3512 3508 3888 3927 3969" />
    </vehicle>
    <vehicle id="car1466" type="car" depart="1026.20" departLane="best" departSpeed="max">
        <route edges="1502 -1485 -928 934 -1942 2619 2776 3655 4646 5005 5459 -4651" />
    </vehicle>
    <vehicle id="car1467" type="car" depart="1026.90" departLane="best" departSpeed="max">
        <route edges="-796 -752 -749 -701 -422 -17 5 22 28 984 1222 -30" />
    </vehicle>
    <vehicle id="car1468" type="car" depart="1027.60" departLane="best" departSpeed="max">
        <route edges="3890 -3899 -40 -22 -5 17 422 701 927 1095 1607 1612 2619 -2751" />
    </vehicle>
    <vehicle id="car1469" type="car" depart="1028.30" departLane="best" departSpeed="max">
        <route edges="2500 -1230 -984 -28 40 -279" />
    </vehicle>
    <vehicle id="car1470" type="car" depart="1029.00" departLane="best" departSpeed="max">
        <route edges="-3404 -3402 -1502 -1468 -411 -7 3 154 279 3899 -3890" />
    </vehicle>
    <vehicle id="truck98" type="truck_truck" depart="1029.00" departLane="best" departSpeed="max">
        <route edges="-558 -307 -290 436 793 -807 -426 412 2496 3514 -3398 -3137 -1111" />
    </vehicle>
    <vehicle id="moto98" type="moto_motorcycle" depart="1029.00" departLane="best" departSpeed="max">
        <route edges="-152 -3 17 422 701 927 1095 1607 1610 2751 2776 3675 4206 5016 5488" />
    </vehicle>
    <vehicle id="car1471" type="car" depart="1029.70" departLane="best" departSpeed="max">
        <route edges="-3919 -3888 -3883 -1449 -152 -3 7 411 1468 1504 -2367 2373 2506 2745 3008" />
    </vehicle>
    <vehicle id="car1472" type="car" depart="1030.40" departLane="best" departSpeed="max">
        <route edges="-3512 3508 3888 3919 -2496 -412 426" />
    </vehicle>
    <vehicle id="car1473" type="car" depart="1031.10" departLane="best" departSpeed="max">
        <route edges="-3971 -3927 -3888 -3508 -1725 -1454 -782 -154" />
    </vehicle>
    <vehicle id="car1474" type="car" depart="1031.80" departLane="best" departSpeed="max">
        <route edges="-558 -307 -290 436 1468 1502 -1485 -928 934 -1942 2619 2776 3655 3946 -3910" />
    </vehicle>
    <vehicle id="car1475" type="car" depart="1032.50" departLane="best" departSpeed="max">
        <route edges="5352 5611 -3538 -3008 -2745 -2506 -2373 2367 -3404 -3248 -1951 -805 -735" />
    </vehicle>
    <vehicle id="bus59" type="bus_bus" depart="1032.50" departLane="best" departSpeed="max">
        <route edges="-5224 -3969 -3927 -3888 -3508 -1725 -1454 -782 280 159 -144" />
    </vehicle>
    <vehicle id="car1476" type="car" depart="1033.20" departLane="best" departSpeed="max">
        <route edges="-1105 -927 -701 -422 -17 5 22 28 984 1230 3934 3980" />
    </vehicle>
    <vehicle id="car1477" type="car" depart="1033.90" departLane="best" departSpeed="max">
        <route edges="4775 -5228 -3899 -40 -22 -5 17 422 701 927 1095 1607 1610 2751 2776 3675 4206 5016 5488" />
    </vehicle>
    <vehicle id="car1478" type="car" depart="1034.60" departLane="best" departSpeed="max">
        <route edges="152 1449 3883 3888 3919 3514 -3398 -3366 -3128" />
    </vehicle>
    <vehicle id="car1479" type="car" depart="1035.30" departLane="best" departSpeed="max">
        <route edges="-2506 -2373 2367 -3404 -3402 2993" />
    </vehicle>
    <vehicle id="car1480" type="car" depart="1036.00" departLane="best" departSpeed="max">
        <route edges="2510 4892 -3532 -3008 -2745 -2506 -2373 2367 -1504 1502 -1485 -928 934 2882 -2731" />
    </vehicle>
    <vehicle id="car1481" type="car" depart="1036.70" departLane="best" departSpeed="max">
        <route edges="-3892 3890 -3899 1733 2264 -4781 4785 -5345 -3982" />
    </vehicle>
    <vehicle id="car1482" type="car" depart="1037.40" departLane="best" departSpeed="max">
        <route edges="928 1485 -1502 -1468 -411 -7 3 152 1449 3883 -3508 3512 3892 4775 -5228" />
    </vehicle>
    <vehicle id="car1483" type="car" depart="1038.10" departLane="best" departSpeed="max">
        <route edges="-5484 -5016 -4206 4204 -3960 -2889 -2731" />
    </vehicle>
    <vehicle id="car1484" type="car" depart="1038.80" departLane="best" departSpeed="max">
        <route edges="-3128 -2779 -2725 -1111 -927 -701 -422 -17 5 -280 -154" />
    </vehicle>
    <vehicle id="car1485" type="car" depart="1039.50" departLane="best" departSpeed="max">
        <route edges="-3967 -3927 -3888 -3508 3512 3892 4775 5239" />
    </vehicle>
    <vehicle id="truck99" type="truck_truck" depart="1039.50" departLane="best" departSpeed="max">
        <route edges="-719 735 805 -928 934 -1942 2619 2776 3657 4203 -4647 4651 -5459 -5005" />
    </vehicle>
    <vehicle id="moto99" type="moto_motorcycle" depart="1039.50" departLane="best" departSpeed="max">
        <route edges="-735 718 752 802 934 -1942 2619 2776 3655 3946 3953 4659" />
    </vehicle>
    <vehicle id="car1486" type="car" depart="1040.20" departLane="best" departSpeed="max">
        <route edges="-3986 -3934 -1230 -984 -28 -22 -5 17 422 701 927 1095 1607 1610 2751 2776 3655 3946 3953 4659" />
    </vehicle>
    <vehicle id="car1487" type="car" depart="1040.90" departLane="best" departSpeed="max">
        <route edges="-2619 -1612 -1472 -1105 -927 -701 -422 412 2496 -3919 4523 4772" />
    </vehicle>
    <vehicle id="car1488" type="car" depart="1041.60" departLane="best" departSpeed="max">
        <route edges="-1607 -1095 1111 2725 2779 3128 3392 5493" />
    </vehicle>
    <vehicle id="car1489" type="car" depart="1042.30" departLane="best" departSpeed="max">
        <route edges="-4646 -3655 -2776 -2619 -1612 -1472 -1105 -927 -701 -422 -17 5 22" />
    </vehicle>
    <vehicle id="car1490" type="car" depart="1043.00" departLane="best" departSpeed="max">
        <route edges="-934 928 -805 -735 -703 -422 -17 5 22 28 984 1230 3934 3982 5608" />
    </vehicle>
    <vehicle id="car1491" type="car" depart="1043.70" departLane="best" departSpeed="max">
        <route edges="735 805 -928 934 -1942 2619 2776 3655 4646 5005 5459 -4651" />
    </vehicle>
    <vehicle id="car1492" type="car" depart="1044.40" departLane="best" departSpeed="max">
        <route edges="-4772 -4523 3919 3514 -3398 -3366 3392 5493" />
    </vehicle>
    <vehicle id="car1493" type="car" depart="1045.10" departLane="best" departSpeed="max">
        <route edges="3402 3404 -1504 -1468 793 -807 -426 412 2496 -3919 3927 3967" />
    </vehicle>
    <vehicle id="car1494" type="car" depart="1045.80" departLane="best" departSpeed="max">
        <route edges="1942 -934 928 -805 -735 -703 -422 -17 5 22 30 2261 -1733" />
    </vehicle>
    <vehicle id="car1495" type="car" depart="1046.50" departLane="best" departSpeed="max">
        <route edges="5611 -3538 -3008 -2745 -2506 -2373 -552 -307 -290 436 793 -807 -426 412 2496 3514 -3398 -3366" />
    </vehicle>
    <vehicle id="car1496" type="car" depart="1047.20" departLane="best" departSpeed="max">
        <route edges="-5224 -3969 -3927 3919 -2496 -412 426 807 -793 -436 290 307 552 2373 2506 2745 3018 3540" />
    </vehicle>
    <vehicle id="car1497" type="car" depart="1047.90" departLane="best" departSpeed="max">
        <route edges="3404 -1504 -1468 -411 -7 5 22 28 984 1230 3934 3982" />
    </vehicle>
    <vehicle id="car1498" type="car" depart="1048.60" departLane="best" departSpeed="max">
        <route edges="-3248 -1951 -805 -735 -703 -422 -17 5 22 28 984 1230" />
    </vehicle>
    <vehicle id="car1499" type="car" depart="1049.30" departLane="best" departSpeed="max">
        <route edges="-4646 -3655 -2776 -2619 -1612 -1472 -1105 -927 -701 -422 -17 5 -280 782 1454 -1488" />
    </vehicle>
    <vehicle id="car1500" type="car" depart="1050.00" departLane="best" departSpeed="max">
        <route edges="17 422 701 927 1095 1607 1610 2751 2776 3675 4206 5016 5488" />
    </vehicle>
    <vehicle id="bus60" type="bus_bus" depart="1050.00" departLane="best" departSpeed="max">
        <route edges="-4659 -3953 -3946 -3655 -2776 -2619 -1612 -1472 -1105 -927 -701 -422 426 -719" />
    </vehicle>
    <vehicle id="truck100" type="truck_truck" depart="1050.00" departLane="best" departSpeed="max">
        <route edges="1468 1502 -1485 -805 -735 -703 -422 412 2496 -3919 4523 4772" />
    </vehicle>
    <vehicle id="moto100" type="moto_motorcycle" depart="1050.00" departLane="best" departSpeed="max">
        <route edges="-558 -307 -290 -174 -159 22 28 984 1230 3934 3986 4533" />
    </vehicle>
    <vehicle id="car1501" type="car" depart="1050.70" departLane="best" departSpeed="max">
        <route edges="5001 5721 -5479 -5005 -4646 -3655 -2776 -2751 -3129 -2779" />
    </vehicle>
    <vehicle id="car1502" type="car" depart="1051.40" departLane="best" departSpeed="max">
        <route edges="-5016 -4206 -3675 -2776 -2619 -1612 -1607" />
    </vehicle>
    <vehicle id="car1503" type="car" depart="1052.10" departLane="best" departSpeed="max">
        <route edges="2264 -4781 -4533 -3986 3980" />
    </vehicle>
    <vehicle id="car1504" type="car" depart="1052.80" departLane="best" departSpeed="max">
        <route edges="30 2261 -1733 -279 280 159 174 290 307 552 2373 2506 2745 3008 3532" />
    </vehicle>
    <vehicle id="car1505" type="car" depart="1053.50" departLane="best" departSpeed="max">
        <route edges="-5847 -4203 -3657 -2776 -2619 1942 -934 928 -805 -796 802" />
    </vehicle>
    <vehicle id="car1506" type="car" depart="1054.20" departLane="best" departSpeed="max">
        <route edges="-5611 -5352 -4892 -2510 -2373 -552 -307 -290 436 793 -807 -426 422" />
    </vehicle>
    <vehicle id="car1507" type="car" depart="1054.90" departLane="best" departSpeed="max">
        <route edges="-2619 -1612 -1472 -1105 -927 -701 -422 412 2496 -3919 3927 3969" />
    </vehicle>
    <vehicle id="car1508" type="car" depart="1055.60" departLane="best" departSpeed="max">
        <route edges="-3883 -1449 -152 -3 7 411 1468 1502 -1485 -928 -802" />
    </vehicle>
    <vehicle id="car1509" type="car" depart="1056.30" departLane="best" departSpeed="max">
        <route edges="1607 -1472 -1105 -927 -701 -422 -17 3 152 1449" />
    </vehicle>
    <vehicle id="car1510" type="car" depart="1057.00" departLane="best" departSpeed="max">
        <route edges="3910 -3946 -3655 -2776 -2751 -3129 3128 3392" />
    </vehicle>
    <vehicle id="car1511" type="car" depart="1057.70" departLane="best" departSpeed="max">
        <route edges="928 -805 -735 -703 -422 -17" />
    </vehicle>
    <vehicle id="car1512" type="car" depart="1058.40" departLane="best" departSpeed="max">
        <route edges="1230 -2500 -2264 -1733 -279 -154 -3 7 411 1468 1504 -3404 -3248" />
    </vehicle>
    <vehicle id="car1513" type="car" depart="1059.10" departLane="best" departSpeed="max">
        <route edges="3946 -3910 -3657 -2776 -2751 -3129 3128 3392 5493" />
    </vehicle>
    <vehicle id="car1514" type="car" depart="1059.80" departLane="best" departSpeed="max">
        <route edges="411 -436 -174 -159 22 28 984 1230 -2500 -2264" />
    </vehicle>
    <vehicle id="car1515" type="car" depart="1060.50" departLane="best" departSpeed="max">
        <route edges="-5493 -3392 3366 3398 -3514 -2496 -412" />
    </vehicle>
    <vehicle id="truck101" type="truck_truck" depart="1060.50" departLane="best" departSpeed="max">
        <route edges="-4533 -3986 3980" />
    </vehicle>
    <vehicle id="moto101" type="moto_motorcycle" depart="1060.50" departLane="best" departSpeed="max">
        <route edges="-4644 -1504 -1468 -411 -7 3 154 782 -972" />
    </vehicle>
    <vehicle id="car1516" type="car" depart="1061.20" departLane="best" departSpeed="max">
        <route edges="782 -972 -152 -3 7 411 1468 1502 -1485 -928 934 -1942 -1612" />
    </vehicle>
    <vehicle id="car1517" type="car" depart="1061.90" departLane="best" departSpeed="max">
        <route edges="-3540 -3018 -2745 -2506 -2373 2367 -3404 -3248 -2483 2731 2889 3960 -4204 -3675 3657 3910 3953" />
    </vehicle>
    <vehicle id="car1518" type="car" depart="1062.60" departLane="best" departSpeed="max">
        <route edges="-5 3 154 279 1733 2264 -4781 -4533 -3986" />
    </vehicle>
    <vehicle id="car1519" type="car" depart="1063.30" departLane="best" departSpeed="max">
        <route edges="-5484 -5016 -4206 -3675 -2776 -2619 -1612 -1472 -1105 -927 -701 -422 -17 5 22 40 3899 5228 5239" />
    </vehicle>
    <vehicle id="car1520" type="car" depart="1064.00" departLane="best" departSpeed="max">
        <route edges="-5459 -5005 -4646 -3655 -2776 -2751 -3129 3128 3392 5493" />
    </vehicle>
    <vehicle id="car1521" type="car" depart="1064.70" departLane="best" departSpeed="max">
        <route edges="-5352 -4892 -2510 -2373 -552 -307 -290 -174 -159 22 30 -1222 -984 -28" />
    </vehicle>
    <vehicle id="car1522" type="car" depart="1065.40" departLane="best" departSpeed="max">
        <route edges="-558 -307 -290 436 793 -807 -426 412 2496 -3919 3927 3967" />
    </vehicle>
    <vehicle id="car1523" type="car" depart="1066.10" departLane="best" departSpeed="max">
        <route edges="-2745 -2506 -2373 -552 -307 -290 436 -411 -7 5 159" />
    </vehicle>
    <vehicle id="car1524" type="car" depart="1066.80" departLane="best" departSpeed="max">
        <route edges="-5847 -4203 -3657 -2776 -2619 -1612 -1607 -1095" />
    </vehicle>
    <vehicle id="car1525" type="car" depart="1067.50" departLane="best" departSpeed="max">
        <route edges="-928 934 -1942 2619 2776 3657 4203 -4647 4651 -5459" />
    </vehicle>
    <vehicle id="bus61" type="bus_bus" depart="1067.50" departLane="best" departSpeed="max">
        <route edges="-3910 -3657 -2776 -2619 -1612 -1472 -1105 -927 -701 -422 412 -299 -3" />
    </vehicle>
    <vehicle id="car1526" type="car" depart="1068.20" departLane="best" departSpeed="max">
        <route edges="-5608 -3982 -3934 -1230 -984 -28 -22 -5 17 422 701 927 1095 1607 1610 2751 2776 3655 3946 -3910" />
    </vehicle>
    <vehicle id="car1527" type="car" depart="1068.90" departLane="best" departSpeed="max">
        <route edges="154 280 -5 17 422 701" />
    </vehicle>
    <vehicle id="car1528" type="car" depart="1069.60" departLane="best" departSpeed="max">
        <route edges="-4651 4647 -4203 -3657 -2776 -2619 -1612 -1472 -1105 -927 -701 -422 -17" />
    </vehicle>
    <vehicle id="car1529" type="car" depart="1070.30" departLane="best" departSpeed="max">
        <route edges="-3540 -3018 -2745 -2506 -2373 -552 -307 -290 436 793 -807 -426 412 2496" />
    </vehicle>
    <vehicle id="car1530" type="car" depart="1071.00" departLane="best" departSpeed="max">
        <route edges="-5847 -4203 -3657 -2776 -2619 -1612 -1472 -1105 -927 -701 -422 -17 3 152 1449 3883 3888" />
    </vehicle>
    <vehicle id="truck102" type="truck_truck" depart="1071.00" departLane="best" departSpeed="max">
        <route edges="5611 -3538 -3008 -2745 -2506 -2373 2367 -3404 -3402" />
    </vehicle>
    <vehicle id="moto102" type="moto_motorcycle" depart="1071.00" departLane="best" departSpeed="max">
        <route edges="7 411 -436 290 307 558" />
    </vehicle>
    <vehicle id="car1531" type="car" depart="1071.70" departLane="best" departSpeed="max">
        <route edges="-5488 -5016 -4206 -3675 -2776 -2751 -3129 3128 3366 3398 -3514 -3919 3927 3967" />
    </vehicle>
    <vehicle id="car1532" type="car" depart="1072.40" departLane="best" departSpeed="max">
        <route edges="2496 3514 -3398 -3366 -3128 -2779" />
    </vehicle>
    <vehicle id="car1533" type="car" depart="1073.10" departLane="best" departSpeed="max">
        <route edges="290 307 552 2367 -3404 -3248 -2483 2731 2889 3960 -4204 -3675 3657 4203 -4647 -3953" />
    </vehicle>
    <vehicle id="car1534" type="car" depart="1073.80" departLane="best" departSpeed="max">
        <route edges="-4533 -3986 -3934 -1230 -984 -28 -22 -5 17 422 701 927 1095 1607 1610 2751 2776 3675 4206 5016 5484" />
    </vehicle>
    <vehicle id="car1535" type="car" depart="1074.50" departLane="best" departSpeed="max">
        <route edges="749 752 802 934 -1942 2619 2776 3657 4203 -4647 4651 -5459 -5005" />
    </vehicle>
    <vehicle id="car1536" type="car" depart="1075.20" departLane="best" departSpeed="max">
        <route edges="-5611 -5352 -4892 -2510 -2373 -552 -307 -290 436 -411 -7 17 426" />
    </vehicle>
    <vehicle id="car1537" type="car" depart="1075.90" departLane="best" departSpeed="max">
        <route edges="-2993 -1502 1504 4644" />
    </vehicle>
    <vehicle id="car1538" type="car" depart="1076.60" departLane="best" departSpeed="max">
        <route edges="2506 2745 3008 3532 -4892 -2510 -2373 2367 -1504 1502 -1485 -928 934 -1942 2619 -2751" />
    </vehicle>
    <vehicle id="car1539" type="car" depart="1077.30" departLane="best" departSpeed="max">
        <route edges="-805 -796 802 934 -1942 2619 2776 3657 3910 -3946 -3655" />
    </vehicle>
    <vehicle id="car1540" type="car" depart="1078.00" departLane="best" departSpeed="max">
        <route edges="5345 -4785 4781 -2264 -1733 -279 -154 -3 17 422 701 927 1105 1472" />
    </vehicle>
    <vehicle id="car1541" type="car" depart="1078.70" departLane="best" departSpeed="max">
        <route edges="2496 3514 -3398 -3366 -3128 3129 2751 2776 3657 3910 -3946 -3655 -2776" />
    </vehicle>
    <vehicle id="car1542" type="car" depart="1079.40" departLane="best" departSpeed="max">
        <route edges="-5224 -3969 -3927 3919 3514 -3398 -3366 -3128 3129 2751 2776 3657 4203 5847" />
    </vehicle>
    <vehicle id="car1543" type="car" depart="1080.10" departLane="best" departSpeed="max">
        <route edges="3899 -3890 -3512 -1725 -1454 -782 280 159 174 290 307 552 2373 2506 2745 3018 3540" />
    </vehicle>
    <vehicle id="car1544" type="car" depart="1080.80" departLane="best" departSpeed="max">
        <route edges="3008 3532 -4892 -2510 -2373 2367 -1504 1502 -1485 -928 968 2483" />
    </vehicle>
    <vehicle id="car1545" type="car" depart="1081.50" departLane="best" departSpeed="max">
        <route edges="-2993 -1502 -1468 -436 290" />
    </vehicle>
    <vehicle id="truck103" type="truck_truck" depart="1081.50" departLane="best" departSpeed="max">
        <route edges="3398 -3514 -2496 -412 422 701 927 1095 1607 1610 2751 2776" />
    </vehicle>
    <vehicle id="moto103" type="moto_motorcycle" depart="1081.50" departLane="best" departSpeed="max">
        <route edges="-5723 -5001 -4646 -3655 -2776 -2619 1942 -934 928 1485 -1502 -1468 -436 -174 -159" />
    </vehicle>
    <vehicle id="car1546" type="car" depart="1082.20" departLane="best" departSpeed="max">
        <route edges="-5615 -5352 -4892 -2510 -2373 2367 -1504 1502 -1485 -928 934 -1942 2619 -2751 -1610" />
    </vehicle>
    <vehicle id="car1547" type="car" depart="1082.90" departLane="best" departSpeed="max">
        <route edges="5459 -4651 4647 -4203 -3657 3675 4206 5016 5488" />
    </vehicle>
    <vehicle id="car1548" type="car" depart="1083.60" departLane="best" departSpeed="max">
        <route edges="-5493 -3392 -3128 3129 -1610 1612 1942 -934 928 1485 2993" />
    </vehicle>
    <vehicle id="car1549" type="car" depart="1084.30" departLane="best" departSpeed="max">
        <route edges="5001 5721 -5479 -5005 -4646 -3655 -2776 -2619 -1612 -1472 -1105 -927 -701 -422 -17 5 22 40 3899 -3890 -3512" />
    </vehicle>
    <vehicle id="car1550" type="car" depart="1085.00" departLane="best" departSpeed="max">
        <route edges="-7 17 422 701 927 1095 1607 1610 2751 2776 3657 4203 -4647 4651" />
    </vehicle>
    <vehicle id="bus62" type="bus_bus" depart="1085.00" departLane="best" departSpeed="max">
        <route edges="-3508 -1725 -1454 -782 280 -5 7 144 -159" />
    </vehicle>
    <vehicle id="car1551" type="car" depart="1085.70" departLane="best" departSpeed="max">
        <route edges="-290 436 -411 -7 3 152 1449" />
    </vehicle>
    <vehicle id="car1552" type="car" depart="1086.40" departLane="best" departSpeed="max">
        <route edges="-782 279 -40 28 984 1230 3934 3982 5608" />
    </vehicle>
    <vehicle id="car1553" type="car" depart="1087.10" departLane="best" departSpeed="max">
        <route edges="805 -928 934 -1942 2619 2776 3655 4646 5001 5723" />
    </vehicle>
    <vehicle id="car1554" type="car" depart="1087.80" departLane="best" departSpeed="max">
        <route edges="299 2496 -3919 4523 -4769" />
    </vehicle>
    <vehicle id="car1555" type="car" depart="1088.50" departLane="best" departSpeed="max">
        <route edges="749 -718 -703 -422 -17 5 -280 782" />
    </vehicle>
    <vehicle id="car1556" type="car" depart="1089.20" departLane="best" departSpeed="max">
        <route edges="-5479 -5005 -4646 -3655 -2776 -2619 -1612 -1472 -1105 -927 -701 -422 412 -299" />
    </vehicle>
    <vehicle id="car1557" type="car" depart="1089.90" departLane="best" departSpeed="max">
        <route edges="-5016 -4206 4204 -3960 -2889 -2731 2483 -1951 -805 -735 719 -426 422" />
    </vehicle>
    <vehicle id="car1558" type="car" depart="1090.60" departLane="best" departSpeed="max">
        <route edges="279 1733 2264 -4781 4785 -5345" />
    </vehicle>
    <vehicle id="car1559" type="car" depart="1091.30" departLane="best" departSpeed="max">
        <route edges="22 40 -279 -154 299 2496 3514 -3398 -3366 3392 5493" />
    </vehicle>
    <vehicle id="car1560" type="car" depart="1092.00" departLane="best" departSpeed="max">
        <route edges="2373 2510 4892 -3532 -3008 -2745 -2506 -2373 -552 -307 -290 436 793 -807 -426 412 2496 3514 -3398 -3366 3372 5852" />
    </vehicle>
    <vehicle id="truck104" type="truck_truck" depart="1092.00" departLane="best" departSpeed="max">
        <route edges="5611 -3538 -3008 -2745 -2506 -2373 -552 -307 -290 -174 -159 -280 279 1733 -2261" />
    </vehicle>
    <vehicle id="moto104" type="moto_motorcycle" depart="1092.00" departLane="best" departSpeed="max">
        <route edges="2882 -2731 2483 3248 3404 -2367 2373 2506 2745 3018 3546" />
    </vehicle>
    <vehicle id="car1561" type="car" depart="1092.70" departLane="best" departSpeed="max">
        <route edges="1095 1607 -1472 -1105 -927 -701 -422 -17 5 22 40 3899 -3890" />
    </vehicle>
    <vehicle id="car1562" type="car" depart="1093.40" departLane="best" departSpeed="max">
        <route edges="-968 934 -1942 2619 2776 3657 4203 -4647 4651 -5459 -5005" />
    </vehicle>
    <vehicle id="car1563" type="car" depart="1094.10" departLane="best" departSpeed="max">
        <route edges="-4644 -1504 -1468 -411 -7 5 22 28 984 1230 3934 3980" />
    </vehicle>
    <vehicle id="car1564" type="car" depart="1094.80" departLane="best" departSpeed="max">
        <route edges="805 1485 -1502 -1468 793 -807 -426 412 2496 -3919 3927 3967" />
    </vehicle>
    <vehicle id="car1565" type="car" depart="1095.50" departLane="best" departSpeed="max">
        <route edges="1942 -934 928 -805 -735 -703" />
    </vehicle>
    <vehicle id="car1566" type="car" depart="1096.20" departLane="best" departSpeed="max">
        <route edges="-279 280 159 174 436 793 -807" />
    </vehicle>
    <vehicle id="car1567" type="car" depart="1096.90" departLane="best" departSpeed="max">
        <route edges="-5493 -3392 3366 3398 -3514 -2496 -299 154 782 1454 1725 3508" />
    </vehicle>
    <vehicle id="car1568" type="car" depart="1097.60" departLane="best" departSpeed="max">
        <route edges="1504 -3404 -3248 -2483 -968 934 -1942 -1612 1610" />
    </vehicle>
    <vehicle id="car1569" type="car" depart="1098.30" departLane="best" departSpeed="max">
        <route edges="279 -40 -22 -5 17 422 701 927 1095 1607 1610 2751 2776 3675 4206 5016 5488" />
    </vehicle>
    <vehicle id="car1570" type="car" depart="1099.00" departLane="best" departSpeed="max">
        <route edges="-3967 -3927 3919 3514 -3398 -3366 -3128 3129 2751 2776 3675 4206 5016 5488" />
    </vehicle>
    <vehicle id="car1571" type="car" depart="1099.70" departLane="best" departSpeed="max">
        <route edges="3512 3890 -3899 -40 -22 159 174 290 307 552 2373 2506 2745 3008" />
    </vehicle>
    <vehicle id="car1572" type="car" depart="1100.40" departLane="best" departSpeed="max">
        <route edges="-1472 -1105 -927 -701 -422 -17 7 411 1468 1504 -2367 -552 -307" />
    </vehicle>
    <vehicle id="car1573" type="car" depart="1101.10" departLane="best" departSpeed="max">
        <route edges="154 279 3899 -3890" />
    </vehicle>
    <vehicle id="car1574" type="car" depart="1101.80" departLane="best" departSpeed="max">
        <route edges="3910 -3946 -3655 -2776 -2619 -1612 -1472 -1105 -927 -701 -422 412" />
    </vehicle>
    <vehicle id="car1575" type="car" depart="1102.50" departLane="best" departSpeed="max">
        <route edges="-1502 -1468 -411 -7 5 22 28 984 1230 3934 3982 5345" />
    </vehicle>
    <vehicle id="bus63" type="bus_bus" depart="1102.50" departLane="best" departSpeed="max">
        <route edges="-3934 -1230 -984 -28 -22 -5 17 422" />
    </vehicle>
    <vehicle id="truck105" type="truck_truck" depart="1102.50" departLane="best" departSpeed="max">
        <route edges="-3899 -40 -22 159 174 290 307 552 2373 2510 4892 5352 5611" />
    </vehicle>
    <vehicle id="moto105" type="moto_motorcycle" depart="1102.50" departLane="best" departSpeed="max">
        <route edges="-436 -174 -159 -280 782 1454 1725 3512 3890" />
    </vehicle>
    <vehicle id="car1576" type="car" depart="1103.20" departLane="best" departSpeed="max">
        <route edges="-2745 -2506 -2373 -552 558" />
    </vehicle>
    <vehicle id="car1577" type="car" depart="1103.90" departLane="best" departSpeed="max">
        <route edges="2776 3675 4204 -3960 -2889 -2731 2483 3248 3404 -2367 -552 558" />
    </vehicle>
    <vehicle id="car1578" type="car" depart="1104.60" departLane="best" departSpeed="max">
        <route edges="2777 -2725 3137 3398" />
    </vehicle>
    <vehicle id="car1579" type="car" depart="1105.30" departLane="best" departSpeed="max">
        <route edges="-3546 -3018 -2745 -2506 -2373 -552 -307 -290 436 793 -807 -426 412 2496 -3919 3927 3969 5224" />
    </vehicle>
    <vehicle id="car1580" type="car" depart="1106.00" departLane="best" departSpeed="max">
        <route edges="3402 3404 -1504 -1468 -436 -174 -159 -5" />
    </vehicle>
    <vehicle id="car1581" type="car" depart="1106.70" departLane="best" departSpeed="max">
        <route edges="1502 -1485 -928 934 -1942 2619 2776 3657 4203 5847" />
    </vehicle>
    <vehicle id="car1582" type="car" depart="1107.40" departLane="best" departSpeed="max">
        <route edges="-4772 -4523 3919 -2496 -412 426 -719 718" />
    </vehicle>
    <vehicle id="car1583" type="car" depart="1108.10" departLane="best" departSpeed="max">
        <route edges="796 805 1951 3248 3404 -2367 2373 2506 2745 3008 3538 -5611" />
    </vehicle>
    <vehicle id="car1584" type="car" depart="1108.80" departLane="best" departSpeed="max">
        <route edges="-5723 -5001 -4646 -3655 -2776 -2619 -1612 -1472 -1105 -927 -701 -422 -17 5 -280 279 1733 2264 2500 -1230" />
    </vehicle>
    <vehicle id="car1585" type="car" depart="1109.50" departLane="best" departSpeed="max">
        <route edges="3129 -1610 1612 1942 -934 928 1485 -1502 1504 -2367 -552 558" />
    </vehicle>
    <vehicle id="car1586" type="car" depart="1110.20" departLane="best" departSpeed="max">
        <route edges="3890 -3899 -40 -22 -5 17 422 701 927 1095 1607 1610 2751 2776 3655 4646 5001 5723" />
    </vehicle>
    <vehicle id="car1587" type="car" depart="1110.90" departLane="best" departSpeed="max">
        <route edges="2264 2500 -1230 -984 -28 40 3899 -3890 -3512 3508 3888 3927 3967" />
    </vehicle>
    <vehicle id="car1588" type="car" depart="1111.60" departLane="best" departSpeed="max">
        <route edges="2882 -2731 -968 934 -1942 -1612 -1472 2777 2779 3129" />
    </vehicle>
    <vehicle id="car1589" type="car" depart="1112.30" departLane="best" departSpeed="max">
        <route edges="-793 1468 1502 -1485 -928 934 -1942 2619 2776 3655 4646 5001" />
    </vehicle>
    <vehicle id="car1590" type="car" depart="1113.00" departLane="best" departSpeed="max">
        <route edges="-3129 -2779 -2725 -1111 -927 -701 -422 -17 5 22 28 984 1230 3934 3986" />
    </vehicle>
    <vehicle id="truck106" type="truck_truck" depart="1113.00" departLane="best" departSpeed="max">
        <route edges="-5615 -5352 -4892 -2510 -2373 2367 -1504 1502 -1485 -928" />
    </vehicle>
    <vehicle id="moto106" type="moto_motorcycle" depart="1113.00" departLane="best" departSpeed="max">
        <route edges="-5224 -3969 -3927 -3888 -3508" />
    </vehicle>
    <vehicle id="car1591" type="car" depart="1113.70" departLane="best" departSpeed="max">
        <route edges="-3372 3366 3398 -3514 -3919 -3888 -3508" />
    </vehicle>
    <vehicle id="car1592" type="car" depart="1114.40" departLane="best" departSpeed="max">
        <route edges="-5608 -3982 -3934 -1230 1222" />
    </vehicle>
    <vehicle id="car1593" type="car" depart="1115.10" departLane="best" departSpeed="max">
        <route edges="-5228 -3899 -279 -154 299 2496 3514 -3398 -3366 3372" />
    </vehicle>
    <vehicle id="car1594" type="car" depart="1115.80" departLane="best" departSpeed="max">
        <route edges="-290 436 1468 1504 -2367 2373 2506 2745 3018 3540" />
    </vehicle>
    <vehicle id="car1595" type="car" depart="1116.50" departLane="best" departSpeed="max">
        <route edges="-3892 -3512 3508 3888 3919 -2496 -412 422 701 749 752 796 -735" />
    </vehicle>
    <vehicle id="car1596" type="car" depart="1117.20" departLane="best" departSpeed="max">
        <route edges="2373 2510 4892 -3532 -3008 -2745 -2506 -2373 2367 -3404 -3248" />
    </vehicle>
    <vehicle id="car1597" type="car" depart="1117.90" departLane="best" departSpeed="max">
        <route edges="-3008 -2745 -2506 -2373 -552 -307 -290 436 793 -807 -719 -703" />
    </vehicle>
    <vehicle id="car1598" type="car" depart="1118.60" departLane="best" departSpeed="max">
        <route edges="-1612 1610 2751 2776 3657 4203 5847" />
    </vehicle>
    <vehicle id="car1599" type="car" depart="1119.30" departLane="best" departSpeed="max">
        <route edges="-927 -701 -422 412 2496 -3919 3927 3969" />
    </vehicle>
    <vehicle id="car1600" type="car" depart="1120.00" departLane="best" departSpeed="max">
        <route edges="-5493 -3392 3366 3398 -3514 -3919 -3888 -3508 3512" />
    </vehicle>
    <vehicle id="bus64" type="bus_bus" depart="1120.00" departLane="best" departSpeed="max">
        <route edges="-3953 -3946 -3655 -2776 -2751 -3129 3128 3366 3398 -3514 -3919 3927 3967" />
    </vehicle>
    <vehicle id="car1601" type="car" depart="1120.70" departLane="best" departSpeed="max">
        <route edges="-4646 -3655 -2776 -2751 -3129 3128 3366 3398 -3514 -3919 3927 3969 5224" />
    </vehicle>
    <vehicle id="car1602" type="car" depart="1121.40" departLane="best" departSpeed="max">
        <route edges="-411 -7 17 422 701 927 1095 1607 1610 2751 2776 3657 4203 -4647 -3953" />
    </vehicle>
    <vehicle id="car1603" type="car" depart="1122.10" departLane="best" departSpeed="max">
        <route edges="-3366 -3128 -2779 -2725 -1111 -927 -701 -422 -17 5 -280 279 -40 -22" />
    </vehicle>
    <vehicle id="car1604" type="car" depart="1122.80" departLane="best" departSpeed="max">
        <route edges="-558 -307 -290 436 793 -807 -426 422 701 927 1095 1607" />
    </vehicle>
    <vehicle id="car1605" type="car" depart="1123.50" departLane="best" departSpeed="max">
        <route edges="-5721 -5001 -4646 -3655 3675 4204 -3960 -2889 -2731 2483 3248 3404 -2367 2373 2506 2745 3008 3532 -4892 -2510" />
    </vehicle>
    <vehicle id="truck107" type="truck_truck" depart="1123.50" departLane="best" departSpeed="max">
        <route edges="-1454 -782 279 1733 2264 -4781 4785" />
    </vehicle>
    <vehicle id="moto107" type="moto_motorcycle" depart="1123.50" departLane="best" departSpeed="max">
        <route edges="-305 -290 436 1468 1502 -1485 -928 934 -1942 2619 -2751" />
    </vehicle>
    <vehicle id="car1606" type="car" depart="1124.20" departLane="best" departSpeed="max">
        <route edges="-3540 -3018 -2745 -2506 -2373 -552 -307 -290 436 793 -807 -426 412 2496 -3919 4523 -4769 -3971 -3927" />
    </vehicle>
    <vehicle id="car1607" type="car" depart="1124.90" departLane="best" departSpeed="max">
        <route edges="-422 426 -719 735 805 1951 -2483 2731 -2882 -934" />
    </vehicle>
    <vehicle id="car1608" type="car" depart="1125.60" departLane="best" departSpeed="max">
        <route edges="-3540 -3018 -2745 -2506 -2373 -552 -307 -290 436 793 -807 -426 412 2496 -3919 4523 4772" />
    </vehicle>
    <vehicle id="car1609" type="car" depart="1126.30" departLane="best" departSpeed="max">
        <route edges="-5615 -5352 -4892 -2510 -2373 -552 -307 -290 436 -411 -7 3 152 972" />
    </vehicle>
    <vehicle id="car1610" type="car" depart="1127.00" departLane="best" departSpeed="max">
        <route edges="3675 4204 -3960 -2889 -2731 -968 -802 796 805" />
    </vehicle>
    <vehicle id="car1611" type="car" depart="1127.70" departLane="best" departSpeed="max">
        <route edges="-1222 1230 3934 3980" />
    </vehicle>
    <vehicle id="car1612" type="car" depart="1128.40" departLane="best" departSpeed="max">
        <route edges="-807 -426 412 2496 -3919 -3888 -3508 3512 3890" />
    </vehicle>
    <vehicle id="car1613" type="car" depart="1129.10" departLane="best" departSpeed="max">
        <route edges="719 -426 -17 5 22 28 984 1230 3934 3986" />
    </vehicle>
    <vehicle id="car1614" type="car" depart="1129.80" departLane="best" departSpeed="max">
        <route edges="-412 422 701 927 1095 1607 1610 2751 2776 3655 4646 5001 5723" />
    </vehicle>
    <vehicle id="car1615" type="car" depart="1130.50" departLane="best" departSpeed="max">
        <route edges="5611 -3538 -3008 -2745 -2506 -2373 -552 -307 -290 436 -411 -7 3 152 1449" />
    </vehicle>
    <vehicle id="car1616" type="car" depart="1131.20" departLane="best" departSpeed="max">
        <route edges="-5723 -5001 -4646 -3655 3675 4204 -3960 -2889 -2731 2483 3248 3404 -2367 2373 2506 2745 3008 3532 -4892" />
    </vehicle>
    <vehicle id="car1617" type="car" depart="1131.90" departLane="best" departSpeed="max">
        <route edges="4785 -5345 -3982 -3934 -1230 -984 -28 -22 -5 17 422 701 927 1095 1607 1610 2751 2776 3675 4206 5016 5484" />
    </vehicle>
    <vehicle id="car1618" type="car" depart="1132.60" departLane="best" departSpeed="max">
        <route edges="-4659 -3953 -3946 -3655 -2776 -2619 -1612 -1472 -1105 -927 -701 -422 -17 5 22 40 3899 5228 5239" />
    </vehicle>
    <vehicle id="car1619" type="car" depart="1133.30" departLane="best" departSpeed="max">
        <route edges="-5352 -4892 -2510 -2373 -552 -307 -290 -174 -159" />
    </vehicle>
    <vehicle id="car1620" type="car" depart="1134.00" departLane="best" departSpeed="max">
        <route edges="-5608 -3982 -3934 -1230 -984 -28 -22 -5 7" />
    </vehicle>
    <vehicle id="truck108" type="truck_truck" depart="1134.00" departLane="best" departSpeed="max">
        <route edges="-5847 -4203 -3657 3675 4206 5016 5484" />
    </vehicle>
    <vehicle id="moto108" type="moto_motorcycle" depart="1134.00" departLane="best" departSpeed="max">
        <route edges="17 422 701 927 1111" />
    </vehicle>
    <vehicle id="car1621" type="car" depart="1134.70" departLane="best" departSpeed="max">
        <route edges="-305 -290 436 793 -807 -719 718" />
    </vehicle>
    <vehicle id="car1622" type="car" depart="1135.40" departLane="best" departSpeed="max">
        <route edges="-5721 -5001 -4646 -3655 -2776 -2619 -1612 -1472 2777 -2725 -1111" />
    </vehicle>
    <vehicle id="car1623" type="car" depart="1136.10" departLane="best" departSpeed="max">
        <route edges="-1951 -805 -735 -703 -422 -17 5 22 28 984 1230 3934 3980" />
    </vehicle>
    <vehicle id="car1624" type="car" depart="1136.80" departLane="best" departSpeed="max">
        <route edges="-5224 -3969 -3927 3919 -2496 -412 426 807 -793 -436 290 307 552 2373 2510 4892 -3532 -3008 -2745" />
    </vehicle>
    <vehicle id="car1625" type="car" depart="1137.50" departLane="best" departSpeed="max">
        <route edges="-5721 -5001 -4646 -3655 -2776 -2619 -1612 -1472 -1105 -927 -701 -422 426" />
    </vehicle>
    <vehicle id="bus65" type="bus_bus" depart="1137.50" departLane="best" departSpeed="max">
        <route edges="-2264 -1733 -279 -154 299 -412 426" />
    </vehicle>
    <vehicle id="car1626" type="car" depart="1138.20" departLane="best" departSpeed="max">
        <route edges="796 805 -928 934 -1942 2619 2776 3655 4646 5001" />
    </vehicle>
    <vehicle id="car1627" type="car" depart="1138.90" departLane="best" departSpeed="max">
        <route edges="144 -159 -280 -154 299 2496 3514 -3398 -3366 3372 5852" />
    </vehicle>
    <vehicle id="car1628" type="car" depart="1139.60" departLane="best" departSpeed="max">
        <route edges="279 -40 -22 -5 17 412 2496 3514 -3398 -3137" />
    </vehicle>
    <vehicle id="car1629" type="car" depart="1140.30" departLane="best" departSpeed="max">
        <route edges="-5484 -5016 -4206 4204 -3960 -2889 -2731 2483 -1951 -805 -735" />
    </vehicle>
    <vehicle id="car1630" type="car" depart="1141.00" departLane="best" departSpeed="max">
        <route edges="-2500 -2264 -1733 -279 -154 299 -412 -17" />
    </vehicle>
    <vehicle id="car1631" type="car" depart="1141.70" departLane="best" departSpeed="max">
        <route edges="-984 -28 -22 -5 17 422 701 927 1095 1607 1612 1942" />
    </vehicle>
    <vehicle id="car1632" type="car" depart="1142.40" departLane="best" departSpeed="max">
        <route edges="-1449 -152 154 279 1733 2264 -4781 -4533 -3986 3980" />
    </vehicle>
    <vehicle id="car1633" type="car" depart="1143.10" departLane="best" departSpeed="max">
        <route edges="-5615 -5352 -4892 -2510 -2373 2367 -3404 -3248 -2483 2731 2889 3960 -4204 -3675 3657 3910 3953" />
    </vehicle>
    <vehicle id="car1634" type="car" depart="1143.80" departLane="best" departSpeed="max">
        <route edges="-928 -802 -752 -749 -701 -422 412 2496 -3919 4523 4772" />
    </vehicle>
    <vehicle id="car1635" type="car" depart="1144.50" departLane="best" departSpeed="max">
        <route edges="-2261 -30 -22 -5 17 422 701 927 1095 1607 1610 2751 2776 3657 4203 5847" />
    </vehicle>
    <vehicle id="truck109" type="truck_truck" depart="1144.50" departLane="best" departSpeed="max">
        <route edges="-558 -307 -290 436 793 -807 -426 412 2496 3514 -3398 -3366 3372 5852" />
    </vehicle>
    <vehicle id="moto109" type="moto_motorcycle" depart="1144.50" departLane="best" departSpeed="max">
        <route edges="928 -805 -796 802 934 -1942 2619 2776 3655 4646 5001 5723" />
    </vehicle>
    <vehicle id="car1636" type="car" depart="1145.20" departLane="best" departSpeed="max">
        <route edges="-2751 -3129 3128 3366 3398 -3514 -3919 3927 3969 5224" />
    </vehicle>
    <vehicle id="car1637" type="car" depart="1145.90" departLane="best" departSpeed="max">
        <route edges="-3980 -3934 -2500" />
    </vehicle>
    <vehicle id="car1638" type="car" depart="1146.60" departLane="best" departSpeed="max">
        <route edges="-4775 -3892 -3512 3508 3888 3927 3969" />
    </vehicle>
    <vehicle id="car1639" type="car" depart="1147.30" departLane="best" departSpeed="max">
        <route edges="-5488 -5016 -4206 4204 -3960 -2889 -2731 2483 3248 3404 -2367 -552 -307 305" />
    </vehicle>
    <vehicle id="car1640" type="car" depart="1148.00" departLane="best" departSpeed="max">
        <route edges="3398 -3514 -2496 -412 422 701 927 1111 2725 2779 3129" />
    </vehicle>
    <vehicle id="car1641" type="car" depart="1148.70" departLane="best" departSpeed="max">
        <route edges="719 807 -793 1468 1504 -2367 -552 -307" />
    </vehicle>
    <vehicle id="car1642" type="car" depart="1149.40" departLane="best" departSpeed="max">
        <route edges="1607 1610 2751 2776 3655 4646 5001 5723" />
    </vehicle>
    <vehicle id="car1643" type="car" depart="1150.10" departLane="best" departSpeed="max">
        <route edges="-4659 -3953 -3946 -3655 -2776 -2619 -1612 -1472 -1105 -927 -701 -422 -17 7" />
    </vehicle>
    <vehicle id="car1644" type="car" depart="1150.80" departLane="best" departSpeed="max">
        <route edges="-2882 -1942 -1612 -1472 -1105" />
    </vehicle>
    <vehicle id="car1645" type="car" depart="1151.50" departLane="best" departSpeed="max">
        <route edges="-749 -701 -422 426 807 -793 -436 290 305" />
    </vehicle>
    <vehicle id="car1646" type="car" depart="1152.20" departLane="best" departSpeed="max">
        <route edges="279 -40 -22 159 174 290 307 552 2373 2510 4892 5352 5615" />
    </vehicle>
    <vehicle id="car1647" type="car" depart="1152.90" departLane="best" departSpeed="max">
        <route edges="-4644 -1504 -1468 -411 -7 5 159" />
    </vehicle>
    <vehicle id="car1648" type="car" depart="1153.60" departLane="best" departSpeed="max">
        <route edges="-305 -290 436 1468 1502 -1485 -928 934 -1942 2619 2776 3657 4203 -4647 -3953" />
    </vehicle>
    <vehicle id="car1649" type="car" depart="1154.30" departLane="best" departSpeed="max">
        <route edges="-3248 -1951 -805 -735 -703 -422 -17 5 22 40 3899 5228 5239" />
    </vehicle>
    <vehicle id="car1650" type="car" depart="1155.00" departLane="best" departSpeed="max">
        <route edges="3953 4647 -4203 -3657 -2776 -2751 -3129 3128 3392 5493" />
    </vehicle>
    <vehicle id="bus66" type="bus_bus" depart="1155.00" departLane="best" departSpeed="max">
        <route edges="-2993 -1485 -928 934 -1942 2619 2776 3675 4204 -3960" />
    </vehicle>
    <vehicle id="truck110" type="truck_truck" depart="1155.00" departLane="best" departSpeed="max">
        <route edges="-422 412 2496 -3919 4523 -4769 -3971" />
    </vehicle>
    <vehicle id="moto110" type="moto_motorcycle" depart="1155.00" departLane="best" departSpeed="max">
        <route edges="-3967 -3927 3919 -2496 -412 422 701 749 752 802 934 2882 -2731" />
    </vehicle>
    <vehicle id="car1651" type="car" depart="1155.70" departLane="best" departSpeed="max">
        <route edges="5352 5611 -3538 -3008 -2745 -2506 -2373 2367 -1504 1502 -1485 -928 968" />
    </vehicle>
    <vehicle id="car1652" type="car" depart="1156.40" departLane="best" departSpeed="max">
        <route edges="-5484 -5016 -4206 -3675 -2776 -2619 -1612 -1607 -1095 1111 3137" />
    </vehicle>
    <vehicle id="car1653" type="car" depart="1157.10" departLane="best" departSpeed="max">
        <route edges="-3969 -3927 3919 -2496 -412 422 701 749 752 802 968 2483 -1951" />
    </vehicle>
    <vehicle id="car1654" type="car" depart="1157.80" departLane="best" departSpeed="max">
        <route edges="-2725 -1111 1095 1607 1610 2751 2776 3655 4646" />
    </vehicle>
    <vehicle id="car1655" type="car" depart="1158.50" departLane="best" departSpeed="max">
        <route edges="-5493 -3392 -3128 -2779 -2725 -1111 -927 749 752 796 -735" />
    </vehicle>
    <vehicle id="car1656" type="car" depart="1159.20" departLane="best" departSpeed="max">
        <route edges="-2889 -2731 2483 -1951 -805 -735 -703 -422 412 2496 -3919 3927 3967" />
    </vehicle>
    <vehicle id="car1657" type="car" depart="1159.90" departLane="best" departSpeed="max">
        <route edges="-2731 2483 3248 3404 -1504 -1468 -411 -7 3 152 1449 3883 3888" />
    </vehicle>
    <vehicle id="car1658" type="car" depart="1160.60" departLane="best" departSpeed="max">
        <route edges="4647 -4203 -3657 -2776 -2619 1942 -934 928 1485 -1502 -1468 -411 -7" />
    </vehicle>
    <vehicle id="car1659" type="car" depart="1161.30" departLane="best" departSpeed="max">
        <route edges="-5479 -5005 -4646 -3655 -2776 -2619 -1612 -1472 -1105 -927 -701 -422 -17 3 152 1449 3883" />
    </vehicle>
    <vehicle id="car1660" type="car" depart="1162.00" departLane="best" departSpeed="max">
        <route edges="-3980 -3934 -1230 -984 -28 -22 159 174 290 307 552 2373 2506 2745 3018 3540" />
    </vehicle>
    <vehicle id="car1661" type="car" depart="1162.70" departLane="best" departSpeed="max">
        <route edges="-5852 -3372 3366 3398 -3514 -2496 -299 154 782 -972" />
    </vehicle>
    <vehicle id="car1662" type="car" depart="1163.40" departLane="best" departSpeed="max">
        <route edges="-1105 1095 1607 1612 1942 2882 2889 3960 -4204" />
    </vehicle>
    <vehicle id="car1663" type="car" depart="1164.10" departLane="best" departSpeed="max">
        <route edges="-3540 -3018 -2745 -2506 -2373 2367 -3404 -3248 -2483 2731 2889 3960 -4204 -3675 3657 3910 3953 4659" />
    </vehicle>
    <vehicle id="car1664" type="car" depart="1164.80" departLane="best" departSpeed="max">
        <route edges="-5239 -5228 -3899 -40 -22 -5 17 422 701 927 1095 1607 1610 2751 2776 3675 4206 5016 5488" />
    </vehicle>
    <vehicle id="car1665" type="car" depart="1165.50" departLane="best" departSpeed="max">
        <route edges="-2993 -1485 -928 934 -1942 2619 2776 3657 4203 -4647 4651" />
    </vehicle>
    <vehicle id="truck111" type="truck_truck" depart="1165.50" departLane="best" departSpeed="max">
        <route edges="422 703 719 807 -793 -436 290 305" />
    </vehicle>
    <vehicle id="moto111" type="moto_motorcycle" depart="1165.50" departLane="best" departSpeed="max">
        <route edges="3890 -3899 -279 -154 299 2496 3514 -3398 -3366 3392 5493" />
    </vehicle>
    <vehicle id="car1666" type="car" depart="1166.20" departLane="best" departSpeed="max">
        <route edges="4204 -3960 -2889 -2731 2483 3248 3404 -2367 2373 2510" />
    </vehicle>
    <vehicle id="car1667" type="car" depart="1166.90" departLane="best" departSpeed="max">
        <route edges="-5723 -5001 -4646 -3655 -2776 -2619 -1612 -1472 -1105 -927 -701 -422 -17 5 22 40 3899 -3890 -3512" />
    </vehicle>
    <vehicle id="car1668" type="car" depart="1167.60" departLane="best" departSpeed="max">
        <route edges="-796 802 968 2731 2889 3960 -4204 4206 5016 5488" />
    </vehicle>
    <vehicle id="car1669" type="car" depart="1168.30" departLane="best" departSpeed="max">
        <route edges="3971 4769 -4523 3919 -2496 -412 426 807 -793 -436 290 307 552 2373 2510 4892 -3532 -3008" />
    </vehicle>
    <vehicle id="car1670" type="car" depart="1169.00" departLane="best" departSpeed="max">
        <route edges="-5721 -5001 -4646 -3655 -2776 -2619 -1612 -1472 -1105 -927 -701 -422 -17 3 154 279 1733 2264 -4781 -4533" />
    </vehicle>
    <vehicle id="car1671" type="car" depart="1169.70" departLane="best" departSpeed="max">
        <route edges="426 807 -793 1468 1504 -2367" />
    </vehicle>
    <vehicle id="car1672" type="car" depart="1170.40" departLane="best" departSpeed="max">
        <route edges="-2264 -1733 3899 -3890 -3512 -1725 -1454" />
    </vehicle>
    <vehicle id="car1673" type="car" depart="1171.10" departLane="best" departSpeed="max">
        <route edges="-558 -307 -290 -174 -159 -280 782 1454 -1488" />
    </vehicle>
    <vehicle id="car1674" type="car" depart="1171.80" departLane="best" departSpeed="max">
        <route edges="-701 -422 -17 7 411 1468 1504" />
    </vehicle>
    <vehicle id="car1675" type="car" depart="1172.50" departLane="best" departSpeed="max">
        <route edges="-719 735 805 -928 934 -1942 2619 2776 3655 4646 5001 5721" />
    </vehicle>
    <vehicle id="bus67" type="bus_bus" depart="1172.50" departLane="best" departSpeed="max">
        <route edges="2725 2779 3129 2751" />
    </vehicle>
    <vehicle id="car1676" type="car" depart="1173.20" departLane="best" departSpeed="max">
        <route edges="-5723 -5001 -4646 -3655 -2776 -2751 -3129 3128" />
    </vehicle>
    <vehicle id="car1677" type="car" depart="1173.90" departLane="best" departSpeed="max">
        <route edges="984 1222 -30 -22 159 174 290 307 552 2373 2506 2745" />
    </vehicle>
    <vehicle id="car1678" type="car" depart="1174.60" departLane="best" departSpeed="max">
        <route edges="307 552 2367 -1504 -1468 -411 -7 3 154 782 -972" />
    </vehicle>
    <vehicle id="car1679" type="car" depart="1175.30" departLane="best" departSpeed="max">
        <route edges="-3540 -3018 -2745 -2506 2510 4892" />
    </vehicle>
    <vehicle id="car1680" type="car" depart="1176.00" departLane="best" departSpeed="max">
        <route edges="2745 3008 3532 -4892 -2510 -2373 2367 -3404 -3248 -2483 2731 2889 3960 -4204 -3675 3657 4203 -4647 4651 -5459 -5005" />
    </vehicle>
    <vehicle id="truck112" type="truck_truck" depart="1176.00" departLane="best" departSpeed="max">
        <route edges="-1488 -1449 -152 -3 5 22 30 -1222" />
    </vehicle>
    <vehicle id="moto112" type="moto_motorcycle" depart="1176.00" departLane="best" departSpeed="max">
        <route edges="-4659 -3953 -3946 -3655 -2776 -2751 -3129 3128 3366 3398 -3514 -3919 -3888 -3508 3512 3892 4775" />
    </vehicle>
    <vehicle id="car1681" type="car" depart="1176.70" departLane="best" departSpeed="max">
        <route edges="-5484 -5016 -4206 4204 -3960 -2889 -2731 2483 3248 -3402 2993" />
    </vehicle>
    <vehicle id="car1682" type="car" depart="1177.40" departLane="best" departSpeed="max">
        <route edges="-4781 -4533 -3986 -3934 -1230 -984 -28 40 -279 -154 299" />
    </vehicle>
    <vehicle id="car1683" type="car" depart="1178.10" departLane="best" departSpeed="max">
        <route edges="1502 -1485 -928 934 2882 2889 3960 -4204 4206 5016 5488" />
    </vehicle>
    <vehicle id="car1684" type="car" depart="1178.80" departLane="best" departSpeed="max">
        <route edges="3512 3890 -3899 -40 -22 -5 17 422 701 927 1095 1607 1610 2751 2776 3675" />
    </vehicle>
    <vehicle id="car1685" type="car" depart="1179.50" departLane="best" departSpeed="max">
        <route edges="-305 -290 436 1468 1502 2993" />
    </vehicle>
    <vehicle id="car1686" type="car" depart="1180.20" departLane="best" departSpeed="max">
        <route edges="-5352 -4892 -2510 -2373 -552 -307 -290 436 793 -807 -426 422 701 927 1111 3137 3398 -3514" />
    </vehicle>
    <vehicle id="car1687" type="car" depart="1180.90" departLane="best" departSpeed="max">
        <route edges="7 411 793 -807 -426 412 2496 -3919 3927 3967" />
    </vehicle>
    <vehicle id="car1688" type="car" depart="1181.60" departLane="best" departSpeed="max">
        <route edges="752 802 934 -1942 2619 2776 3655 3946 3953 4659" />
    </vehicle>
    <vehicle id="car1689" type="car" depart="1182.30" departLane="best" departSpeed="max">
        <route edges="-5493 -3392 -3128 3129 -1610 1612 1942 -934" />
    </vehicle>
    <vehicle id="car1690" type="car" depart="1183.00" departLane="best" departSpeed="max">
        <route edges="-3540 -3018 -2745 -2506 -2373 -552 -307 -290 -174 -159 22 28" />
    </vehicle>
    <vehicle id="car1691" type="car" depart="1183.70" departLane="best" departSpeed="max">
        <route edges="4775 -5228 -3899 -40 -22 -5 17 422 701 927 1095 1607 1612 1942 -934" />
    </vehicle>
    <vehicle id="car1692" type="car" depart="1184.40" departLane="best" departSpeed="max">
        <route edges="-5488 -5016 -4206 -3675 -2776 -2619 -1612 -1472 -1105 -927 -701 -422 412 2496" />
    </vehicle>
    <vehicle id="car1693" type="car" depart="1185.10" departLane="best" departSpeed="max">
        <route edges="-1607 -1095 -927 -701 703 735 805" />
    </vehicle>
    <vehicle id="car1694" type="car" depart="1185.80" departLane="best" departSpeed="max">
        <route edges="-4203 -3657 -2776 -2619 -1612 -1472 -1105 -927 -701 -422 426" />
    </vehicle>
    <vehicle id="car1695" type="car" depart="1186.50" departLane="best" departSpeed="max">
        <route edges="-5611 -5352 -4892 -2510 -2373 2367 -3404 -3248 -2483 2731 2889 3960 -4204 4206 5016 5484" />
    </vehicle>
    <vehicle id="truck113" type="truck_truck" depart="1186.50" departLane="best" departSpeed="max">
        <route edges="-1449 -152 -3 17 422 701 927 1095 1607 1610 2751 2776 3655 3946 3953 4647" />
    </vehicle>
    <vehicle id="moto113" type="moto_motorcycle" depart="1186.50" departLane="best" departSpeed="max">
        <route edges="5479 -5721 -5001 -4646 -3655 -2776 -2619 1942 -934 928 1485 -1502 -1468 -436 290 307 552 2367" />
    </vehicle>
    <vehicle id="car1696" type="car" depart="1187.20" departLane="best" departSpeed="max">
        <route edges="3892 4775 -5228 -3899 1733 2264 -4781 -4533" />
    </vehicle>
    <vehicle id="car1697" type="car" depart="1187.90" departLane="best" departSpeed="max">
        <route edges="-5723 -5001 -4646 -3655 -2776 -2751 -3129 3128 3366 3398 -3514 -3919 -3888 -3508" />
    </vehicle>
    <vehicle id="car1698" type="car" depart="1188.60" departLane="best" departSpeed="max">
        <route edges="1468 1504 -2367 -552 -307 -290 -174 -159 -280 782 -972" />
    </vehicle>
    <vehicle id="car1699" type="car" depart="1189.30" departLane="best" departSpeed="max">
        <route edges="1468 1504 -3404 -3248 -2483 2731 2889 3960 -4204 4206 5016 5488" />
    </vehicle>
    <vehicle id="car1700" type="car" depart="1190.00" departLane="best" departSpeed="max">
        <route edges="-5608 -3982 -3934 -1230 -984 -28 -22 -5 17 422 701 927 1111" />
    </vehicle>
    <vehicle id="bus68" type="bus_bus" depart="1190.00" departLane="best" departSpeed="max">
        <route edges="1222 -30 -22 -5" />
    </vehicle>
    <vehicle id="car1701" type="car" depart="1190.70" departLane="best" departSpeed="max">
        <route edges="4775 -5228 -3899 -40 -22 -5 3" />
    </vehicle>
    <vehicle id="car1702" type="car" depart="1191.40" departLane="best" departSpeed="max">
        <route edges="-5493 -3392 3366 -3137 2725 2779" />
    </vehicle>
    <vehicle id="car1703" type="car" depart="1192.10" departLane="best" departSpeed="max">
        <route edges="-793 -411 -7 3 299" />
    </vehicle>
    <vehicle id="car1704" type="car" depart="1192.80" departLane="best" departSpeed="max">
        <route edges="-2993 -1502 -1468 793 -807 -426 412 2496 3514 -3398" />
    </vehicle>
    <vehicle id="car1705" type="car" depart="1193.50" departLane="best" departSpeed="max">
        <route edges="-2367 -552 -307 -290 436 1468 1502 -1485 -928 934 -1942 2619 2776 3655 3946 3953" />
    </vehicle>
    <vehicle id="car1706" type="car" depart="1194.20" departLane="best" departSpeed="max">
        <route edges="-3538 -3008 -2745 -2506 -2373 2367 -3404 -3248 -2483 2731 2889 3960 -4204 -3675 3657 3910 -3946 -3655" />
    </vehicle>
    <vehicle id="car1707" type="car" depart="1194.90" departLane="best" departSpeed="max">
        <route edges="-4651 4647 -4203 -3657 3675 4204 -3960 -2889 -2731 2483 3248 3404 4644" />
    </vehicle>
    <vehicle id="car1708" type="car" depart="1195.60" departLane="best" departSpeed="max">
        <route edges="-28 40 -279 -154 299 2496 -3919 4523 -4769 -3971" />
    </vehicle>
    <vehicle id="car1709" type="car" depart="1196.30" departLane="best" departSpeed="max">
        <route edges="3514 -3398 -3137 -1111 -927 -701 -422 -17 7 411 1468 1504 4644" />
    </vehicle>
    <vehicle id="car1710" type="car" depart="1197.00" departLane="best" departSpeed="max">
        <route edges="-5493 -3392 -3128 3129 2751 2776" />
    </vehicle>
    <vehicle id="truck114" type="truck_truck" depart="1197.00" departLane="best" departSpeed="max">
        <route edges="3398 -3514 -2496 -412 422 701 927 1095 1607 1610 2751 2776 3655 4646 5001" />
    </vehicle>
    <vehicle id="moto114" type="moto_motorcycle" depart="1197.00" departLane="best" departSpeed="max">
        <route edges="-5345 -3982 -3934 -1230 -984 -28 40 -279 -154 152 1449 3883" />
    </vehicle>
    <vehicle id="car1711" type="car" depart="1197.70" departLane="best" departSpeed="max">
        <route edges="3892 4775 -5228 -3899 -40 -22 -5 17 422 703 735 805 1485 -1502 -1468" />
    </vehicle>
    <vehicle id="car1712" type="car" depart="1198.40" departLane="best" departSpeed="max">
        <route edges="-159 -280 -154 299 2496 3514" />
    </vehicle>
    <vehicle id="car1713" type="car" depart="1199.10" departLane="best" departSpeed="max">
        <route edges="-305 -290 436 1468 1502 -1485 -928 934 -1942 2619 2776 3657 3910" />
    </vehicle>
    <vehicle id="car1714" type="car" depart="1199.80" departLane="best" departSpeed="max">
        <route edges="-152 154 782 1454 1725 3512" />
    </vehicle>
    <vehicle id="car1715" type="car" depart="1200.50" departLane="best" departSpeed="max">
        <route edges="-1725 -1454 -782 280 -5 7 411 -436" />
    </vehicle>
    <vehicle id="car1716" type="car" depart="1201.20" departLane="best" departSpeed="max">
        <route edges="-3137 -1111 -927 -701 703 719" />
    </vehicle>
    <vehicle id="car1717" type="car" depart="1201.90" departLane="best" departSpeed="max">
        <route edges="-752 -718 735 805 1485 3402" />
    </vehicle>
    <vehicle id="car1718" type="car" depart="1202.60" departLane="best" departSpeed="max">
        <route edges="-1454 -782 280 159 174 436 1468 1504 4644" />
    </vehicle>
    <vehicle id="car1719" type="car" depart="1203.30" departLane="best" departSpeed="max">
        <route edges="1488 -1454 -782 280 159 174 290 307 552 2373 2506 2745 3008 3532 -4892" />
    </vehicle>
    <vehicle id="car1720" type="car" depart="1204.00" departLane="best" departSpeed="max">
        <route edges="-2496 -412 426 807 -793 -436 290 307 552 2373" />
    </vehicle>
    <vehicle id="car1721" type="car" depart="1204.70" departLane="best" departSpeed="max">
        <route edges="968 2483 3248 3404 -2367 -552 558" />
    </vehicle>
    <vehicle id="car1722" type="car" depart="1205.40" departLane="best" departSpeed="max">
        <route edges="-307 -290 436 1468 1504 -3404 -3248 -2483 2731 2889 3960 -4204 4206 5016 5484" />
    </vehicle>
    <vehicle id="car1723" type="car" depart="1206.10" departLane="best" departSpeed="max">
        <route edges="-782 -154 299 2496 -3919 3927 3969 5224" />
    </vehicle>
    <vehicle id="car1724" type="car" depart="1206.80" departLane="best" departSpeed="max">
        <route edges="3657 3910 -3946 -3655 3675 4204 -3960 -2889 -2731 2483 3248 3404 -2367 2373 2510 4892 -3532" />
    </vehicle>
    <vehicle id="car1725" type="car" depart="1207.50" departLane="best" departSpeed="max">
        <route edges="1485 3402 -3248 -2483 2731 2889 3960 -4204 -3675 3657 4203 -4647 4651 -5459 -5005 -4646" />
    </vehicle>
    <vehicle id="bus69" type="bus_bus" depart="1207.50" departLane="best" departSpeed="max">
        <route edges="152 972 -782 279 1733 2264 -4781 4785 -5345" />
    </vehicle>
    <vehicle id="truck115" type="truck_truck" depart="1207.50" departLane="best" departSpeed="max">
        <route edges="1095 1607 1612 1942 -934 928 1485 -1502 1504 -2367 2373 2506 2745 3008 3532" />
    </vehicle>
    <vehicle id="moto115" type="moto_motorcycle" depart="1207.50" departLane="best" departSpeed="max">
        <route edges="3927 3971 4769 -4523 3919 -2496 -412 426" />
    </vehicle>
    <vehicle id="car1726" type="car" depart="1208.20" departLane="best" departSpeed="max">
        <route edges="2510 4892 -3532 -3008 -2745 -2506 -2373 -552 -307 -290 436 -411 -7 17 426 807 -793" />
    </vehicle>
    <vehicle id="car1727" type="car" depart="1208.90" departLane="best" departSpeed="max">
        <route edges="-5484 -5016 -4206 4204 -3960 -2889 -2731 2483 3248 3404 -2367 2373 2506 2745 3018 3540" />
    </vehicle>
    <vehicle id="car1728" type="car" depart="1209.60" departLane="best" departSpeed="max">
        <route edges="-3546 -3018 -2745 -2506 -2373 -552 -307 -290 436 -411 -7 3 152 1449" />
    </vehicle>
    <vehicle id="car1729" type="car" depart="1210.30" departLane="best" departSpeed="max">
        <route edges="-2776 -2619 -1612 -1472 -1105 -927 -701 -422 -17 5 22 40 3899 5228 -4775 -3892" />
    </vehicle>
    <vehicle id="car1730" type="car" depart="1211.00" departLane="best" departSpeed="max">
        <route edges="3971 4769 -4523 3919 -2496 -412 422 703 735 805 1485 2993" />
    </vehicle>
    <vehicle id="car1731" type="car" depart="1211.70" departLane="best" departSpeed="max">
        <route edges="-5224 -3969 -3927 3919 -2496 -412 422 701 927 1095 1607 1610 -3129" />
    </vehicle>
    <vehicle id="car1732" type="car" depart="1212.40" departLane="best" departSpeed="max">
        <route edges="-807 -426 -17 5 -280 782 -972 -152" />
    </vehicle>
    <vehicle id="car1733" type="car" depart="1213.10" departLane="best" departSpeed="max">
        <route edges="3137 3398 -3514 -2496 -412 422 703 735 805 1485 2993" />
    </vehicle>
    <vehicle id="car1734" type="car" depart="1213.80" departLane="best" departSpeed="max">
        <route edges="-279 280 -5 17 422 701 927 1111 2725 2779" />
    </vehicle>
    <vehicle id="car1735" type="car" depart="1214.50" departLane="best" departSpeed="max">
        <route edges="-290 436 1468 1504 -2367 2373 2506 2745 3018 3546" />
    </vehicle>
    <vehicle id="car1736" type="car" depart="1215.20" departLane="best" departSpeed="max">
        <route edges="3888 3919 -2496 -412 426 807 -793 -436 290 307 552 2373 2510 4892 5352 5615" />
    </vehicle>
    <vehicle id="car1737" type="car" depart="1215.90" departLane="best" departSpeed="max">
        <route edges="307 552 2367 -1504 -1468 793 -807 -426 412 2496 -3919 3927 3967" />
    </vehicle>
    <vehicle id="car1738" type="car" depart="1216.60" departLane="best" departSpeed="max">
        <route edges="-5611 -5352 -4892 -2510 -2373 -552 -307 -290 436 793 -807 -426 422 701 927 1095" />
    </vehicle>
    <vehicle id="car1739" type="car" depart="1217.30" departLane="best" departSpeed="max">
        <route edges="-3546 -3018 -2745 -2506 -2373 -552 -307 -290 -174 -159 -280 279 3899 5228 5239" />
    </vehicle>
    <vehicle id="car1740" type="car" depart="1218.00" departLane="best" departSpeed="max">
        <route edges="3366 3398 -3514 -2496 -412 -17 5 22 28 984 1230" />
    </vehicle>
    <vehicle id="truck116" type="truck_truck" depart="1218.00" departLane="best" departSpeed="max">
        <route edges="-5239 -5228 -3899 -40 -22 -5 17 422 701 927 1095 1607 1610 2751 2776 3657 4203" />
    </vehicle>
    <vehicle id="moto116" type="moto_motorcycle" depart="1218.00" departLane="best" departSpeed="max">
        <route edges="-2619 -1612 -1472 -1105 -927 -701 -422 -17 5 -280" />
    </vehicle>
    <vehicle id="car1741" type="car" depart="1218.70" departLane="best" departSpeed="max">
        <route edges="-719 735 805 -928 934 -1942 2619 2776 3655 3946 3953 4659" />
    </vehicle>
    <vehicle id="car1742" type="car" depart="1219.40" departLane="best" departSpeed="max">
        <route edges="290 307 552 2367 -3404 -3248 -2483 2731 2889 3960 -4204 4206" />
    </vehicle>
    <vehicle id="car1743" type="car" depart="1220.10" departLane="best" departSpeed="max">
        <route edges="-2725 -1111 -927 -701 -422 412 -299 -3" />
    </vehicle>
    <vehicle id="car1744" type="car" depart="1220.80" departLane="best" departSpeed="max">
        <route edges="-5488 -5016 -4206 -3675 -2776 -2619 -1612 -1472 -1105 -927 -701 -422 -17 5 22 40 1733 2264 -4781 4785 -5345 -3982" />
    </vehicle>
    <vehicle id="car1745" type="car" depart="1221.50" departLane="best" departSpeed="max">
        <route edges="3971 4769 -4523 3919 -2496 -412 426 807 -793 -436 290 307 552 2373 2506 2745 3008 3532 -4892" />
    </vehicle>
    <vehicle id="car1746" type="car" depart="1222.20" departLane="best" departSpeed="max">
        <route edges="4203 -4647 -3953 -3946 -3655 -2776 -2619 -1612 -1472 -1105 -927 -701 -422 -17 3 154" />
    </vehicle>
    <vehicle id="car1747" type="car" depart="1222.90" departLane="best" departSpeed="max">
        <route edges="-3392 3366 3398 -3514 -3919 4523" />
    </vehicle>
    <vehicle id="car1748" type="car" depart="1223.60" departLane="best" departSpeed="max">
        <route edges="3366 3398 -3514 -2496 -412 426 807 -793 -436 290 307 552 2373 2506 2745 3008 3532" />
    </vehicle>
    <vehicle id="car1749" type="car" depart="1224.30" departLane="best" departSpeed="max">
        <route edges="-28 40 -279 -154 299 2496 3514 -3398 -3137 -1111" />
    </vehicle>
    <vehicle id="car1750" type="car" depart="1225.00" departLane="best" departSpeed="max">
        <route edges="1472 -1607 -1095 -927 -701 -422 -17 7 411" />
    </vehicle>
    <vehicle id="bus70" type="bus_bus" depart="1225.00" departLane="best" departSpeed="max">
        <route edges="-5493 -3392 3366 3398 -3514 -2496 -299 154 279 1733 2264" />
    </vehicle>
    <vehicle id="car1751" type="car" depart="1225.70" departLane="best" departSpeed="max">
        <route edges="-40 -22 -5 17 422 703 735 805 1951 -2483 -968" />
    </vehicle>
    <vehicle id="car1752" type="car" depart="1226.40" departLane="best" departSpeed="max">
        <route edges="-3018 -2745 -2506 -2373 -552 -307 -290 436 793 -807 -426 412 2496 -3919 3927 3967" />
    </vehicle>
    <vehicle id="car1753" type="car" depart="1227.10" departLane="best" departSpeed="max">
        <route edges="-3890 -3512 3508 3888 3919 3514 -3398 -3366 3392 5493" />
    </vehicle>
    <vehicle id="car1754" type="car" depart="1227.80" departLane="best" departSpeed="max">
        <route edges="-5224 -3969 -3927 -3888 -3508 -1725 -1454 -972" />
    </vehicle>
    <vehicle id="car1755" type="car" depart="1228.50" departLane="best" departSpeed="max">
        <route edges="-3960 -2889 -2731 2483 -1951 -805 -735 -703 -422 -17 5 22 28 984 1230 3934 3982" />
    </vehicle>
    <vehicle id="truck117" type="truck_truck" depart="1228.50" departLane="best" departSpeed="max">
        <route edges="-4772 -4523 3919 3514 -3398 -3366 -3128 3129 2751 2776 3657 4203 5847" />
    </vehicle>
    <vehicle id="moto117" type="moto_motorcycle" depart="1228.50" departLane="best" departSpeed="max">
        <route edges="552 2367 -1504 -1468 -411 -7 3 152 1449 3883 -3508 3512 3892 4775 -5228" />
    </vehicle>
    <vehicle id="car1756" type="car" depart="1229.20" departLane="best" departSpeed="max">
        <route edges="2882 -2731 2483 -1951 -805 -735 -703 -422 -17 5 159" />
    </vehicle>
    <vehicle id="car1757" type="car" depart="1229.90" departLane="best" departSpeed="max">
        <route edges="-4659 -3953 -3946 -3655 -2776 -2751 -3129 3128 3366" />
    </vehicle>
    <vehicle id="car1758" type="car" depart="1230.60" departLane="best" departSpeed="max">
        <route edges="-3890 -3512 3508 3888 3919 3514 -3398 -3366 -3128 3129 2751 2776 3655 4646 5001 5721 -5479" />
    </vehicle>
    <vehicle id="car1759" type="car" depart="1231.30" departLane="best" departSpeed="max">
        <route edges="-4644 -2367 -552 -307 -290 436" />
    </vehicle>
    <vehicle id="car1760" type="car" depart="1232.00" departLane="best" departSpeed="max">
        <route edges="2751 -2619 -1612 1610 -3129 3128 3392 5493" />
    </vehicle>
    <vehicle id="car1761" type="car" depart="1232.70" departLane="best" departSpeed="max">
        <route edges="1485 -1502 -1468 793 -807 -426 412 2496 -3919 3927 3971 4769" />
    </vehicle>
    <vehicle id="car1762" type="car" depart="1233.40" departLane="best" departSpeed="max">
        <route edges="-5352 -4892 -2510 -2373 -552 -307 -290 436 793 -807 -426 422" />
    </vehicle>
    <vehicle id="car1763" type="car" depart="1234.10" departLane="best" departSpeed="max">
        <route edges="-305 -290 436 793 -807 -426 412 2496 -3919 4523 -4769 -3971 -3927" />
    </vehicle>
    <vehicle id="car1764" type="car" depart="1234.80" departLane="best" departSpeed="max">
        <route edges="-4892 -2510 -2373 -552 -307 -290 436 -411 -7 3 152 972 -782" />
    </vehicle>
    <vehicle id="car1765" type="car" depart="1235.50" departLane="best" departSpeed="max">
        <route edges="-5723 -5001 -4646 -3655 3675 4206" />
    </vehicle>
    <vehicle id="car1766" type="car" depart="1236.20" departLane="best" departSpeed="max">
        <route edges="-2506 -2373 -552 -307" />
    </vehicle>
    <vehicle id="car1767" type="car" depart="1236.90" departLane="best" departSpeed="max">
        <route edges="-1942 2619 2776 3657 4203 -4647 -3953" />
    </vehicle>
    <vehicle id="car1768" type="car" depart="1237.60" departLane="best" departSpeed="max">
        <route edges="-2373 -552 -307 -290 -174 -159 -280 782 -972 -152" />
    </vehicle>
    <vehicle id="car1769" type="car" depart="1238.30" departLane="best" departSpeed="max">
        <route edges="-4772 -4523 3919 -2496 -412 422 701 927" />
    </vehicle>
    <vehicle id="car1770" type="car" depart="1239.00" departLane="best" departSpeed="max">
        <route edges="-807 -719 735 805 1951 3248 3404 -2367 2373 2506 2745 3008" />
    </vehicle>
    <vehicle id="truck118" type="truck_truck" depart="1239.00" departLane="best" departSpeed="max">
        <route edges="-719 -703 -422 -17 5 22 28 984 1230 3934 3980" />
    </vehicle>
    <vehicle id="moto118" type="moto_motorcycle" depart="1239.00" departLane="best" departSpeed="max">
        <route edges="-2264 -1733 -279 -154 -3 17 422 701 927 1095 1607 1610 -3129" />
    </vehicle>
    <vehicle id="car1771" type="car" depart="1239.70" departLane="best" departSpeed="max">
        <route edges="2373 2506 2745 3018 3546" />
    </vehicle>
    <vehicle id="car1772" type="car" depart="1240.40" departLane="best" departSpeed="max">
        <route edges="-3512 3508 3888 3927 3967" />
    </vehicle>
    <vehicle id="car1773" type="car" depart="1241.10" departLane="best" departSpeed="max">
        <route edges="3508 -3883 -1449 972 -782 280 -5" />
    </vehicle>
    <vehicle id="car1774" type="car" depart="1241.80" departLane="best" departSpeed="max">
        <route edges="-1502 1504 -2367 2373 2506 2745 3018 3546" />
    </vehicle>
    <vehicle id="car1775" type="car" depart="1242.50" departLane="best" departSpeed="max">
        <route edges="-305 307 552 2367 -1504" />
    </vehicle>
    <vehicle id="bus71" type="bus_bus" depart="1242.50" departLane="best" departSpeed="max">
        <route edges="4785 -5345 -3982 -3934 -1230 -984 -28 40 -279 -154 299 2496 -3919 4523 4772" />
    </vehicle>
    <vehicle id="car1776" type="car" depart="1243.20" departLane="best" departSpeed="max">
        <route edges="-3655 -2776 -2619 -1612 -1607 -1095" />
    </vehicle>
    <vehicle id="car1777" type="car" depart="1243.90" departLane="best" departSpeed="max">
        <route edges="-305 -290 436 -411 -7 3 152 972" />
    </vehicle>
    <vehicle id="car1778" type="car" depart="1244.60" departLane="best" departSpeed="max">
        <route edges="3128 3366 3398 -3514 -2496 -412 -17 7 411 793 -807" />
    </vehicle>
    <vehicle id="car1779" type="car" depart="1245.30" departLane="best" departSpeed="max">
        <route edges="-4775 -3892 -3512 -1725 -1454 -782 280 159 174 290 307 552 2373 2506 2745 3018 3540" />
    </vehicle>
    <vehicle id="car1780" type="car" depart="1246.00" departLane="best" departSpeed="max">
        <route edges="-5608 -3982 -3934 -1230 -984 -28 -22 -5 17 422 701 927 1095 1607 1610 2751 2776 3655 3946 3953 4659" />
    </vehicle>
    <vehicle id="car1781" type="car" depart="1246.70" departLane="best" departSpeed="max">
        <route edges="-22 159 174 290 307 552 2373 2510 4892 -3532 -3008 -2745 -2506" />
    </vehicle>
    <vehicle id="car1782" type="car" depart="1247.40" departLane="best" departSpeed="max">
        <route edges="-3967 -3927 3919 3514 -3398 -3366 -3128 3129 2751 2776 3675 4206 5016 5484" />
    </vehicle>
    <vehicle id="car1783" type="car" depart="1248.10" departLane="best" departSpeed="max">
        <route edges="4892 -3532 -3008 -2745 -2506 -2373 2367 -3404 -3248 -2483 -968 -802" />
    </vehicle>
    <vehicle id="car1784" type="car" depart="1248.80" departLane="best" departSpeed="max">
        <route edges="735 805 1485 -1502 -1468 -411 -7 3 154 279 3899 5228 -4775" />
    </vehicle>
    <vehicle id="car1785" type="car" depart="1249.50" departLane="best" departSpeed="max">
        <route edges="-796 -752 -749 -701 -422 412 2496 -3919 -3888 -3883" />
    </vehicle>
    <vehicle id="truck119" type="truck_truck" depart="1249.50" departLane="best" departSpeed="max">
        <route edges="-5615 -5352 -4892 -2510 -2373 2367 -1504 1502 -1485 -928 934 -1942 -1612 1610 -3129 -2779" />
    </vehicle>
    <vehicle id="moto119" type="moto_motorcycle" depart="1249.50" departLane="best" departSpeed="max">
        <route edges="-1468 -436 290 305" />
    </vehicle>
    <vehicle id="car1786" type="car" depart="1250.20" departLane="best" departSpeed="max">
        <route edges="5345 -4785 4781 -2264 -1733 -279 -154 299 2496 3514" />
    </vehicle>
    <vehicle id="car1787" type="car" depart="1250.90" departLane="best" departSpeed="max">
        <route edges="-3910 -3657 -2776 -2619 -1612 -1472 -1105 -927 -701 -422 -17 3 152" />
    </vehicle>
    <vehicle id="car1788" type="car" depart="1251.60" departLane="best" departSpeed="max">
        <route edges="-2751 -1610 -1607 -1095 -927 -701 -422 -17 5 22 40 1733 -2261" />
    </vehicle>
    <vehicle id="car1789" type="car" depart="1252.30" departLane="best" departSpeed="max">
        <route edges="-3971 -3927 3919 3514 -3398 -3366 3372 5852" />
    </vehicle>
    <vehicle id="car1790" type="car" depart="1253.00" departLane="best" departSpeed="max">
        <route edges="3404 -1504 -1468 793 -807 -719 718" />
    </vehicle>
    <vehicle id="car1791" type="car" depart="1253.70" departLane="best" departSpeed="max">
        <route edges="4203 -4647 -3953 -3946 -3655 -2776 -2619 -1612 -1472 -1105 -927 -701 -422 -17 5 22 28 984 1230 3934 3982 5345" />
    </vehicle>
    <vehicle id="car1792" type="car" depart="1254.40" departLane="best" departSpeed="max">
        <route edges="-5852 -3372 -3128 3129 2751 2776 3675 4204" />
    </vehicle>
    <vehicle id="car1793" type="car" depart="1255.10" departLane="best" departSpeed="max">
        <route edges="752 802 928 1485 3402" />
    </vehicle>
    <vehicle id="car1794" type="car" depart="1255.80" departLane="best" departSpeed="max">
        <route edges="3008 3532 -4892 -2510 -2373 -552 -307 -290 436 793 -807 -426 412 2496 -3919 4523 4772" />
    </vehicle>
    <vehicle id="car1795" type="car" depart="1256.50" departLane="best" departSpeed="max">
        <route edges="735 805 1951 3248 3404 -2367 2373 2506" />
    </vehicle>
    <vehicle id="car1796" type="car" depart="1257.20" departLane="best" departSpeed="max">
        <route edges="-5484 -5016 -4206 4204 -3960 -2889 -2731 2483 3248 3404 -2367 2373 2506 2745 3018 3540" />
    </vehicle>
    <vehicle id="car1797" type="car" depart="1257.90" departLane="best" departSpeed="max">
        <route edges="-1485 -805 -735 -703 -422 -17 5 22 40 -279" />
    </vehicle>
    <vehicle id="car1798" type="car" depart="1258.60" departLane="best" departSpeed="max">
        <route edges="-1951 -805 -735 -703 -422 412 2496 -3919 3927" />
    </vehicle>
    <vehicle id="car1799" type="car" depart="1259.30" departLane="best" departSpeed="max">
        <route edges="968 2483 -1951 -805 -735 -703 -422 -17 5 22 28 984 1230 3934 3980" />
    </vehicle>
    <vehicle id="car1800" type="car" depart="1260.00" departLane="best" departSpeed="max">
        <route edges="-3546 -3018 -2745 -2506 -2373 2367 -3404 -3248 -2483 2731 2889 3960 -4204 -3675 3655 4646 5005 5479 -5721" />
    </vehicle>
    <vehicle id="bus72" type="bus_bus" depart="1260.00" departLane="best" departSpeed="max">
        <route edges="-5723 -5001 -4646 -3655 3675 4206 5016 5488" />
    </vehicle>
    <vehicle id="truck120" type="truck_truck" depart="1260.00" departLane="best" departSpeed="max">
        <route edges="-5615 -5352 -4892 -2510 -2373 2367 -3404 -3248 -2483 2731 2889 3960 -4204 -3675 3655 4646 5001 5723" />
    </vehicle>
    <vehicle id="moto120" type="moto_motorcycle" depart="1260.00" departLane="best" departSpeed="max">
        <route edges="1105 1472 1612 1942 -934 928 1485 -1502 1504 -2367 2373 2506 2745 3008 3532 -4892" />
    </vehicle>
    <vehicle id="car1801" type="car" depart="1260.70" departLane="best" departSpeed="max">
        <route edges="-1222 -984 -28 -22 -5 17 422 701 927 1095 1607 1610 2751 2776 3675 4206 5016 5484" />
    </vehicle>
    <vehicle id="car1802" type="car" depart="1261.40" departLane="best" departSpeed="max">
        <route edges="-3883 -1449 -152 -3 7 411 1468 1504 -2367 2373 2506 2745 3008 3532 -4892 -2510" />
    </vehicle>
    <vehicle id="car1803" type="car" depart="1262.10" departLane="best" departSpeed="max">
        <route edges="159 174 436 1468 1502 -1485 -928 934 -1942 2619 2776 3655 4646 5005 5479" />
    </vehicle>
    <vehicle id="car1804" type="car" depart="1262.80" departLane="best" departSpeed="max">
        <route edges="-2367 -552 -307 -290 436 1468 1502 -1485 -928 934 -1942 2619 2776 3657 4203 5847" />
    </vehicle>
    <vehicle id="car1805" type="car" depart="1263.50" departLane="best" departSpeed="max">
        <route edges="-5488 -5016 -4206 -3675 -2776 -2619 -1612 -1472 -1105 -927" />
    </vehicle>
    <vehicle id="car1806" type="car" depart="1264.20" departLane="best" departSpeed="max">
        <route edges="4533 4781 -2264 -1733 -279 -154 -3 17 422 701 927 1095 1607 1610 2751 2776 3657 4203 -4647" />
    </vehicle>
    <vehicle id="car1807" type="car" depart="1264.90" departLane="best" departSpeed="max">
        <route edges="5721 -5479 -5005 -4646 -3655 -2776 -2619 -1612 -1472 -1105 -927 -701 -422 -17 5 22 28 984 1230 3934 3986" />
    </vehicle>
    <vehicle id="car1808" type="car" depart="1265.60" departLane="best" departSpeed="max">
        <route edges="4781 -2264 -1733 -279 280 159 174 290" />
    </vehicle>
    <vehicle id="car1809" type="car" depart="1266.30" departLane="best" departSpeed="max">
        <route edges="-3508 -1725 -1454 -782 280 -5 17 422 701 927 1095 1607 1610 2751 2776 3655 3946 3953 4659" />
    </vehicle>
    <vehicle id="car1810" type="car" depart="1267.00" departLane="best" departSpeed="max">
        <route edges="412 2496 -3919 -3888 -3508 3512 3890 -3899" />
    </vehicle>
    <vehicle id="car1811" type="car" depart="1267.70" departLane="best" departSpeed="max">
        <route edges="-2751 -1610 1612 2619 2776 3655 4646 5001 5723" />
    </vehicle>
    <vehicle id="car1812" type="car" depart="1268.40" departLane="best" departSpeed="max">
        <route edges="1607 -1472 -1105 -927 -701 -422 412 2496 -3919 3927 3971" />
    </vehicle>
    <vehicle id="car1813" type="car" depart="1269.10" departLane="best" departSpeed="max">
        <route edges="-807 -426 412 2496 -3919 -3888 -3508 3512 3892 4775" />
    </vehicle>
    <vehicle id="car1814" type="car" depart="1269.80" departLane="best" departSpeed="max">
        <route edges="-5723 -5001 -4646 -3655 -2776 -2619 1942 -934 928 1485 -1502 -1468 -436 -174 -159" />
    </vehicle>
    <vehicle id="car1815" type="car" depart="1270.50" departLane="best" departSpeed="max">
        <route edges="-5493 -3392 3366 3398 -3514 -3919 -3888 -3508 3512 3890" />
    </vehicle>
    <vehicle id="truck121" type="truck_truck" depart="1270.50" departLane="best" departSpeed="max">
        <route edges="-3532 -3008 -2745 -2506 -2373 -552 -307 -290 436 793 -807 -426" />
    </vehicle>
    <vehicle id="moto121" type="moto_motorcycle" depart="1270.50" departLane="best" departSpeed="max">
        <route edges="1725 3508 3888 3919 -2496 -412 422 701 927 1105 1472 -1607 -1095" />
    </vehicle>
    <vehicle id="car1816" type="car" depart="1271.20" departLane="best" departSpeed="max">
        <route edges="-552 -307 -290 436 793 -807 -426 422 701 927" />
    </vehicle>
    <vehicle id="car1817" type="car" depart="1271.90" departLane="best" departSpeed="max">
        <route edges="4646 5005 5459 -4651 4647 -4203 -3657 3675 4204 -3960 -2889 -2731 2483 3248 3404 -2367 -552 558" />
    </vehicle>
    <vehicle id="car1818" type="car" depart="1272.60" departLane="best" departSpeed="max">
        <route edges="-5493 -3392 3366 3398 -3514 -2496 -412 422 701 927" />
    </vehicle>
    <vehicle id="car1819" type="car" depart="1273.30" departLane="best" departSpeed="max">
        <route edges="4892 -3532 -3008 -2745 -2506 -2373 -552 -307 -290 -174 -159 22 28 984 1230 3934 3982 5345 -4785" />
    </vehicle>
    <vehicle id="car1820" type="car" depart="1274.00" departLane="best" departSpeed="max">
        <route edges="-3540 -3018 3008 3532" />
    </vehicle>
    <vehicle id="car1821" type="car" depart="1274.70" departLane="best" departSpeed="max">
        <route edges="-17 5 22 40 3899 5228 5239" />
    </vehicle>
    <vehicle id="car1822" type="car" depart="1275.40" departLane="best" departSpeed="max">
        <route edges="-5488 -5016 -4206 4204 -3960 -2889 -2731 2483 3248 3404 -1504 -1468 -436 290 307" />
    </vehicle>
    <vehicle id="car1823" type="car" depart="1276.10" departLane="best" departSpeed="max">
        <route edges="-558 -307 -290 436 793 -807 -426 422 701 927 1105 1472" />
    </vehicle>
    <vehicle id="car1824" type="car" depart="1276.80" departLane="best" departSpeed="max">
        <route edges="802 968 2731 2889 3960 -4204 4206" />
    </vehicle>
    <vehicle id="car1825" type="car" depart="1277.50" departLane="best" departSpeed="max">
        <route edges="-5484 -5016 -4206 -3675 -2776 -2619 -1612 -1472 -1105 -927 -701 -422 412" />
    </vehicle>
    <vehicle id="bus73" type="bus_bus" depart="1277.50" departLane="best" departSpeed="max">
        <route edges="-805 -796 802 928 1485 -1502 1504 4644" />
    </vehicle>
    <vehicle id="car1826" type="car" depart="1278.20" departLane="best" departSpeed="max">
        <route edges="-1230 -984 -28 40 -279 -154 299 2496 -3919" />
    </vehicle>
    <vehicle id="car1827" type="car" depart="1278.90" departLane="best" departSpeed="max">
        <route edges="-807 -426 412 2496 -3919 3927 3971 4769 -4523" />
    </vehicle>
    <vehicle id="car1828" type="car" depart="1279.60" departLane="best" departSpeed="max">
        <route edges="-5723 -5001 -4646 -3655 -2776 -2619 -1612 -1472 -1105 -927 -701 -422 -17 5 -280 279 -40" />
    </vehicle>
    <vehicle id="car1829" type="car" depart="1280.30" departLane="best" departSpeed="max">
        <route edges="-4659 -3953 -3946 -3655 -2776 -2619 1942 -934 928 1485 -1502 -1468 -436 290" />
    </vehicle>
    <vehicle id="car1830" type="car" depart="1281.00" departLane="best" departSpeed="max">
        <route edges="-3538 -3008 -2745 -2506 -2373 -552 -307 -290 436 793 -807 -426 422" />
    </vehicle>
    <vehicle id="truck122" type="truck_truck" depart="1281.00" departLane="best" departSpeed="max">
        <route edges="-3960 -2889 -2731 2483 3248 3404 -1504 -1468 -411 -7 3 154 279 1733 2264 -4781 4785 -5345 -3982" />
    </vehicle>
    <vehicle id="moto122" type="moto_motorcycle" depart="1281.00" departLane="best" departSpeed="max">
        <route edges="-3655 3675 4204 -3960 -2889 -2731 2483 3248 3404 -2367 2373" />
    </vehicle>
    <vehicle id="car1831" type="car" depart="1281.70" departLane="best" departSpeed="max">
        <route edges="-4659 -3953 -3946 -3655 -2776 -2751 -3129 3128 3392 5493" />
    </vehicle>
    <vehicle id="car1832" type="car" depart="1282.40" departLane="best" departSpeed="max">
        <route edges="-3546 -3018 -2745 -2506 -2373 2367 -1504 1502 -1485 -928 934 2882 -2731" />
    </vehicle>
    <vehicle id="car1833" type="car" depart="1283.10" departLane="best" departSpeed="max">
        <route edges="-3946 -3655 -2776 -2619 -1612 -1472 -1105 -927 -701 -422 -17 5 -280 279 -40" />
    </vehicle>
    <vehicle id="car1834" type="car" depart="1283.80" departLane="best" departSpeed="max">
        <route edges="-5239 -5228 -3899 -40 28 984 1230" />
    </vehicle>
    <vehicle id="car1835" type="car" depart="1284.50" departLane="best" departSpeed="max">
        <route edges="-30 40 3899 5228 5239" />
    </vehicle>
    <vehicle id="car1836" type="car" depart="1285.20" departLane="best" departSpeed="max">
        <route edges="-3129 -2779 -2725 -1111 -927 -701 -422 426 807 -793 -436 290" />
    </vehicle>
    <vehicle id="car1837" type="car" depart="1285.90" departLane="best" departSpeed="max">
        <route edges="972 -782 -154 299 2496 3514 -3398 -3366 3392 5493" />
    </vehicle>
    <vehicle id="car1838" type="car" depart="1286.60" departLane="best" departSpeed="max">
        <route edges="-5608 -3982 -3934 -1230 -984 -28 -22 -5 7 411 1468 1504 4644" />
    </vehicle>
    <vehicle id="car1839" type="car" depart="1287.30" departLane="best" departSpeed="max">
        <route edges="3137 3398 -3514 -2496 -299 154 279 1733 2264 -4781 4785 -5345" />
    </vehicle>
    <vehicle id="car1840" type="car" depart="1288.00" departLane="best" departSpeed="max">
        <route edges="-5847 -4203 -3657 3675 4204 -3960 -2889 -2731 2483 3248 3404" />
    </vehicle>
    <vehicle id="car1841" type="car" depart="1288.70" departLane="best" departSpeed="max">
        <route edges="-4785 4781 -2264 -1733 -279 -154 -3 17 412" />
    </vehicle>
    <vehicle id="car1842" type="car" depart="1289.40" departLane="best" departSpeed="max">
        <route edges="-1733 -40 28 984 1230 3934 3982 5345" />
    </vehicle>
    <vehicle id="car1843" type="car" depart="1290.10" departLane="best" departSpeed="max">
        <route edges="-5488 -5016 -4206 -3675 3657 3910" />
    </vehicle>
    <vehicle id="car1844" type="car" depart="1290.80" departLane="best" departSpeed="max">
        <route edges="-5459 -5005 -4646 -3655 -2776 -2619 1942 -934 -802 -752 -749" />
    </vehicle>
    <vehicle id="car1845" type="car" depart="1291.50" departLane="best" departSpeed="max">
        <route edges="-4647 -3953 -3946 -3655 -2776 -2751 -3129 3128 3366 3398" />
    </vehicle>
    <vehicle id="truck123" type="truck_truck" depart="1291.50" departLane="best" departSpeed="max">
        <route edges="3532 -4892 -2510 -2373 -552 -307 305" />
    </vehicle>
    <vehicle id="moto123" type="moto_motorcycle" depart="1291.50" departLane="best" departSpeed="max">
        <route edges="-5016 -4206 -3675 3657 4203 5847" />
    </vehicle>
    <vehicle id="car1846" type="car" depart="1292.20" departLane="best" departSpeed="max">
        <route edges="5345 -4785 4781 -2264 -1733 -279 -154 -3 7 411 -436" />
    </vehicle>
    <vehicle id="car1847" type="car" depart="1292.90" departLane="best" departSpeed="max">
        <route edges="40 -279 -154 -3 17 422 703 735" />
    </vehicle>
    <vehicle id="car1848" type="car" depart="1293.60" departLane="best" departSpeed="max">
        <route edges="-3508 -1725 -1454 -782 -154 299 2496 3514" />
    </vehicle>
    <vehicle id="car1849" type="car" depart="1294.30" departLane="best" departSpeed="max">
        <route edges="3129 -1610 -1607 -1095 -927" />
    </vehicle>
    <vehicle id="car1850" type="car" depart="1295.00" departLane="best" departSpeed="max">
        <route edges="2751 -2619 -1612 -1472 -1105 -927 -701 -422 -17 5 22 28 984 1230 3934 3982 5608" />
    </vehicle>
    <vehicle id="bus74" type="bus_bus" depart="1295.00" departLane="best" departSpeed="max">
        <route edges="-5608 -3982 -3934 -1230 -984 -28 40 -279 -154 299 2496 3514" />
    </vehicle>
    <vehicle id="car1851" type="car" depart="1295.70" departLane="best" departSpeed="max">
        <route edges="-4772 -4523 3919 -2496 -299 154 280 -5" />
    </vehicle>
    <vehicle id="car1852" type="car" depart="1296.40" departLane="best" departSpeed="max">
        <route edges="1095 1607 1612 1942 -934 928 1485 -1502 1504 -2367 -552 -307" />
    </vehicle>
    <vehicle id="car1853" type="car" depart="1297.10" departLane="best" departSpeed="max">
        <route edges="-305 -290 -174 -159 -280 279 3899 5228 5239" />
    </vehicle>
    <vehicle id="car1854" type="car" depart="1297.80" departLane="best" departSpeed="max">
        <route edges="-436 -174 -159 -280 782 1454 1725 3508 3888 3919" />
    </vehicle>
    <vehicle id="car1855" type="car" depart="1298.50" departLane="best" departSpeed="max">
        <route edges="-5852 -3372 3392 5493" />
    </vehicle>
    <vehicle id="car1856" type="car" depart="1299.20" departLane="best" departSpeed="max">
        <route edges="-3546 -3018 -2745 -2506 -2373 -552 -307 -290 436 -411 -7" />
    </vehicle>
    <vehicle id="car1857" type="car" depart="1299.90" departLane="best" departSpeed="max">
        <route edges="-3969 -3927 3919 3514 -3398 -3366 -3128 3129 2751 2776 3657 4203 -4647" />
    </vehicle>
    <vehicle id="car1858" type="car" depart="1300.60" departLane="best" departSpeed="max">
        <route edges="144 174 436 1468 1502 -1485 -928 934 -1942 2619 2776 3655 4646 5005 5459 -4651" />
    </vehicle>
    <vehicle id="car1859" type="car" depart="1301.30" departLane="best" departSpeed="max">
        <route edges="-5345 -3982 -3934 -1230 -984 -28 -22 159 174 290 307 552" />
    </vehicle>
    <vehicle id="car1860" type="car" depart="1302.00" departLane="best" departSpeed="max">
        <route edges="-4651 4647 -4203 -3657 3675 4204 -3960 -2889 -2731 2483 3248 3404 -2367 2373 2506 2745 3018 3540" />
    </vehicle>
    <vehicle id="truck124" type="truck_truck" depart="1302.00" departLane="best" departSpeed="max">
        <route edges="-2496 -412 422 703 735 805 1485 2993" />
    </vehicle>
    <vehicle id="moto124" type="moto_motorcycle" depart="1302.00" departLane="best" departSpeed="max">
        <route edges="5352 5611 -3538 -3008 -2745 -2506 -2373 -552 -307 -290 436 -411 -7 3 299" />
    </vehicle>
    <vehicle id="car1861" type="car" depart="1302.70" departLane="best" departSpeed="max">
        <route edges="-3366 -3128 3129 -1610 1612 1942 -934 928 1485 -1502 -1468" />
    </vehicle>
    <vehicle id="car1862" type="car" depart="1303.40" departLane="best" departSpeed="max">
        <route edges="2725 -2777 -1105 -927 -701 -422 412 2496 -3919 3927 3969" />
    </vehicle>
    <vehicle id="car1863" type="car" depart="1304.10" departLane="best" departSpeed="max">
        <route edges="552 2367 -1504 -1468 -411 -7 17 422" />
    </vehicle>
    <vehicle id="car1864" type="car" depart="1304.80" departLane="best" departSpeed="max">
        <route edges="-2373 -552 -307 -290 436 793 -807 -426 412 2496 3514 -3398" />
    </vehicle>
    <vehicle id="car1865" type="car" depart="1305.50" departLane="best" departSpeed="max">
        <route edges="-2745 -2506 -2373 2367 -1504 1502 -1485 -928 934 -1942" />
    </vehicle>
    <vehicle id="car1866" type="car" depart="1306.20" departLane="best" departSpeed="max">
        <route edges="4204 -3960 -2889 -2882 -1942 -1612 -1607 -1095 1111 3137" />
    </vehicle>
    <vehicle id="car1867" type="car" depart="1306.90" departLane="best" departSpeed="max">
        <route edges="3 299 -412 422 703 735 805 1951 -2483" />
    </vehicle>
    <vehicle id="car1868" type="car" depart="1307.60" departLane="best" departSpeed="max">
        <route edges="-3919 -3888 -3883 -1449 -152 -3 7 411 1468 1504 -3404 -3248" />
    </vehicle>
    <vehicle id="car1869" type="car" depart="1308.30" departLane="best" departSpeed="max">
        <route edges="1472 -1607 -1095 -927 -701 -422 -17 5 22 28 984 1230 3934 3982 5608" />
    </vehicle>
    <vehicle id="car1870" type="car" depart="1309.00" departLane="best" departSpeed="max">
        <route edges="-3982 -3934 -1230 -984 -28 -22 -5 17 422 701 749 752 802 968 2731 2889 3960 -4204" />
    </vehicle>
    <vehicle id="car1871" type="car" depart="1309.70" departLane="best" departSpeed="max">
        <route edges="-3967 -3927 3919 -2496 -299 154 279 3899" />
    </vehicle>
    <vehicle id="car1872" type="car" depart="1310.40" departLane="best" departSpeed="max">
        <route edges="-299 -3 17 422 701 927 1095 1607 1610 2751 2776 3675 4206 5016 5488" />
    </vehicle>
    <vehicle id="car1873" type="car" depart="1311.10" departLane="best" departSpeed="max">
        <route edges="-1485 -805 -735 -703 -422 412 2496 -3919 3927 3971" />
    </vehicle>
    <vehicle id="car1874" type="car" depart="1311.80" departLane="best" departSpeed="max">
        <route edges="3971 4769 -4523 3919 -2496 -412 422 701 749 -718" />
    </vehicle>
    <vehicle id="car1875" type="car" depart="1312.50" departLane="best" departSpeed="max">
        <route edges="-5488 -5016 -4206 4204 -3960 -2889 -2731 -968 -802 796" />
    </vehicle>
    <vehicle id="bus75" type="bus_bus" depart="1312.50" departLane="best" departSpeed="max">
        <route edges="-3540 -3018 -2745 -2506 -2373 2367 -3404 -3248 -2483 2731 2889 3960 -4204 -3675 3657 4203 5847" />
    </vehicle>
    <vehicle id="truck125" type="truck_truck" depart="1312.50" departLane="best" departSpeed="max">
        <route edges="1942 -934 928 1951 3248 -3402 -1485" />
    </vehicle>
    <vehicle id="moto125" type="moto_motorcycle" depart="1312.50" departLane="best" departSpeed="max">
        <route edges="1230 -2500 -2264 -1733 3899 -3890 -3512 -1725" />
    </vehicle>
    <vehicle id="car1876" type="car" depart="1313.20" departLane="best" departSpeed="max">
        <route edges="-5723 -5001 -4646 -3655 -2776 -2751 -3129 3128 3366 3398 -3514 -3919 4523 -4769" />
    </vehicle>
    <vehicle id="car1877" type="car" depart="1313.90" departLane="best" departSpeed="max">
        <route edges="-5345 -3982 -3934 -1230 -984 -28 40 -279 782" />
    </vehicle>
    <vehicle id="car1878" type="car" depart="1314.60" departLane="best" departSpeed="max">
        <route edges="1951 3248 3404 -1504 -1468 -411 -7 3 154 279 3899 -3890 -3512" />
    </vehicle>
    <vehicle id="car1879" type="car" depart="1315.30" departLane="best" departSpeed="max">
        <route edges="-752 -749 -701 -422 -17 3 152 1449 3883 3888 3919" />
    </vehicle>
    <vehicle id="car1880" type="car" depart="1316.00" departLane="best" departSpeed="max">
        <route edges="1105 1472 1612 1942 -934 928 1485 3402" />
    </vehicle>
    <vehicle id="car1881" type="car" depart="1316.70" departLane="best" departSpeed="max">
        <route edges="-5611 -5352 -4892 -2510 -2373 2367 -3404 -3248 -2483 2731 2889 3960 -4204 -3675 3655 3946" />
    </vehicle>
    <vehicle id="car1882" type="car" depart="1317.40" departLane="best" departSpeed="max">
        <route edges="-3982 -3934 -1230 -984 -28 -22 -5 17 422 703 735 805 -928 -802" />
    </vehicle>
    <vehicle id="car1883" type="car" depart="1318.10" departLane="best" departSpeed="max">
        <route edges="-5723 -5001 -4646 -3655 -2776 -2619 -1612 -1472 -1105 -927 -701 -422 -17 5 22 40 3899 5228 5239" />
    </vehicle>
    <vehicle id="car1884" type="car" depart="1318.80" departLane="best" departSpeed="max">
        <route edges="-5239 -5228 -3899 -279 782 -972" />
    </vehicle>
    <vehicle id="car1885" type="car" depart="1319.50" departLane="best" departSpeed="max">
        <route edges="-3910 -3657 3675 4204 -3960 -2889 -2731 2483 3248 3404 -2367 2373 2506 2745 3008 3538 -5611 -5352" />
    </vehicle>
    <vehicle id="car1886" type="car" depart="1320.20" departLane="best" departSpeed="max">
        <route edges="-1095 -927 -701 -422 426 807 -793 -436 290 307 552 2373 2510 4892 5352" />
    </vehicle>
    <vehicle id="car1887" type="car" depart="1320.90" departLane="best" departSpeed="max">
        <route edges="3934 3986 4533 4781 -2264 -1733 -279 -154 -3 17 422 703 735 -796" />
    </vehicle>
    <vehicle id="car1888" type="car" depart="1321.60" departLane="best" departSpeed="max">
        <route edges="-5488 -5016 -4206 -3675 -2776 -2619 -1612 -1472 -1105 -927 -701 -422 -17 5 22 30 -1222" />
    </vehicle>
    <vehicle id="car1889" type="car" depart="1322.30" departLane="best" departSpeed="max">
        <route edges="5005 5479 -5721 -5001 -4646 -3655 -2776 -2751 -3129 3128 3372 5852" />
    </vehicle>
    <vehicle id="car1890" type="car" depart="1323.00" departLane="best" departSpeed="max">
        <route edges="-5488 -5016 -4206 -3675 -2776 -2619 -1612 -1472 -1105 -927 -701 -422 -17 5 22 30 -1222" />
    </vehicle>
    <vehicle id="truck126" type="truck_truck" depart="1323.00" departLane="best" departSpeed="max">
        <route edges="-3402 -1502 -1468 -436 -174 -144" />
    </vehicle>
    <vehicle id="moto126" type="moto_motorcycle" depart="1323.00" departLane="best" departSpeed="max">
        <route edges="-3372 -3128 3129 2751 2776 3675 4206 5016 5484" />
    </vehicle>
    <vehicle id="car1891" type="car" depart="1323.70" departLane="best" departSpeed="max">
        <route edges="-5239 -5228 -3899 -40 -22 -5 17 422 701 927 1095 1607 1610 2751 2776 3657 4203 -4647 4651 -5459 -5005" />
    </vehicle>
    <vehicle id="car1892" type="car" depart="1324.40" departLane="best" departSpeed="max">
        <route edges="-3546 -3018 -2745 -2506 -2373 -552 -307 -290 436 793 -807 -426 412 2496 3514 -3398 -3137 -1111" />
    </vehicle>
    <vehicle id="car1893" type="car" depart="1325.10" departLane="best" departSpeed="max">
        <route edges="-4659 -3953 -3946 -3655 -2776 -2619 -1612 -1472 -1105 -927 -701 -422 -17 5 159" />
    </vehicle>
    <vehicle id="car1894" type="car" depart="1325.80" departLane="best" departSpeed="max">
        <route edges="-5847 -4203 -3657 -2776 -2619 -1612 -1607 -1095 1105 1472" />
    </vehicle>
    <vehicle id="car1895" type="car" depart="1326.50" departLane="best" departSpeed="max">
        <route edges="-305 -290 436 1468 1502 -1485 -928 934 -1942 2619 2776 3655 3946 3953 4659" />
    </vehicle>
    <vehicle id="car1896" type="car" depart="1327.20" departLane="best" departSpeed="max">
        <route edges="-4772 -4523 3919 -2496 -412 -17 5 22 28 984 1222" />
    </vehicle>
    <vehicle id="car1897" type="car" depart="1327.90" departLane="best" departSpeed="max">
        <route edges="-3655 -2776 -2619 -1612 -1472 -1105 -927 -701 -422 -17 5 22 28 984 1230 3934 3986 4533 4781" />
    </vehicle>
    <vehicle id="car1898" type="car" depart="1328.60" departLane="best" departSpeed="max">
        <route edges="17 426 807 -793 -436 290 307 552 2373 2506 2745 3008 3532 -4892" />
    </vehicle>
    <vehicle id="car1899" type="car" depart="1329.30" departLane="best" departSpeed="max">
        <route edges="2777 -2725 -1111 -927 -701 -422 -17 5 22 40 3899 5228 5239" />
    </vehicle>
    <vehicle id="car1900" type="car" depart="1330.00" departLane="best" departSpeed="max">
        <route edges="-5016 -4206 -3675 -2776 -2751 -3129 3128 3392 5493" />
    </vehicle>
    <vehicle id="bus76" type="bus_bus" depart="1330.00" departLane="best" departSpeed="max">
        <route edges="1222 -30 -22 -5 17 422 701 927 1095 1607 1610 2751 2776 3655 4646 5005 5479" />
    </vehicle>
    <vehicle id="car1901" type="car" depart="1330.70" departLane="best" departSpeed="max">
        <route edges="-3248 -2483 2731 2889 3960 -4204 -3675 3655 4646 5005 5479 -5721 -5001" />
    </vehicle>
    <vehicle id="car1902" type="car" depart="1331.40" departLane="best" departSpeed="max">
        <route edges="1111 3137 3398 -3514 -2496 -299 152 1449 3883" />
    </vehicle>
    <vehicle id="car1903" type="car" depart="1332.10" departLane="best" departSpeed="max">
        <route edges="-3946 -3655 -2776 -2751 -3129 3128 3366 3398 -3514 -3919 -3888 -3508 3512 3890" />
    </vehicle>
    <vehicle id="car1904" type="car" depart="1332.80" departLane="best" departSpeed="max">
        <route edges="-3372 3366 3398 -3514 -3919 -3888 -3508 -1725 -1454" />
    </vehicle>
    <vehicle id="car1905" type="car" depart="1333.50" departLane="best" departSpeed="max">
        <route edges="-1610 1612 1942 -934 928 1485 -1502 -1468 -436 290 305" />
    </vehicle>
    <vehicle id="truck127" type="truck_truck" depart="1333.50" departLane="best" departSpeed="max">
        <route edges="1942 -934 928 1485 -1502 -1468 -411 -7 3 152 1449 1488" />
    </vehicle>
    <vehicle id="moto127" type="moto_motorcycle" depart="1333.50" departLane="best" departSpeed="max">
        <route edges="-5484 -5016 -4206 -3675 -2776 -2619 1942 2882" />
    </vehicle>
    <vehicle id="car1906" type="car" depart="1334.20" departLane="best" departSpeed="max">
        <route edges="-3372 3366 3398 -3514 -2496 -412 426 807 -793 -436 290 307 552 2373 2510 4892 -3532 -3008 -2745" />
    </vehicle>
    <vehicle id="car1907" type="car" depart="1334.90" departLane="best" departSpeed="max">
        <route edges="-3934 -1230 -984 -28 -22 -5 7 411 1468 1504 4644" />
    </vehicle>
    <vehicle id="car1908" type="car" depart="1335.60" departLane="best" departSpeed="max">
        <route edges="2619 -2751 -1610 -1607 -1095 -927 -701 -422 -17 5 22 40 1733 2264 -4781 4785 -5345 -3982" />
    </vehicle>
    <vehicle id="car1909" type="car" depart="1336.30" departLane="best" departSpeed="max">
        <route edges="-30 -22 -5 17 422 701 749 752 802 934 2882" />
    </vehicle>
    <vehicle id="car1910" type="car" depart="1337.00" departLane="best" departSpeed="max">
        <route edges="-4533 -3986 -3934 -1230 -984 -28 -22 159 174 290 307 552 2373 2506 2745 3008 3538 -5611" />
    </vehicle>
    <vehicle id="car1911" type="car" depart="1337.70" departLane="best" departSpeed="max">
        <route edges="3402 3404 -1504 -1468 -411 -7 5 22 28 984" />
    </vehicle>
    <vehicle id="car1912" type="car" depart="1338.40" departLane="best" departSpeed="max">
        <route edges="-5484 -5016 -4206 -3675 -2776 -2751 -3129 3128 3366 3398 -3514 -3919 3927 3969 5224" />
    </vehicle>
    <vehicle id="car1913" type="car" depart="1339.10" departLane="best" departSpeed="max">
        <route edges="-422 426 -719 735 805 1951 -2483 2731 2889 3960 -4204 4206 5016 5488" />
    </vehicle>
    <vehicle id="car1914" type="car" depart="1339.80" departLane="best" departSpeed="max">
        <route edges="701 749 -718 719 -426 412 2496 -3919 -3888 -3508 -1725" />
    </vehicle>
    <vehicle id="car1915" type="car" depart="1340.50" departLane="best" departSpeed="max">
        <route edges="-5488 -5016 -4206 -3675" />
    </vehicle>
    <vehicle id="car1916" type="car" depart="1341.20" departLane="best" departSpeed="max">
        <route edges="3919 3514 -3398 -3366 -3128 3129 2751 2776 3655 4646 5005 5459" />
    </vehicle>
    <vehicle id="car1917" type="car" depart="1341.90" departLane="best" departSpeed="max">
        <route edges="3888 3919 -2496 -412 -17 5 -280" />
    </vehicle>
    <vehicle id="car1918" type="car" depart="1342.60" departLane="best" departSpeed="max">
        <route edges="3008 3532 -4892 -2510 -2373 -552 -307 -290 -174 -159 -280 279 1733 2264" />
    </vehicle>
    <vehicle id="car1919" type="car" depart="1343.30" departLane="best" departSpeed="max">
        <route edges="2751 -2619 1942 -934 928 1485 -1502" />
    </vehicle>
    <vehicle id="car1920" type="car" depart="1344.00" departLane="best" departSpeed="max">
        <route edges="-5484 -5016 -4206 4204 -3960 -2889 -2731 2483 3248 3404 -2367 2373 2510 4892" />
    </vehicle>
    <vehicle id="truck128" type="truck_truck" depart="1344.00" departLane="best" departSpeed="max">
        <route edges="-144 411 1468 1504 -3404 -3248 -2483 2731 2889 3960 -4204" />
    </vehicle>
    <vehicle id="moto128" type="moto_motorcycle" depart="1344.00" departLane="best" departSpeed="max">
        <route edges="3892 4775 -5228 -3890 -3512 3508 3888 3927 3967" />
    </vehicle>
    <vehicle id="car1921" type="car" depart="1344.70" departLane="best" departSpeed="max">
        <route edges="-5611 -5352 -4892 -2510 -2373 -552 -307 -290 436 -411 -7 17 426 807" />
    </vehicle>
    <vehicle id="car1922" type="car" depart="1345.40" departLane="best" departSpeed="max">
        <route edges="-5488 -5016 -4206 -3675 -2776 -2619 -1612 -1472 -1105 -927 -701 -422 -17 5 22 28 984 1230 3934 3986" />
    </vehicle>
    <vehicle id="car1923" type="car" depart="1346.10" departLane="best" departSpeed="max">
        <route edges="-3986 -3934 -1230 -984 -28 -22 -5 17 426 -719 -703" />
    </vehicle>
    <vehicle id="car1924" type="car" depart="1346.80" departLane="best" departSpeed="max">
        <route edges="5479 -5721 -5001 -4646 -3655 -2776 -2619 -1612 -1472 -1105 -927 -701 -422 -17 5 22 30" />
    </vehicle>
    <vehicle id="car1925" type="car" depart="1347.50" departLane="best" departSpeed="max">
        <route edges="-3890 -3512 -1725 -1454 -782 280 22 28 984 1230 3934" />
    </vehicle>
    <vehicle id="bus77" type="bus_bus" depart="1347.50" departLane="best" departSpeed="max">
        <route edges="-796 802 934 -1942 -1612 -1472" />
    </vehicle>
    <vehicle id="car1926" type="car" depart="1348.20" departLane="best" departSpeed="max">
        <route edges="-3404 -3402 -1502 -1468 -411 -7 5 22 28 984 1230 3934 3982 5608" />
    </vehicle>
    <vehicle id="car1927" type="car" depart="1348.90" departLane="best" departSpeed="max">
        <route edges="3982 5345 -4785 4781 -2264 -1733 -279 -154 -3 17 422 701 927 1095 1607 1610 2751 2776 3657 3910 -3946" />
    </vehicle>
    <vehicle id="car1928" type="car" depart="1349.60" departLane="best" departSpeed="max">
        <route edges="-2779 -2725 -1111 -927 -701 -422 -17 3 152 1449 3883 3888 3919" />
    </vehicle>
    <vehicle id="car1929" type="car" depart="1350.30" departLane="best" departSpeed="max">
        <route edges="-4203 -3657 -2776 -2619 -1612 -1472 -1105 -927 -701 -422 412 2496 3514 -3398" />
    </vehicle>
    <vehicle id="car1930" type="car" depart="1351.00" departLane="best" departSpeed="max">
        <route edges="-3960 -2889 -2731 2483 -1951 -805 -735 -703 -422 -17 5 22 30 -1222 -984 -28" />
    </vehicle>
    <vehicle id="car1931" type="car" depart="1351.70" departLane="best" departSpeed="max">
        <route edges="3366 3398 -3514 -2496 -412 -17 5 22 30 -1222" />
    </vehicle>
    <vehicle id="car1932" type="car" depart="1352.40" departLane="best" departSpeed="max">
        <route edges="-159 -280 782 1454 1725 3508 3888 3927 3969 5224" />
    </vehicle>
    <vehicle id="car1933" type="car" depart="1353.10" departLane="best" departSpeed="max">
        <route edges="-5488 -5016 -4206 4204 -3960 -2889 -2731 2483 3248 3404 -2367 2373 2506 2745 3018 3546" />
    </vehicle>
    <vehicle id="car1934" type="car" depart="1353.80" departLane="best" departSpeed="max">
        <route edges="-4659 4647 -4203 -3657 3675 4204 -3960 -2889 -2731 2483 3248 3404 -2367 2373 2510 4892 -3532 -3008 -2745 -2506" />
    </vehicle>
    <vehicle id="car1935" type="car" depart="1354.50" departLane="best" departSpeed="max">
        <route edges="-305 307 552 2373 2510 4892 -3532 -3008 -2745 -2506" />
    </vehicle>
    <vehicle id="truck129" type="truck_truck" depart="1354.50" departLane="best" departSpeed="max">
        <route edges="-3398 -3137 -1111 -927 -701 -422 -17 5 -280 782 1454 1725 3508" />
    </vehicle>
    <vehicle id="moto129" type="moto_motorcycle" depart="1354.50" departLane="best" departSpeed="max">
        <route edges="-307 -290 436 1468 1502 -1485 -928 934 -1942 2619" />
    </vehicle>
    <vehicle id="car1936" type="car" depart="1355.20" departLane="best" departSpeed="max">
        <route edges="-928 934 -1942 2619 2776 3657 4203 5847" />
    </vehicle>
    <vehicle id="car1937" type="car" depart="1355.90" departLane="best" departSpeed="max">
        <route edges="972 1454 1725 3512 3892" />
    </vehicle>
    <vehicle id="car1938" type="car" depart="1356.60" departLane="best" departSpeed="max">
        <route edges="-1733 -279 -154 -3 7 411 1468 1504 -3404 -3248 -2483 2731 2889 3960" />
    </vehicle>
    <vehicle id="car1939" type="car" depart="1357.30" departLane="best" departSpeed="max">
        <route edges="22 40 3899 -3890 -3512 3508 3888 3927 3969 5224" />
    </vehicle>
    <vehicle id="car1940" type="car" depart="1358.00" departLane="best" departSpeed="max">
        <route edges="-2889 -2731 2483 3248 3404 -1504 -1468 -411 -7 3 154 279 1733 2264 -4781 4785 -5345 -3982" />
    </vehicle>
    <vehicle id="car1941" type="car" depart="1358.70" departLane="best" departSpeed="max">
        <route edges="807 -793 -411 -7 3 152 1449 3883 3888 3927 3969 5224" />
    </vehicle>
    <vehicle id="car1942" type="car" depart="1359.40" departLane="best" departSpeed="max">
        <route edges="2889 3960 -4204 -3675 -2776 -2619 -1612 -1472 -1105 -927 -701 -422 -17 5 22 40 3899 5228 5239" />
    </vehicle>
    <vehicle id="car1943" type="car" depart="1360.10" departLane="best" departSpeed="max">
        <route edges="-5239 -5228 -3899 -40 -22 -5 17 422 701 749 752 802 968 2731 2889 3960 -4204 -3675" />
    </vehicle>
    <vehicle id="car1944" type="car" depart="1360.80" departLane="best" departSpeed="max">
        <route edges="1733 -2261 -30 -22 -5 17 422 703 735 805 -928" />
    </vehicle>
    <vehicle id="car1945" type="car" depart="1361.50" departLane="best" departSpeed="max">
        <route edges="-2993 3402 3404 -2367 2373 2510 4892 5352 5615" />
    </vehicle>
    <vehicle id="car1946" type="car" depart="1362.20" departLane="best" departSpeed="max">
        <route edges="-5493 -3392 -3128 -2779 -2725 -1111 -927 -701 -422 -17 5 22" />
    </vehicle>
    <vehicle id="car1947" type="car" depart="1362.90" departLane="best" departSpeed="max">
        <route edges="-3971 -3927 3919 3514 -3398 -3366 -3128 3129 2751 2776 3675 4206" />
    </vehicle>
    <vehicle id="car1948" type="car" depart="1363.60" departLane="best" departSpeed="max">
        <route edges="-3392 -3128 3129 2751 2776 3657 3910 -3946 -3655" />
    </vehicle>
    <vehicle id="car1949" type="car" depart="1364.30" departLane="best" departSpeed="max">
        <route edges="-4644 -3404 -3248 -2483 2731 2889 3960 -4204 -3675 3657 4203 -4647 4651" />
    </vehicle>
    <vehicle id="car1950" type="car" depart="1365.00" departLane="best" departSpeed="max">
        <route edges="-3960 -2889 -2882 -1942 2619 2776 3675 4206 5016 5484" />
    </vehicle>
    <vehicle id="bus78" type="bus_bus" depart="1365.00" departLane="best" departSpeed="max">
        <route edges="-2776 -2619 -1612 -1472 -1105 -927 -701 -422 -17 5 22 28 984 1230 3934 3982 5608" />
    </vehicle>
    <vehicle id="truck130" type="truck_truck" depart="1365.00" departLane="best" departSpeed="max">
        <route edges="-5228 -3899 -40 -22 -5 17 422 701 927 1095 1607 1612" />
    </vehicle>
    <vehicle id="moto130" type="moto_motorcycle" depart="1365.00" departLane="best" departSpeed="max">
        <route edges="3960 -4204 -3675 -2776 -2619 1942 -934 928 -805" />
    </vehicle>
    <vehicle id="car1951" type="car" depart="1365.70" departLane="best" departSpeed="max">
        <route edges="4892 -3532 -3008 -2745 -2506 -2373 2367 -1504 1502 -1485 -928 934 -1942 -1612 1610 -3129 3128 3366" />
    </vehicle>
    <vehicle id="car1952" type="car" depart="1366.40" departLane="best" departSpeed="max">
        <route edges="-22 -5 7 411 1468 1504 -3404 -3248" />
    </vehicle>
    <vehicle id="car1953" type="car" depart="1367.10" departLane="best" departSpeed="max">
        <route edges="-3971 -3927 3919 -2496 -299 154 279 1733 2264 -4781 -4533" />
    </vehicle>
    <vehicle id="car1954" type="car" depart="1367.80" departLane="best" departSpeed="max">
        <route edges="-4659 -3953 -3946 -3655 -2776 -2619 -1612 -1607 -1095" />
    </vehicle>
    <vehicle id="car1955" type="car" depart="1368.50" departLane="best" departSpeed="max">
        <route edges="1111 2725 -2777 -1105 -927 -701 -422 -17 5 22 28 984 1222" />
    </vehicle>
    <vehicle id="car1956" type="car" depart="1369.20" departLane="best" departSpeed="max">
        <route edges="-3366 -3128 -2779 -2725 -1111 -927 -701 -422 -17 3 152 1449 1488 -1454" />
    </vehicle>
    <vehicle id="car1957" type="car" depart="1369.90" departLane="best" departSpeed="max">
        <route edges="-3655 -2776 -2619 1942 -934 928 1485 -1502 1504 4644" />
    </vehicle>
    <vehicle id="car1958" type="car" depart="1370.60" departLane="best" departSpeed="max">
        <route edges="1485 -1502 -1468 -436 290 305" />
    </vehicle>
    <vehicle id="car1959" type="car" depart="1371.30" departLane="best" departSpeed="max">
        <route edges="-4772 -4523 3919 -2496 -412 426 807 -793 -436 290 307 552 2373 2506 2745 3018" />
    </vehicle>
    <vehicle id="car1960" type="car" depart="1372.00" departLane="best" departSpeed="max">
        <route edges="1222 -30 -22 -5 17 422 701 927 1111 2725 -2777" />
    </vehicle>
    <vehicle id="car1961" type="car" depart="1372.70" departLane="best" departSpeed="max">
        <route edges="-5611 -5352 -4892 -2510 -2373 2367 -3404 -3248 -1951" />
    </vehicle>
    <vehicle id="car1962" type="car" depart="1373.40" departLane="best" departSpeed="max">
        <route edges="3899 -3890 -3512 3508 -3883 -1449 -152 -3 7 411 1468 1504 -2367 -552 -307 -290" />
    </vehicle>
    <vehicle id="car1963" type="car" depart="1374.10" departLane="best" departSpeed="max">
        <route edges="412 -299 154 279 3899 5228 -4775 -3892" />
    </vehicle>
    <vehicle id="car1964" type="car" depart="1374.80" departLane="best" departSpeed="max">
        <route edges="-5493 -3392 -3128 -2779 -2725" />
    </vehicle>
    <vehicle id="car1965" type="car" depart="1375.50" departLane="best" departSpeed="max">
        <route edges="-5852 -3372 -3128 3129 2751 2776 3675 4206 5016 5488" />
    </vehicle>
    <vehicle id="truck131" type="truck_truck" depart="1375.50" departLane="best" departSpeed="max">
        <route edges="-4206 -3675 -2776 -2619 -1612 -1472 -1105 -927 -701 -422 -17 5 -280 782 -972 -152" />
    </vehicle>
    <vehicle id="moto131" type="moto_motorcycle" depart="1375.50" departLane="best" departSpeed="max">
        <route edges="701 749 -718 719 -426 412 2496 -3919 -3888 -3883" />
    </vehicle>
    <vehicle id="car1966" type="car" depart="1376.20" departLane="best" departSpeed="max">
        <route edges="1485 -1502 1504 -2367 2373 2506 2745 3018" />
    </vehicle>
    <vehicle id="car1967" type="car" depart="1376.90" departLane="best" departSpeed="max">
        <route edges="-4659 4647 -4203 -3657 3675 4204 -3960 -2889 -2731 2483 3248 3404 -2367 2373 2506 2745 3018 3546" />
    </vehicle>
    <vehicle id="car1968" type="car" depart="1377.60" departLane="best" departSpeed="max">
        <route edges="-2261 -30 -22 -5 17 422 701 927 1095 1607 1610 2751 2776 3657 4203 5847" />
    </vehicle>
    <vehicle id="car1969" type="car" depart="1378.30" departLane="best" departSpeed="max">
        <route edges="-3532 -3008 -2745 -2506 -2373 2367 -1504 -1468 -411 -7 3 154 280" />
    </vehicle>
    <vehicle id="car1970" type="car" depart="1379.00" departLane="best" departSpeed="max">
        <route edges="3402 3404 -1504 -1468 -436 -174" />
    </vehicle>
    <vehicle id="car1971" type="car" depart="1379.70" departLane="best" departSpeed="max">
        <route edges="-5224 -3969 -3927 3919 -2496 -412 -17 5 22 30 -1222 -984" />
    </vehicle>
    <vehicle id="car1972" type="car" depart="1380.40" departLane="best" departSpeed="max">
        <route edges="2367 -3404 -3248 -2483 2731 2889 3960 -4204 4206 5016 5484" />
    </vehicle>
    <vehicle id="car1973" type="car" depart="1381.10" departLane="best" departSpeed="max">
        <route edges="-3927 -3888 -3508 -1725 -1454 -782 -154" />
    </vehicle>
    <vehicle id="car1974" type="car" depart="1381.80" departLane="best" departSpeed="max">
        <route edges="-22 -5 17 422 701 927 1095 1607 1610 2751 2776 3657 4203 -4647 4651 -5459" />
    </vehicle>
    <vehicle id="car1975" type="car" depart="1382.50" departLane="best" departSpeed="max">
        <route edges="5611 -3538 -3008 -2745 -2506 -2373 2367 -3404 -3248 -1951 -805 -735 719" />
    </vehicle>
    <vehicle id="bus79" type="bus_bus" depart="1382.50" departLane="best" departSpeed="max">
        <route edges="22 40 -279 280 159 174 290 307 552 2373 2510 4892 5352 5615" />
    </vehicle>
    <vehicle id="car1976" type="car" depart="1383.20" departLane="best" departSpeed="max">
        <route edges="-2725 -1111 1095 1607 1610 2751 2776 3655 4646" />
    </vehicle>
    <vehicle id="car1977" type="car" depart="1383.90" departLane="best" departSpeed="max">
        <route edges="-5615 -5352 -4892 -2510 -2373 2367 -3404 -3248 -2483 2731 2889 3960 -4204 -3675 3655 3946 -3910 -3657" />
    </vehicle>
    <vehicle id="car1978" type="car" depart="1384.60" departLane="best" departSpeed="max">
        <route edges="-968 -802 -752 -749 927 1111 3137 3398 -3514" />
    </vehicle>
    <vehicle id="car1979" type="car" depart="1385.30" departLane="best" departSpeed="max">
        <route edges="28 984 1222 -30 -22 -5 17 422 701 927 1095 1607" />
    </vehicle>
    <vehicle id="car1980" type="car" depart="1386.00" departLane="best" departSpeed="max">
        <route edges="-2751 -1610 -1607 -1095 -927 -701 -422 -17 5 22 28 984 1230 3934" />
    </vehicle>
    <vehicle id="truck132" type="truck_truck" depart="1386.00" departLane="best" departSpeed="max">
        <route edges="-4204 -3675 -2776 -2751 -3129 3128 3366 3398 -3514 -3919 3927" />
    </vehicle>
    <vehicle id="moto132" type="moto_motorcycle" depart="1386.00" departLane="best" departSpeed="max">
        <route edges="-4781 -4533 -3986 -3934 -1230 -984 -28 -22 -5 17 422 701 927 1095 1607 1610 2751 2776 3655 3946 -3910 -3657" />
    </vehicle>
    <vehicle id="car1981" type="car" depart="1386.70" departLane="best" departSpeed="max">
        <route edges="-4646 -3655 3675 4204 -3960 -2889 -2731 2483 3248 3404 -2367 2373 2506" />
    </vehicle>
    <vehicle id="car1982" type="car" depart="1387.40" departLane="best" departSpeed="max">
        <route edges="1504 -2367 -552 -307 -290 -174 -159 22 28 984 1230 3934 3982 5608" />
    </vehicle>
    <vehicle id="car1983" type="car" depart="1388.10" departLane="best" departSpeed="max">
        <route edges="-305 -290 436 793 -807 -426 422 701 927 1111 3137 3398 -3514" />
    </vehicle>
    <vehicle id="car1984" type="car" depart="1388.80" departLane="best" departSpeed="max">
        <route edges="-4892 -2510 -2373 2367 -3404 -3248 -2483 -968 -802 -752" />
    </vehicle>
    <vehicle id="car1985" type="car" depart="1389.50" departLane="best" departSpeed="max">
        <route edges="-5345 -3982 -3934 -1230 -984 -28 -22 159 174 436 793 -807" />
    </vehicle>
    <vehicle id="car1986" type="car" depart="1390.20" departLane="best" departSpeed="max">
        <route edges="-40 -22 -5 17 422 701 749 752 802 934" />
    </vehicle>
    <vehicle id="car1987" type="car" depart="1390.90" departLane="best" departSpeed="max">
        <route edges="-4204 -3675 -2776 -2619 -1612 -1472 -1105 1095" />
    </vehicle>
    <vehicle id="car1988" type="car" depart="1391.60" departLane="best" departSpeed="max">
        <route edges="299 -412 -17 5 159 174" />
    </vehicle>
    <vehicle id="car1989" type="car" depart="1392.30" departLane="best" departSpeed="max">
        <route edges="2619 2776 3655" />
    </vehicle>
    <vehicle id="car1990" type="car" depart="1393.00" departLane="best" departSpeed="max">
        <route edges="-5847 -4203 -3657 -2776 -2751 -3129 3128 3366 3398 -3514 -3919 4523 -4769 -3971 -3927" />
    </vehicle>
    <vehicle id="car1991" type="car" depart="1393.70" departLane="best" departSpeed="max">
        <route edges="3 299 -412 422 701 927 1095 1607 1610 2751 2776 3657 4203 5847" />
    </vehicle>
    <vehicle id="car1992" type="car" depart="1394.40" departLane="best" departSpeed="max">
        <route edges="-3892 -3512 3508 3888 3919 -2496 -412 422 703 735" />
    </vehicle>
    <vehicle id="car1993" type="car" depart="1395.10" departLane="best" departSpeed="max">
        <route edges="-5352 -4892 -2510 -2373 2367 -3404 -3248 -1951 1485" />
    </vehicle>
    <vehicle id="car1994" type="car" depart="1395.80" departLane="best" departSpeed="max">
        <route edges="2619 -2751 -1610 -1607 -1095 -927 -701 -422 426 807" />
    </vehicle>
    <vehicle id="car1995" type="car" depart="1396.50" departLane="best" departSpeed="max">
        <route edges="-749 -701 -422 -17 3" />
    </vehicle>
    <vehicle id="truck133" type="truck_truck" depart="1396.50" departLane="best" departSpeed="max">
        <route edges="-5721 -5001 -4646 -3655 3675 4204 -3960 -2889 -2731 2483 3248 3404 -2367 2373 2506 2745 3018 3540" />
    </vehicle>
    <vehicle id="moto133" type="moto_motorcycle" depart="1396.50" departLane="best" departSpeed="max">
        <route edges="-3967 -3927 3919 3514 -3398 -3366 -3128 3129 2751 2776 3657 3910 -3946" />
    </vehicle>
    <vehicle id="car1996" type="car" depart="1397.20" departLane="best" departSpeed="max">
        <route edges="968 2483 3248 3404 -2367 2373 2506 2745 3008 3538 -5611 -5352" />
    </vehicle>
    <vehicle id="car1997" type="car" depart="1397.90" departLane="best" departSpeed="max">
        <route edges="-3980 -3934 -1230 -984 -28 -22 -5 17 422 701 927 1095 1607 1610 2751 2776 3657 4203 -4647 -3953" />
    </vehicle>
    <vehicle id="car1998" type="car" depart="1398.60" departLane="best" departSpeed="max">
        <route edges="3960 -4204 -3675 -2776 -2619 1942 -934 928 1485 -1502 -1468" />
    </vehicle>
    <vehicle id="car1999" type="car" depart="1399.30" departLane="best" departSpeed="max">
        <route edges="3657 3910 -3946 -3655 -2776 -2619 -1612 -1472 -1105 -927 -701 -422 412" />
    </vehicle>
    <vehicle id="car2000" type="car" depart="1400.00" departLane="best" departSpeed="max">
        <route edges="-3960 -2889 -2882 -1942 -1612 1610 -3129 3128 3366" />
    </vehicle>
    <vehicle id="bus80" type="bus_bus" depart="1400.00" departLane="best" departSpeed="max">
        <route edges="927 1095 1607 1610 2751 2776 3657" />
    </vehicle>
    <vehicle id="car2001" type="car" depart="1400.70" departLane="best" departSpeed="max">
        <route edges="-3018 -2745 -2506 -2373 -552 -307 -290 -174 -159 -280 782 -972 -152" />
    </vehicle>
    <vehicle id="car2002" type="car" depart="1401.40" departLane="best" departSpeed="max">
        <route edges="-4644 -1504 -1468 -411 -7 5 22 28 984 1222 -30" />
    </vehicle>
    <vehicle id="car2003" type="car" depart="1402.10" departLane="best" departSpeed="max">
        <route edges="-4659 4647 -4203 -3657 3675 4204 -3960 -2889 -2731 2483 3248 3404 -2367 2373 2506 2745 3018 3540" />
    </vehicle>
    <vehicle id="car2004" type="car" depart="1402.80" departLane="best" departSpeed="max">
        <route edges="-3546 -3018 -2745 -2506 -2373 -552 -307 -290 -174 -159 -280 279 3899 5228 5239" />
    </vehicle>
    <vehicle id="car2005" type="car" depart="1403.50" departLane="best" departSpeed="max">
        <route edges="-2510 -2373 -552 -307 -290 436 -411 -7 3 152 1449 1488" />
    </vehicle>
    <vehicle id="car2006" type="car" depart="1404.20" departLane="best" departSpeed="max">
        <route edges="5 159 174 436 1468 1502 -1485 -928 934 -1942 2619 2776 3655 3946 3953 4659" />
    </vehicle>
    <vehicle id="car2007" type="car" depart="1404.90" departLane="best" departSpeed="max">
        <route edges="2510 4892 -3532 -3008 -2745 -2506 -2373 -552 -307 -290 436 793 -807 -426 412 2496 -3919 3927 3969 5224" />
    </vehicle>
    <vehicle id="car2008" type="car" depart="1405.60" departLane="best" departSpeed="max">
        <route edges="-3128 3129 2751 2776 3675 4206 5016 5484" />
    </vehicle>
    <vehicle id="car2009" type="car" depart="1406.30" departLane="best" departSpeed="max">
        <route edges="1733 -2261 -30 -22 159 174 290 307 552 2373 2506 2745 3008 3532" />
    </vehicle>
    <vehicle id="car2010" type="car" depart="1407.00" departLane="best" departSpeed="max">
        <route edges="4775 -5228 -3899 -40 -22 159 174 290 307 552 2373 2506 2745 3018 3546" />
    </vehicle>
    <vehicle id="truck134" type="truck_truck" depart="1407.00" departLane="best" departSpeed="max">
        <route edges="299 -412 426 807 -793 1468 1504 4644" />
    </vehicle>
    <vehicle id="moto134" type="moto_motorcycle" depart="1407.00" departLane="best" departSpeed="max">
        <route edges="1468 1502 -1485 -805 -735 -703 -422 412 2496 -3919 4523 4772" />
    </vehicle>
    <vehicle id="car2011" type="car" depart="1407.70" departLane="best" departSpeed="max">
        <route edges="-3980 -3934 -1230 -984 -28 -22 -5 17 422 701 927 1095 1607 1610 2751 2776 3657 4203 -4647 4651" />
    </vehicle>
    <vehicle id="car2012" type="car" depart="1408.40" departLane="best" departSpeed="max">
        <route edges="-5852 -3372 -3128 3129 -1610 1612 1942 -934 928 1485 -1502 1504 -2367" />
    </vehicle>
    <vehicle id="car2013" type="car" depart="1409.10" departLane="best" departSpeed="max">
        <route edges="-1725 -1454 -782 280 159 174 290 307 552 2373 2510 4892" />
    </vehicle>
    <vehicle id="car2014" type="car" depart="1409.80" departLane="best" departSpeed="max">
        <route edges="-4644 -1504 1502 -1485 -928 934 -1942 2619 2776 3655 4646 5005 5459" />
    </vehicle>
    <vehicle id="car2015" type="car" depart="1410.50" departLane="best" departSpeed="max">
        <route edges="-5224 -3969 -3927 3919 -2496 -412 426 807 -793 -436 290 307 558" />
    </vehicle>
    <vehicle id="car2016" type="car" depart="1411.20" departLane="best" departSpeed="max">
        <route edges="1468 1504 -2367 2373 2506 2745 3018 3546" />
    </vehicle>
    <vehicle id="car2017" type="car" depart="1411.90" departLane="best" departSpeed="max">
        <route edges="-1230 -984 -28 -22 -5 17 422 701 927 1095 1607 1610 2751 2776 3655 4646 5001" />
    </vehicle>
    <vehicle id="car2018" type="car" depart="1412.60" departLane="best" departSpeed="max">
        <route edges="-4772 -4523 3919 3514 -3398 -3366 -3128 3129 2751 2776 3657 4203 -4647 4651 -5459" />
    </vehicle>
    <vehicle id="car2019" type="car" depart="1413.30" departLane="best" departSpeed="max">
        <route edges="-154 -3 7 411 -436 290 307" />
    </vehicle>
    <vehicle id="car2020" type="car" depart="1414.00" departLane="best" departSpeed="max">
        <route edges="-30 -22 -5 3 299" />
    </vehicle>
    <vehicle id="car2021" type="car" depart="1414.70" departLane="best" departSpeed="max">
        <route edges="-3540 -3018 -2745 -2506 -2373 2367 -1504 1502 -1485 -928 934 -1942 -1612" />
    </vehicle>
    <vehicle id="car2022" type="car" depart="1415.40" departLane="best" departSpeed="max">
        <route edges="2731 -2882 -1942 -1612 -1607 -1095 1105 1472" />
    </vehicle>
    <vehicle id="car2023" type="car" depart="1416.10" departLane="best" departSpeed="max">
        <route edges="-558 552 2367 -3404 -3248 -2483 2731 2889 3960 -4204 -3675 3657 4203 -4647 -3953" />
    </vehicle>
    <vehicle id="car2024" type="car" depart="1416.80" departLane="best" departSpeed="max">
        <route edges="-3967 -3927 3919 -2496 -412 422 701 927 1105 1472" />
    </vehicle>
    <vehicle id="car2025" type="car" depart="1417.50" departLane="best" departSpeed="max">
        <route edges="-299 -3 7 411 1468 1504 -3404 -3248 -2483" />
    </vehicle>
    <vehicle id="bus81" type="bus_bus" depart="1417.50" departLane="best" departSpeed="max">
        <route edges="2725 -2777 -1105 -927 -701 -422 -17 3" />
    </vehicle>
    <vehicle id="truck135" type="truck_truck" depart="1417.50" departLane="best" departSpeed="max">
        <route edges="-3980 -3934 -1230 -984 -28 -22 -5 17 422 701 927 1095 1607 1610 2751 2776 3657 4203 -4647 4651" />
    </vehicle>
    <vehicle id="moto135" type="moto_motorcycle" depart="1417.50" departLane="best" departSpeed="max">
        <route edges="4203 -4647 -3953 -3910 -3657 3675 4204 -3960 -2889 -2731 2483 3248 3404 -2367 2373 2510 4892 -3532 -3008" />
    </vehicle>
    <vehicle id="car2026" type="car" depart="1418.20" departLane="best" departSpeed="max">
        <route edges="-5852 -3372 -3128 3129 -1610" />
    </vehicle>
    <vehicle id="car2027" type="car" depart="1418.90" departLane="best" departSpeed="max">
        <route edges="-4785 4781 -2264 -1733 -279 -154 152 1449 3883 3888 3919 -2496" />
    </vehicle>
    <vehicle id="car2028" type="car" depart="1419.60" departLane="best" departSpeed="max">
        <route edges="-558 -307 -290 436 -411 -7 5" />
    </vehicle>
    <vehicle id="car2029" type="car" depart="1420.30" departLane="best" departSpeed="max">
        <route edges="-290 -174 -159 -280 -154 -3" />
    </vehicle>
    <vehicle id="car2030" type="car" depart="1421.00" departLane="best" departSpeed="max">
        <route edges="-5847 -4203 -3657 -2776 -2619 -1612 -1472 -1105 -927 -701 -422 -17 5 22 28" />
    </vehicle>
    <vehicle id="car2031" type="car" depart="1421.70" departLane="best" departSpeed="max">
        <route edges="1468 1502 -1485 -805 -735 -703 -422 412 2496 -3919 -3888 -3883" />
    </vehicle>
    <vehicle id="car2032" type="car" depart="1422.40" departLane="best" departSpeed="max">
        <route edges="-927 749 752 802 934 -1942 2619 2776 3655 3946 3953 4659" />
    </vehicle>
    <vehicle id="car2033" type="car" depart="1423.10" departLane="best" departSpeed="max">
        <route edges="-3883 -1449 -152 154 279 1733 -2261" />
    </vehicle>
    <vehicle id="car2034" type="car" depart="1423.80" departLane="best" departSpeed="max">
        <route edges="307 552 2367 -3404 -3248 -1951 -805 -735 -703" />
    </vehicle>
    <vehicle id="car2035" type="car" depart="1424.50" departLane="best" departSpeed="max">
        <route edges="-4644 -1504 1502 -1485 -928 -802 -752 -749 -701" />
    </vehicle>
    <vehicle id="car2036" type="car" depart="1425.20" departLane="best" departSpeed="max">
        <route edges="-735 -703 701 927 1095 1607 -1472" />
    </vehicle>
    <vehicle id="car2037" type="car" depart="1425.90" departLane="best" departSpeed="max">
        <route edges="-3980 -3934 -1230 -984 -28 -22 -5 17 422 701 749 752 802 928" />
    </vehicle>
    <vehicle id="car2038" type="car" depart="1426.60" departLane="best" departSpeed="max">
        <route edges="-927 749 752 802 934" />
    </vehicle>
    <vehicle id="car2039" type="car" depart="1427.30" departLane="best" departSpeed="max">
        <route edges="-5239 -5228 -3899 -40 -22 -5 7 411 1468 1504 -2367 -552 -307" />
    </vehicle>
    <vehicle id="car2040" type="car" depart="1428.00" departLane="best" departSpeed="max">
        <route edges="-1607 -1095 1105 1472 1612 2619 2776 3655 4646 5005 5459" />
    </vehicle>
    <vehicle id="truck136" type="truck_truck" depart="1428.00" departLane="best" departSpeed="max">
        <route edges="-3967 -3927 3919 -2496 -412 426 807 -793 -436 290 307 552 2373 2506 2745 3018 3546" />
    </vehicle>
    <vehicle id="moto136" type="moto_motorcycle" depart="1428.00" departLane="best" departSpeed="max">
        <route edges="972 -782 280 -5 7 411" />
    </vehicle>
    <vehicle id="car2041" type="car" depart="1428.70" departLane="best" departSpeed="max">
        <route edges="-3508 -1725 -1454 -782 280 -5 17 422 701 927 1105" />
    </vehicle>
    <vehicle id="car2042" type="car" depart="1429.40" departLane="best" departSpeed="max">
        <route edges="2889 3960 -4204 -3675 -2776 -2751 -3129 3128 3392 5493" />
    </vehicle>
    <vehicle id="car2043" type="car" depart="1430.10" departLane="best" departSpeed="max">
        <route edges="-2777 -1105 -927 -701 -422 -17" />
    </vehicle>
    <vehicle id="car2044" type="car" depart="1430.80" departLane="best" departSpeed="max">
        <route edges="7 411 1468 1502 -1485 -928 934 -1942 2619 2776 3657 4203 5847" />
    </vehicle>
    <vehicle id="car2045" type="car" depart="1431.50" departLane="best" departSpeed="max">
        <route edges="40 -279 -154 -3 17 422 701 927 1095 1607 1610 2751 2776 3655 4646 5005 5479" />
    </vehicle>
    <vehicle id="car2046" type="car" depart="1432.20" departLane="best" departSpeed="max">
        <route edges="-144 411 1468 1502 -1485 -928 934 -1942 2619 2776 3675 4204" />
    </vehicle>
    <vehicle id="car2047" type="car" depart="1432.90" departLane="best" departSpeed="max">
        <route edges="-2777 1472 1612 1942 -934 928 1485 -1502 1504 -2367 2373" />
    </vehicle>
    <vehicle id="car2048" type="car" depart="1433.60" departLane="best" departSpeed="max">
        <route edges="-1468 793 -807 -719 735 805 -928 934 -1942 2619 2776 3655 3946 -3910" />
    </vehicle>
    <vehicle id="car2049" type="car" depart="1434.30" departLane="best" departSpeed="max">
        <route edges="-5721 -5001 -4646 -3655 -2776 -2619 -1612 -1472 -1105 -927 -701 -422 -17 5 22 40 3899 5228 -4775 -3892" />
    </vehicle>
    <vehicle id="car2050" type="car" depart="1435.00" departLane="best" departSpeed="max">
        <route edges="-5611 -5352 -4892 -2510 -2373 2367 -1504 -1468 -436" />
    </vehicle>
    <vehicle id="bus82" type="bus_bus" depart="1435.00" departLane="best" departSpeed="max">
        <route edges="-3892 -3512 -1725 -1454 -782 279" />
    </vehicle>
    <vehicle id="car2051" type="car" depart="1435.70" departLane="best" departSpeed="max">
        <route edges="-5493 -3392 -3128 3129 2751 2776 3655 3946 3953 4647" />
    </vehicle>
    <vehicle id="car2052" type="car" depart="1436.40" departLane="best" departSpeed="max">
        <route edges="-2993 3402 -3248 -2483 2731 2889 3960 -4204 4206" />
    </vehicle>
    <vehicle id="car2053" type="car" depart="1437.10" departLane="best" departSpeed="max">
        <route edges="-1454 -782 280 159 174 290 307 552 2373 2506 2745 3018 3540" />
    </vehicle>
    <vehicle id="car2054" type="car" depart="1437.80" departLane="best" departSpeed="max">
        <route edges="1502 3402 3404 -1504 -1468 -436 -174 -159" />
    </vehicle>
    <vehicle id="car2055" type="car" depart="1438.50" departLane="best" departSpeed="max">
        <route edges="3366 3398 -3514 -2496 -299 152 1449 3883 3888" />
    </vehicle>
    <vehicle id="truck137" type="truck_truck" depart="1438.50" departLane="best" departSpeed="max">
        <route edges="4775 -5228 -3899 -279 -154 299 2496" />
    </vehicle>
    <vehicle id="moto137" type="moto_motorcycle" depart="1438.50" departLane="best" departSpeed="max">
        <route edges="-3946 -3655 -2776 -2619 -1612 -1472 -1105 -927 -701 -422 -17 5 22 28 984 1230 3934 3980" />
    </vehicle>
    <vehicle id="car2056" type="car" depart="1439.20" departLane="best" departSpeed="max">
        <route edges="-17 3 152 1449 3883 3888 3927 3967" />
    </vehicle>
    <vehicle id="car2057" type="car" depart="1439.90" departLane="best" departSpeed="max">
        <route edges="-1222 -984 -28 40 -279 782 1454" />
    </vehicle>
    <vehicle id="car2058" type="car" depart="1440.60" departLane="best" departSpeed="max">
        <route edges="-3946 -3655 -2776 -2751 -3129 3128 3392 5493" />
    </vehicle>
    <vehicle id="car2059" type="car" depart="1441.30" departLane="best" departSpeed="max">
        <route edges="1488 -1454 -782 280 159 174 290 307 558" />
    </vehicle>
    <vehicle id="car2060" type="car" depart="1442.00" departLane="best" departSpeed="max">
        <route edges="-1454 -782 280 159 174 290 307 558" />
    </vehicle>
    <vehicle id="car2061" type="car" depart="1442.70" departLane="best" departSpeed="max">
        <route edges="1454 -1488 -1449 -152 154 279 1733 2264 -4781 4785 -5345 -3982" />
    </vehicle>
    <vehicle id="car2062" type="car" depart="1443.40" departLane="best" departSpeed="max">
        <route edges="-4772 -4523 3919 -2496 -412 422 701 749 752 802" />
    </vehicle>
    <vehicle id="car2063" type="car" depart="1444.10" departLane="best" departSpeed="max">
        <route edges="-2731 -968 934 -1942 2619 2776 3655 4646 5005 5479 -5721" />
    </vehicle>
    <vehicle id="car2064" type="car" depart="1444.80" departLane="best" departSpeed="max">
        <route edges="-3372 3366 3398 -3514 -2496 -412 -17 3 299" />
    </vehicle>
    <vehicle id="car2065" type="car" depart="1445.50" departLane="best" departSpeed="max">
        <route edges="-5484 -5016 -4206 -3675 3657 4203 5847" />
    </vehicle>
    <vehicle id="car2066" type="car" depart="1446.20" departLane="best" departSpeed="max">
        <route edges="-1468 793 -807 -719 735 805 1951 -2483 2731 2889 3960 -4204" />
    </vehicle>
    <vehicle id="car2067" type="car" depart="1446.90" departLane="best" departSpeed="max">
        <route edges="-5615 -5352 -4892 -2510 -2373 -552 -307 -290 436 793 -807 -719 718 -749" />
    </vehicle>
    <vehicle id="car2068" type="car" depart="1447.60" departLane="best" departSpeed="max">
        <route edges="-4775 -3892 -3512 3508 -3883 -1449 -152 -3 7 411 1468 1504 -3404 -3248" />
    </vehicle>
    <vehicle id="car2069" type="car" depart="1448.30" departLane="best" departSpeed="max">
        <route edges="-4644 -1504 -1468 793 -807" />
    </vehicle>
    <vehicle id="car2070" type="car" depart="1449.00" departLane="best" departSpeed="max">
        <route edges="-968 -802 -752 -749 -701 -422 -17 5 -280 279 -40" />
    </vehicle>
    <vehicle id="truck138" type="truck_truck" depart="1449.00" departLane="best" departSpeed="max">
        <route edges="-5493 -3392 3366 3398 -3514 -2496 -412 426 807 -793 -411" />
    </vehicle>
    <vehicle id="moto138" type="moto_motorcycle" depart="1449.00" departLane="best" departSpeed="max">
        <route edges="-3953 -3946 -3655 -2776 -2751 -3129 3128 3366 3398 -3514 -2496" />
    </vehicle>
    <vehicle id="car2071" type="car" depart="1449.70" departLane="best" departSpeed="max">
        <route edges="802 928 1485 -1502 -1468 -411 -7 3 299" />
    </vehicle>
    <vehicle id="car2072" type="car" depart="1450.40" departLane="best" departSpeed="max">
        <route edges="3532 -4892 -2510 -2373 -552 -307 -290 -174 -159 -280 279 3899" />
    </vehicle>
    <vehicle id="car2073" type="car" depart="1451.10" departLane="best" departSpeed="max">
        <route edges="4204 -3960 -2889 -2731 2483 3248 3404 -2367 2373 2510 4892 5352 5611" />
    </vehicle>
    <vehicle id="car2074" type="car" depart="1451.80" departLane="best" departSpeed="max">
        <route edges="3538 -5611 -5352 -4892 -2510 -2373 -552 -307 -290 -174 -159 -280 782 1454 -1488" />
    </vehicle>
    <vehicle id="car2075" type="car" depart="1452.50" departLane="best" departSpeed="max">
        <route edges="-5847 -4203 -3657 -2776 -2619 -1612 -1472 -1105 -927 -701 -422 -17 5 22 28 984 1230 3934 3982 5345 -4785" />
    </vehicle>
    <vehicle id="bus83" type="bus_bus" depart="1452.50" departLane="best" departSpeed="max">
        <route edges="-5484 -5016 -4206 -3675 -2776 -2751 -3129 3128 3366 3398 -3514 -3919 -3888 -3508 3512 3892 4775 -5228" />
    </vehicle>
    <vehicle id="car2076" type="car" depart="1453.20" departLane="best" departSpeed="max">
        <route edges="-30 -22 159 174 290 307 552 2373 2510 4892 5352 5615" />
    </vehicle>
    <vehicle id="car2077" type="car" depart="1453.90" departLane="best" departSpeed="max">
        <route edges="1472 -1607 -1095 -927 -701 -422 -17 5 22 28 984 1230 -2500" />
    </vehicle>
    <vehicle id="car2078" type="car" depart="1454.60" departLane="best" departSpeed="max">
        <route edges="-4772 -4523 3919 -2496 -412 422 703 719" />
    </vehicle>
    <vehicle id="car2079" type="car" depart="1455.30" departLane="best" departSpeed="max">
        <route edges="-805 -735 -703 -422 -17 5 22 40 3899 -3890 3892" />
    </vehicle>
    <vehicle id="car2080" type="car" depart="1456.00" departLane="best" departSpeed="max">
        <route edges="-3546 -3018 -2745 -2506 -2373 -552 -307 -290 436 -411" />
    </vehicle>
    <vehicle id="car2081" type="car" depart="1456.70" departLane="best" departSpeed="max">
        <route edges="-3008 -2745 -2506 -2373 -552 -307 -290 -174 -159 -280 782" />
    </vehicle>
    <vehicle id="car2082" type="car" depart="1457.40" departLane="best" departSpeed="max">
        <route edges="4781 -2264 -1733 -279 -154 299 -412 426 -719" />
    </vehicle>
    <vehicle id="car2083" type="car" depart="1458.10" departLane="best" departSpeed="max">
        <route edges="-5723 -5001 -4646 -3655 -2776 -2751 -3129 3128 3366 3398 -3514 -3919 -3888 -3508 3512 3890 -3899" />
    </vehicle>
    <vehicle id="car2084" type="car" depart="1458.80" departLane="best" departSpeed="max">
        <route edges="-2993 -1502 -1468 -436 290 307" />
    </vehicle>
    <vehicle id="car2085" type="car" depart="1459.50" departLane="best" departSpeed="max">
        <route edges="3402 3404 -1504 -1468 -436 290 307 552" />
    </vehicle>
    <vehicle id="truck139" type="truck_truck" depart="1459.50" departLane="best" departSpeed="max">
        <route edges="703 719 -426 -17 5 22 28 984 1230 3934 3980" />
    </vehicle>
    <vehicle id="moto139" type="moto_motorcycle" depart="1459.50" departLane="best" departSpeed="max">
        <route edges="-3540 -3018 -2745 -2506 -2373 2367 -1504 1502 -1485 -928 934 -1942 -1612 1610 -3129 3128 3392 5493" />
    </vehicle>
    <vehicle id="car2086" type="car" depart="1460.20" departLane="best" departSpeed="max">
        <route edges="-3982 -3934 -1230 -984 -28 -22 159 174 436" />
    </vehicle>
    <vehicle id="car2087" type="car" depart="1460.90" departLane="best" departSpeed="max">
        <route edges="-5615 -5352 -4892 -2510 -2373 -552 -307 -290 -174 -159 -280 -154 -3" />
    </vehicle>
    <vehicle id="car2088" type="car" depart="1461.60" departLane="best" departSpeed="max">
        <route edges="972 -782 280 -5 17 422 701 749 752 796" />
    </vehicle>
    <vehicle id="car2089" type="car" depart="1462.30" departLane="best" departSpeed="max">
        <route edges="-2993 -1485 -928 934 -1942 2619 2776 3657 4203 5847" />
    </vehicle>
    <vehicle id="car2090" type="car" depart="1463.00" departLane="best" departSpeed="max">
        <route edges="-5847 -4203 -3657 -2776 -2619 -1612 -1472 -1105 -927 -701 -422 -17 7" />
    </vehicle>
    <vehicle id="car2091" type="car" depart="1463.70" departLane="best" departSpeed="max">
        <route edges="3 154 279 -40 28 984 1230 3934 3982 5608" />
    </vehicle>
    <vehicle id="car2092" type="car" depart="1464.40" departLane="best" departSpeed="max">
        <route edges="-5224 -3969 -3927 -3888 -3508 -1725 -1454 -782 280 159" />
    </vehicle>
    <vehicle id="car2093" type="car" depart="1465.10" departLane="best" departSpeed="max">
        <route edges="-5345 -3982 -3934 -1230 -984 -28 -22 -5 17 422 701 927 1095 1607 1610 2751 2776 3657 4203 5847" />
    </vehicle>
    <vehicle id="car2094" type="car" depart="1465.80" departLane="best" departSpeed="max">
        <route edges="4533 4781 -2264 -1733 -279 -154 -3 17 422 701 927 1095 1607 1610 2751 2776 3657 4203 5847" />
    </vehicle>
    <vehicle id="car2095" type="car" depart="1466.50" departLane="best" departSpeed="max">
        <route edges="-2751 -1610 1612 1942 -934 928 1485 -1502 1504 -2367 2373 2510 4892 5352 5611 -3538" />
    </vehicle>
    <vehicle id="car2096" type="car" depart="1467.20" departLane="best" departSpeed="max">
        <route edges="299 -412 422 701 927 1095 1607 1610 2751 2776 3657" />
    </vehicle>
    <vehicle id="car2097" type="car" depart="1467.90" departLane="best" departSpeed="max">
        <route edges="-3927 3919 -2496 -412 422 703 735 805 1951 3248 3404" />
    </vehicle>
    <vehicle id="car2098" type="car" depart="1468.60" departLane="best" departSpeed="max">
        <route edges="-3546 -3018 -2745 -2506 -2373 -552 -307 -290 -174 -159 -280 279 1733 2264 -4781 4785 -5345 -3982" />
    </vehicle>
    <vehicle id="car2099" type="car" depart="1469.30" departLane="best" departSpeed="max">
        <route edges="1725 3508 3888 3919 -2496 -412 422 701 927 1095 1607 1612 1942 -934" />
    </vehicle>
    <vehicle id="car2100" type="car" depart="1470.00" departLane="best" departSpeed="max">
        <route edges="1725 3508 3888 3919 3514 -3398 -3366 -3128 3129 2751 2776" />
    </vehicle>
    <vehicle id="bus84" type="bus_bus" depart="1470.00" departLane="best" departSpeed="max">
        <route edges="-3927 3919 -2496 -412 426 807 -793 -436 290 307 552 2373 2510 4892 -3532 -3008" />
    </vehicle>
    <vehicle id="truck140" type="truck_truck" depart="1470.00" departLane="best" departSpeed="max">
        <route edges="-4204 -3675 -2776 -2751 -3129 3128 3366 3398 -3514 -3919 4523 -4769" />
    </vehicle>
    <vehicle id="moto140" type="moto_motorcycle" depart="1470.00" departLane="best" departSpeed="max">
        <route edges="-4659 -3953 -3946 -3655 -2776 -2751 -3129 3128 3366 3398 -3514 -3919 3927 3967" />
    </vehicle>
    <vehicle id="car2101" type="car" depart="1470.70" departLane="best" departSpeed="max">
        <route edges="-558 552 2373 2506 2745 3018 3546" />
    </vehicle>
    <vehicle id="car2102" type="car" depart="1471.40" departLane="best" departSpeed="max">
        <route edges="2373 2510 4892 -3532 -3008 -2745 -2506 -2373 -552 -307 -290 436 793 -807 -426 422 701 927 1105" />
    </vehicle>
    <vehicle id="car2103" type="car" depart="1472.10" departLane="best" departSpeed="max">
        <route edges="3953 4647 -4203 -3657 -2776 -2619 -1612 -1472 -1105 -927 -701 -422 -17 3 154 280" />
    </vehicle>
    <vehicle id="car2104" type="car" depart="1472.80" departLane="best" departSpeed="max">
        <route edges="-2993 3402 -3248 -2483 2731 2889 3960 -4204 -3675" />
    </vehicle>
    <vehicle id="car2105" type="car" depart="1473.50" departLane="best" departSpeed="max">
        <route edges="-1502 -1468 -411 -7 5 22 28 984 1230 3934 3986 4533 4781" />
    </vehicle>
    <vehicle id="car2106" type="car" depart="1474.20" departLane="best" departSpeed="max">
        <route edges="-144 411 1468 1502 -1485 -928 934 -1942 2619 2776 3655 4646 5005 5459 -4651" />
    </vehicle>
    <vehicle id="car2107" type="car" depart="1474.90" departLane="best" departSpeed="max">
        <route edges="-5016 -4206 -3675 3657 3910 3953 4659" />
    </vehicle>
    <vehicle id="car2108" type="car" depart="1475.60" departLane="best" departSpeed="max">
        <route edges="928 -805 -735 -703 -422 412 2496 -3919 4523 4772" />
    </vehicle>
    <vehicle id="car2109" type="car" depart="1476.30" departLane="best" departSpeed="max">
        <route edges="-1951 -928 934 -1942 2619 2776 3657 4203 5847" />
    </vehicle>
    <vehicle id="car2110" type="car" depart="1477.00" departLane="best" departSpeed="max">
        <route edges="927 1095 1607 1612 1942 -934 928 1485 -1502 1504 -2367 -552 558" />
    </vehicle>
    <vehicle id="car2111" type="car" depart="1477.70" departLane="best" departSpeed="max">
        <route edges="-5493 -3392 -3128 -2779 -2725 -1111 -927 749 -718" />
    </vehicle>
    <vehicle id="car2112" type="car" depart="1478.40" departLane="best" departSpeed="max">
        <route edges="2745 3008 3532 -4892 -2510 -2373 -552 -307 -290 -174 -159 22 28 984 1230" />
    </vehicle>
    <vehicle id="car2113" type="car" depart="1479.10" departLane="best" departSpeed="max">
        <route edges="-3986 -3934 -1230 -984 -28 -22 -5 17 422 701 927 1095 1607 1610 2751 2776 3657" />
    </vehicle>
    <vehicle id="car2114" type="car" depart="1479.80" departLane="best" departSpeed="max">
        <route edges="2777 -2725 -1111 -927 -701 -422 426 807 -793 -436 290 307 552 2373 2506 2745 3018 3540" />
    </vehicle>
    <vehicle id="car2115" type="car" depart="1480.50" departLane="best" departSpeed="max">
        <route edges="-5615 -5352 -4892 -2510 -2373 -552 558" />
    </vehicle>
    <vehicle id="truck141" type="truck_truck" depart="1480.50" departLane="best" departSpeed="max">
        <route edges="-1468 -411 -7 3 152 1449 3883 3888 3919 -2496" />
    </vehicle>
    <vehicle id="moto141" type="moto_motorcycle" depart="1480.50" departLane="best" departSpeed="max">
        <route edges="-5459 -5005 -4646 -3655 -2776 -2619 -1612 -1472 -1105 -927 -701 -422 -17 3 154 279 1733 2264 -4781 -4533 -3986" />
    </vehicle>
    <vehicle id="car2116" type="car" depart="1481.20" departLane="best" departSpeed="max">
        <route edges="3248 3404 -1504 -1468 -411 -7 5 22 30" />
    </vehicle>
    <vehicle id="car2117" type="car" depart="1481.90" departLane="best" departSpeed="max">
        <route edges="-5479 -5005 -4646 -3655 3675 4206 5016 5484" />
    </vehicle>
    <vehicle id="car2118" type="car" depart="1482.60" departLane="best" departSpeed="max">
        <route edges="-159 -5 3 152 972" />
    </vehicle>
    <vehicle id="car2119" type="car" depart="1483.30" departLane="best" departSpeed="max">
        <route edges="-5608 -3982 -3934 -1230 -984 -28 -22 -5 17 422 703 735 805 1485" />
    </vehicle>
    <vehicle id="car2120" type="car" depart="1484.00" departLane="best" departSpeed="max">
        <route edges="2745 3008 3532 -4892 -2510 -2373 2367 -1504 1502 -1485 -928 934 -1942 -1612 1610 -3129 3128 3392" />
    </vehicle>
    <vehicle id="car2121" type="car" depart="1484.70" departLane="best" departSpeed="max">
        <route edges="-5608 -3982 -3934 -1230 -984 -28 -22 -5 17 422 701 927 1095 1607 1610 2751 2776 3657 3910" />
    </vehicle>
    <vehicle id="car2122" type="car" depart="1485.40" departLane="best" departSpeed="max">
        <route edges="-1610 1612 2619 2776 3657 4203 -4647 4651 -5459 -5005" />
    </vehicle>
    <vehicle id="car2123" type="car" depart="1486.10" departLane="best" departSpeed="max">
        <route edges="-4785 4781 -2264 -1733 -279 -154 -3 17 422 701 927 1095 1607 1610 2751 2776 3657 4203 -4647 4651 -5459" />
    </vehicle>
    <vehicle id="car2124" type="car" depart="1486.80" departLane="best" departSpeed="max">
        <route edges="3888 3919 -2496 -412 426 807 -793 -436 290 307 552 2373 2510" />
    </vehicle>
    <vehicle id="car2125" type="car" depart="1487.50" departLane="best" departSpeed="max">
        <route edges="-5224 -3969 -3927 3919 3514 -3398 -3366 -3128 3129 2751 2776 3675" />
    </vehicle>
    <vehicle id="bus85" type="bus_bus" depart="1487.50" departLane="best" departSpeed="max">
        <route edges="3508 -3883 -1449 -152 -3 7 411 1468 1502 -1485 -928" />
    </vehicle>
    <vehicle id="car2126" type="car" depart="1488.20" departLane="best" departSpeed="max">
        <route edges="-2993 3402 -3248 -2483 2731 2889 3960 -4204 4206 5016 5484" />
    </vehicle>
    <vehicle id="car2127" type="car" depart="1488.90" departLane="best" departSpeed="max">
        <route edges="-5479 -5005 -4646 -3655 -2776 -2619 1942 -934 928 1485 -1502 1504 4644" />
    </vehicle>
    <vehicle id="car2128" type="car" depart="1489.60" departLane="best" departSpeed="max">
        <route edges="-2779 -2777 1472 1612 2619 2776 3655 4646 5005" />
    </vehicle>
    <vehicle id="car2129" type="car" depart="1490.30" departLane="best" departSpeed="max">
        <route edges="5479 -5721 -5001 -4646 -3655 3675 4204" />
    </vehicle>
    <vehicle id="car2130" type="car" depart="1491.00" departLane="best" departSpeed="max">
        <route edges="-5479 -5005 -4646 -3655 -2776 -2751 -3129 3128 3366 3398 -3514" />
    </vehicle>
    <vehicle id="truck142" type="truck_truck" depart="1491.00" departLane="best" departSpeed="max">
        <route edges="805 -928 934 -1942 -1612 1610 -3129 3128 3392" />
    </vehicle>
    <vehicle id="moto142" type="moto_motorcycle" depart="1491.00" departLane="best" departSpeed="max">
        <route edges="-5239 -5228 -3899 -40 -22 -5 17 422 701 927 1095 1607 1610 2751 2776 3675 4204 -3960" />
    </vehicle>
    <vehicle id="car2131" type="car" depart="1491.70" departLane="best" departSpeed="max">
        <route edges="-719 735 805 1485 -1502 1504 4644" />
    </vehicle>
    <vehicle id="car2132" type="car" depart="1492.40" departLane="best" departSpeed="max">
        <route edges="-3512 3508 -3883 -1449 -152 299 2496" />
    </vehicle>
    <vehicle id="car2133" type="car" depart="1493.10" departLane="best" departSpeed="max">
        <route edges="-3888 -3883 -1449 -152 -3 17 422 701 927 1095 1607 1610 2751 2776 3657 4203" />
    </vehicle>
    <vehicle id="car2134" type="car" depart="1493.80" departLane="best" departSpeed="max">
        <route edges="2500 -1230 -984 -28 -22 -5 17 422 701 749 752 802 968 2731 -2882" />
    </vehicle>
    <vehicle id="car2135" type="car" depart="1494.50" departLane="best" departSpeed="max">
        <route edges="-2779 -2777 1472 1612 1942 -934 928 1485 -1502 1504 -2367 2373" />
    </vehicle>
    <vehicle id="car2136" type="car" depart="1495.20" departLane="best" departSpeed="max">
        <route edges="-4651 4647 -4203 -3657 3675 4204 -3960 -2889 -2731 2483 3248 3404 -2367 2373 2506 2745 3018" />
    </vehicle>
    <vehicle id="car2137" type="car" depart="1495.90" departLane="best" departSpeed="max">
        <route edges="-4772 -4523 3927 3969 5224" />
    </vehicle>
    <vehicle id="car2138" type="car" depart="1496.60" departLane="best" departSpeed="max">
        <route edges="-5608 -3982 -3934 -1230 -984 -28 -22 -5 7" />
    </vehicle>
    <vehicle id="car2139" type="car" depart="1497.30" departLane="best" departSpeed="max">
        <route edges="-4769 -3971 -3927 -3888 -3508 3512 3890 -3899 -40 28 984 1230" />
    </vehicle>
    <vehicle id="car2140" type="car" depart="1498.00" departLane="best" departSpeed="max">
        <route edges="30 -1222 -984 -28 -22 -5 17 422 701 927 1095 1607 1610 2751 2776 3655 4646 5001 5723" />
    </vehicle>
    <vehicle id="car2141" type="car" depart="1498.70" departLane="best" departSpeed="max">
        <route edges="-5852 -3372 3366 3398 -3514 -3919 3927 3967" />
    </vehicle>
    <vehicle id="car2142" type="car" depart="1499.40" departLane="best" departSpeed="max">
        <route edges="-30 -22 159 174 290 307 558" />
    </vehicle>
    <vehicle id="car2143" type="car" depart="1500.10" departLane="best" departSpeed="max">
        <route edges="-3137 -1111 -927 -701 -422 -17 7 411 1468 1504 4644" />
    </vehicle>
    <vehicle id="car2144" type="car" depart="1500.80" departLane="best" departSpeed="max">
        <route edges="-5224 -3969 -3927 -3888 -3883 -1449 -152 -3 7 411 1468 1504 -2367 -552" />
    </vehicle>
    <vehicle id="car2145" type="car" depart="1501.50" departLane="best" departSpeed="max">
        <route edges="30 2261 -1733 -279 280 159 174 290 307 552 2367" />
    </vehicle>
    <vehicle id="truck143" type="truck_truck" depart="1501.50" departLane="best" departSpeed="max">
        <route edges="3128 3366 3398 -3514 -2496 -412 426 807 -793 -411" />
    </vehicle>
    <vehicle id="moto143" type="moto_motorcycle" depart="1501.50" departLane="best" departSpeed="max">
        <route edges="-5228 -3899 -40 -22 -5 17 422 701 749 752 802 968 2731 2889 3960 -4204 -3675" />
    </vehicle>
    <vehicle id="car2146" type="car" depart="1502.20" departLane="best" departSpeed="max">
        <route edges="-299 154 279 3899 5228 -4775 -3892" />
    </vehicle>
    <vehicle id="car2147" type="car" depart="1502.90" departLane="best" departSpeed="max">
        <route edges="-934 928 -805 -735 -703 -422" />
    </vehicle>
    <vehicle id="car2148" type="car" depart="1503.60" departLane="best" departSpeed="max">
        <route edges="-5484 -5016 -4206 -3675 -2776 -2751 -3129 3128 3392 5493" />
    </vehicle>
    <vehicle id="car2149" type="car" depart="1504.30" departLane="best" departSpeed="max">
        <route edges="-5723 -5001 -4646 -3655 -2776 -2619 -1612 -1472 2777 -2725 -1111" />
    </vehicle>
    <vehicle id="car2150" type="car" depart="1505.00" departLane="best" departSpeed="max">
        <route edges="422 703 719 -426 412 -299 154 279 -40" />
    </vehicle>
    <vehicle id="bus86" type="bus_bus" depart="1505.00" departLane="best" departSpeed="max">
        <route edges="-4659 -3953 -3946 -3655 -2776 -2751 -3129 3128 3366 3398 -3514 -3919 3927 3969 5224" />
    </vehicle>
    <vehicle id="car2151" type="car" depart="1505.70" departLane="best" departSpeed="max">
        <route edges="-718 -703 701 927 1095 1607 1610 2751" />
    </vehicle>
    <vehicle id="car2152" type="car" depart="1506.40" departLane="best" departSpeed="max">
        <route edges="-5005 -4646 -3655 3675 4204 -3960 -2889 -2731 2483 3248 3404 -2367 2373 2510 4892 -3532 -3008 -2745 -2506 -2373" />
    </vehicle>
    <vehicle id="car2153" type="car" depart="1507.10" departLane="best" departSpeed="max">
        <route edges="-782 280 -5 17 422 701 927 1095 1607 1610 2751 2776 3655 3946 3953 4647 -4203" />
    </vehicle>
    <vehicle id="car2154" type="car" depart="1507.80" departLane="best" departSpeed="max">
        <route edges="-5723 -5001 -4646 -3655 -2776 -2619 -1612 -1472 -1105 -927 -701 -422 -17 3 152 1449 3883 3888" />
    </vehicle>
    <vehicle id="car2155" type="car" depart="1508.50" departLane="best" departSpeed="max">
        <route edges="-5847 -4203 -3657 3675 4206 5016 5484" />
    </vehicle>
    <vehicle id="car2156" type="car" depart="1509.20" departLane="best" departSpeed="max">
        <route edges="1468 1504 -2367 -552 -307 -290 -174 -159 -280 782 -972 -152" />
    </vehicle>
    <vehicle id="car2157" type="car" depart="1509.90" departLane="best" departSpeed="max">
        <route edges="3960 -4204 -3675 -2776 -2619 -1612 -1472 -1105 -927 -701 -422 -17 5 22 28 984 1230 3934 3980" />
    </vehicle>
    <vehicle id="car2158" type="car" depart="1510.60" departLane="best" departSpeed="max">
        <route edges="3910 -3946 -3655 -2776 -2619 -1612 -1472 -1105 -927 -701 -422 -17 5 -280 279 1733 2264 -4781 4785 -5345" />
    </vehicle>
    <vehicle id="car2159" type="car" depart="1511.30" departLane="best" departSpeed="max">
        <route edges="5001 5721 -5479 -5005 -4646 -3655 -2776 -2751 -1610" />
    </vehicle>
    <vehicle id="car2160" type="car" depart="1512.00" departLane="best" departSpeed="max">
        <route edges="154 280 -5 17 422 701 927 1095 1607 1610 2751 2776 3657" />
    </vehicle>
    <vehicle id="truck144" type="truck_truck" depart="1512.00" departLane="best" departSpeed="max">
        <route edges="3919 -2496 -412 -17 5 159 174 436" />
    </vehicle>
    <vehicle id="moto144" type="moto_motorcycle" depart="1512.00" departLane="best" departSpeed="max">
        <route edges="-290 436 793 -807 -426 412 2496 -3919 3927 3969 5224" />
    </vehicle>
    <vehicle id="car2161" type="car" depart="1512.70" departLane="best" departSpeed="max">
        <route edges="174 290 307 552 2373 2506 2745 3018 3546" />
    </vehicle>
    <vehicle id="car2162" type="car" depart="1513.40" departLane="best" departSpeed="max">
        <route edges="3248 3404 -1504 -1468 -411 -7 3 154 279 3899 -3890 -3512" />
    </vehicle>
    <vehicle id="car2163" type="car" depart="1514.10" departLane="best" departSpeed="max">
        <route edges="-5484 -5016 -4206 4204 -3960 -2889 -2731 2483 3248 3404 -2367 2373 2506 2745 3008 3538" />
    </vehicle>
    <vehicle id="car2164" type="car" depart="1514.80" departLane="best" departSpeed="max">
        <route edges="5345 -4785 4781 -2264 -1733 -279 280 159 174 290 307 552 2373 2506 2745 3008 3532 -4892 -2510" />
    </vehicle>
    <vehicle id="car2165" type="car" depart="1515.50" departLane="best" departSpeed="max">
        <route edges="-3980 -3934 -1230 -984" />
    </vehicle>
    <vehicle id="car2166" type="car" depart="1516.20" departLane="best" departSpeed="max">
        <route edges="-4769 -3971 -3927 3919 -2496 -412 422 701 749 752 802 968 2483 -1951" />
    </vehicle>
    <vehicle id="car2167" type="car" depart="1516.90" departLane="best" departSpeed="max">
        <route edges="-5228 -3899 -40 -22 -5 17 422 703 735 805 1951 3248" />
    </vehicle>
    <vehicle id="car2168" type="car" depart="1517.60" departLane="best" departSpeed="max">
        <route edges="-3969 -3927 -3888 -3883 -1449 -152 -3" />
    </vehicle>
    <vehicle id="car2169" type="car" depart="1518.30" departLane="best" departSpeed="max">
        <route edges="1942 -934 928 -805 -735 -703 -422 412 2496 -3919 4523 -4769" />
    </vehicle>
    <vehicle id="car2170" type="car" depart="1519.00" departLane="best" departSpeed="max">
        <route edges="-5615 5611 -3538 -3008 3018" />
    </vehicle>
    <vehicle id="car2171" type="car" depart="1519.70" departLane="best" departSpeed="max">
        <route edges="-984 -28 -22 -5 17 422 701 749 752 802 928" />
    </vehicle>
    <vehicle id="car2172" type="car" depart="1520.40" departLane="best" departSpeed="max">
        <route edges="-5493 -3392 -3128 -2779 -2725 -1111 -927 -701 -422 412" />
    </vehicle>
    <vehicle id="car2173" type="car" depart="1521.10" departLane="best" departSpeed="max">
        <route edges="5352 5611 -3538 -3008 -2745 -2506 -2373 -552 -307 -290 436 793 -807 -426 422 701 927" />
    </vehicle>
    <vehicle id="car2174" type="car" depart="1521.80" departLane="best" departSpeed="max">
        <route edges="-3967 -3927 3919 3514 -3398 -3366 -3128 3129 2751 2776 3655" />
    </vehicle>
    <vehicle id="car2175" type="car" depart="1522.50" departLane="best" departSpeed="max">
        <route edges="-40 -22 159 174 290 307 552 2373 2506 2745 3018" />
    </vehicle>
    <vehicle id="bus87" type="bus_bus" depart="1522.50" departLane="best" departSpeed="max">
        <route edges="-3982 -3934 -1230 -984 -28 40 3899 5228" />
    </vehicle>
    <vehicle id="truck145" type="truck_truck" depart="1522.50" departLane="best" departSpeed="max">
        <route edges="4203 -4647 -3953 -3946 -3655 -2776 -2619 -1612 -1472 -1105 -927 -701 -422 -17 3 154 279" />
    </vehicle>
    <vehicle id="moto145" type="moto_motorcycle" depart="1522.50" departLane="best" departSpeed="max">
        <route edges="-3986 -3934 -1230 -984 -28 40" />
    </vehicle>
    <vehicle id="car2176" type="car" depart="1523.20" departLane="best" departSpeed="max">
        <route edges="972 -782 -154 299 2496 3514 -3398 -3137 -1111 -927" />
    </vehicle>
    <vehicle id="car2177" type="car" depart="1523.90" departLane="best" departSpeed="max">
        <route edges="-290 436 793 -807 -426 422 701 927 1111 3137 3398" />
    </vehicle>
    <vehicle id="car2178" type="car" depart="1524.60" departLane="best" departSpeed="max">
        <route edges="-5608 -3982 -3934 -1230 -984 -28 40 3899 -3890 -3512 3508 3888 3919" />
    </vehicle>
    <vehicle id="car2179" type="car" depart="1525.30" departLane="best" departSpeed="max">
        <route edges="-552 -307 -290 436 793 -807 -426 422 701 927 1111 3137 3398 -3514" />
    </vehicle>
    <vehicle id="car2180" type="car" depart="1526.00" departLane="best" departSpeed="max">
        <route edges="-802 -752 -749 -701 -422 412 2496 -3919 4523" />
    </vehicle>
    <vehicle id="car2181" type="car" depart="1526.70" departLane="best" departSpeed="max">
        <route edges="805 -928 934 -1942 -1612 -1607 -1095" />
    </vehicle>
    <vehicle id="car2182" type="car" depart="1527.40" departLane="best" departSpeed="max">
        <route edges="-1472 -1105 -927 -701 -422 -17 5 22 40 3899 -3890 3892" />
    </vehicle>
    <vehicle id="car2183" type="car" depart="1528.10" departLane="best" departSpeed="max">
        <route edges="-28 -22 -5 17 422 701 927 1095 1607 1610 2751 2776 3675 4206 5016 5488" />
    </vehicle>
    <vehicle id="car2184" type="car" depart="1528.80" departLane="best" departSpeed="max">
        <route edges="3402 3404 -1504 -1468 -411 -7 5 22 28 984" />
    </vehicle>
    <vehicle id="car2185" type="car" depart="1529.50" departLane="best" departSpeed="max">
        <route edges="-5224 -3969 -3927 3919 -2496 -412 426 -719 718 -749" />
    </vehicle>
    <vehicle id="car2186" type="car" depart="1530.20" departLane="best" departSpeed="max">
        <route edges="-5847 -4203 -3657 -2776 -2619 -1612 -1472 -1105 -927 -701 -422 -17 5 22 28 984 1230 3934" />
    </vehicle>
    <vehicle id="car2187" type="car" depart="1530.90" departLane="best" departSpeed="max">
        <route edges="-1230 -984 -28 40 3899 -3890" />
    </vehicle>
    <vehicle id="car2188" type="car" depart="1531.60" departLane="best" departSpeed="max">
        <route edges="-3980 -3934 -1230 -984 -28 -22 -5 7 411 1468 1502 2993" />
    </vehicle>
    <vehicle id="car2189" type="car" depart="1532.30" departLane="best" departSpeed="max">
        <route edges="-4203 -3657 -2776 -2619 -1612 -1472 2777 -2725 -1111" />
    </vehicle>
    <vehicle id="car2190" type="car" depart="1533.00" departLane="best" departSpeed="max">
        <route edges="2510 4892 -3532 -3008 -2745 -2506 -2373 -552 -307 -290 436 -411 -7 3 152 1449 3883" />
    </vehicle>
    <vehicle id="truck146" type="truck_truck" depart="1533.00" departLane="best" departSpeed="max">
        <route edges="5 -280 782 1454 1725 3508" />
    </vehicle>
    <vehicle id="moto146" type="moto_motorcycle" depart="1533.00" departLane="best" departSpeed="max">
        <route edges="3892 4775 -5228 -3899 -40 -22 -5 17 422 701 749 752 802 968 2731 2889" />
    </vehicle>
    <vehicle id="car2191" type="car" depart="1533.70" departLane="best" departSpeed="max">
        <route edges="-422 -17 3 152 972 -782" />
    </vehicle>
    <vehicle id="car2192" type="car" depart="1534.40" departLane="best" departSpeed="max">
        <route edges="154 280 -5 17 422 701 927 1095 1607 1610 2751 2776 3655 4646 5001 5723" />
    </vehicle>
    <vehicle id="car2193" type="car" depart="1535.10" departLane="best" departSpeed="max">
        <route edges="3398 -3514 -2496 -412 422 701 749 752 802 968 2731 2889 3960" />
    </vehicle>
    <vehicle id="car2194" type="car" depart="1535.80" departLane="best" departSpeed="max">
        <route edges="-5493 -3392 3366 3398 -3514 -2496 -299 154 279 3899" />
    </vehicle>
    <vehicle id="car2195" type="car" depart="1536.50" departLane="best" departSpeed="max">
        <route edges="4523 -4769 -3971 -3927 3919 -2496 -412 426 807 -793 -436 290 305" />
    </vehicle>
    <vehicle id="car2196" type="car" depart="1537.20" departLane="best" departSpeed="max">
        <route edges="-436 -174 -159 -280 782 1454 1725 3508 3888 3927 3969 5224" />
    </vehicle>
    <vehicle id="car2197" type="car" depart="1537.90" departLane="best" departSpeed="max">
        <route edges="-5224 -3969 -3927 3919 3514 -3398 -3366 -3128 3129 2751 2776 3655 3946 3953 4659" />
    </vehicle>
    <vehicle id="car2198" type="car" depart="1538.60" departLane="best" departSpeed="max">
        <route edges="3899 -3890 -3512 -1725 -1454 -782 279 1733 2264 -4781 4785 -5345" />
    </vehicle>
    <vehicle id="car2199" type="car" depart="1539.30" departLane="best" departSpeed="max">
        <route edges="2510 4892 -3532 -3008 -2745 -2506 -2373 2367 -3404 -3248 -2483 2731 2889 3960 -4204 -3675 3655 4646 5005 5479 -5721" />
    </vehicle>
    <vehicle id="car2200" type="car" depart="1540.00" departLane="best" departSpeed="max">
        <route edges="-5615 -5352 -4892 -2510 -2373 2367 -3404 -3248 -2483 2731 2889 3960 -4204 -3675 3655 3946 -3910" />
    </vehicle>
    <vehicle id="bus88" type="bus_bus" depart="1540.00" departLane="best" departSpeed="max">
        <route edges="-3546 -3018 -2745 -2506 2510" />
    </vehicle>
    <vehicle id="car2201" type="car" depart="1540.70" departLane="best" departSpeed="max">
        <route edges="17 412 -299 154 279 3899 5228 5239" />
    </vehicle>
    <vehicle id="car2202" type="car" depart="1541.40" departLane="best" departSpeed="max">
        <route edges="436 793 -807 -426 412 2496 3514 -3398 -3137 -1111 -927" />
    </vehicle>
    <vehicle id="car2203" type="car" depart="1542.10" departLane="best" departSpeed="max">
        <route edges="782 -972 -152 -3 5 22 28 984 1230 3934 3982 5345 -4785" />
    </vehicle>
    <vehicle id="car2204" type="car" depart="1542.80" departLane="best" departSpeed="max">
        <route edges="-1488 -1449 -152 -3 17 426 807" />
    </vehicle>
    <vehicle id="car2205" type="car" depart="1543.50" departLane="best" departSpeed="max">
        <route edges="-972 -152 -3 17 422 701 927 1095 1607 1610 2751 2776 3675 4206 5016 5488" />
    </vehicle>
    <vehicle id="truck147" type="truck_truck" depart="1543.50" departLane="best" departSpeed="max">
        <route edges="-2993 -1485 -928 934 -1942 2619 2776 3655 4646 5001 5723" />
    </vehicle>
    <vehicle id="moto147" type="moto_motorcycle" depart="1543.50" departLane="best" departSpeed="max">
        <route edges="-5608 -3982 -3934 -1230 -984 -28 40 -279 782 1454 -1488 -1449" />
    </vehicle>
    <vehicle id="car2206" type="car" depart="1544.20" departLane="best" departSpeed="max">
        <route edges="-5852 -3372 3366 3398 -3514 -2496 -299 154 782 1454" />
    </vehicle>
    <vehicle id="car2207" type="car" depart="1544.90" departLane="best" departSpeed="max">
        <route edges="-749 -701 -422 426 807 -793 -436 290 307 558" />
    </vehicle>
    <vehicle id="car2208" type="car" depart="1545.60" departLane="best" departSpeed="max">
        <route edges="280 159 174 436" />
    </vehicle>
    <vehicle id="car2209" type="car" depart="1546.30" departLane="best" departSpeed="max">
        <route edges="-40 -22 -5 17 422 703 735 805 1485 -1502" />
    </vehicle>
    <vehicle id="car2210" type="car" depart="1547.00" departLane="best" departSpeed="max">
        <route edges="-5224 -3969 -3927 3919 -2496 -412 422 701 749 752 802 968 2731 2889" />
    </vehicle>
    <vehicle id="car2211" type="car" depart="1547.70" departLane="best" departSpeed="max">
        <route edges="-3546 -3018 -2745 -2506 -2373 2367 -1504 1502 -1485 -928 968 2483" />
    </vehicle>
    <vehicle id="car2212" type="car" depart="1548.40" departLane="best" departSpeed="max">
        <route edges="701 749 -718 -703 -422 -17 3 154 279 1733 2264 -4781 -4533 -3986 -3934" />
    </vehicle>
    <vehicle id="car2213" type="car" depart="1549.10" departLane="best" departSpeed="max">
        <route edges="-3980 -3934 -1230 -984 -28 -22 -5 17 422 701 927 1111 2725 -2777" />
    </vehicle>
    <vehicle id="car2214" type="car" depart="1549.80" departLane="best" departSpeed="max">
        <route edges="3137 -3366 -3128 3129 2751 2776 3655 4646 5005" />
    </vehicle>
    <vehicle id="car2215" type="car" depart="1550.50" departLane="best" departSpeed="max">
        <route edges="-558 -307 -290 436 1468 1502 -1485 -928 934 -1942 2619 2776 3655 3946 -3910 -3657" />
    </vehicle>
    <vehicle id="car2216" type="car" depart="1551.20" departLane="best" departSpeed="max">
        <route edges="-5615 -5352 -4892 -2510 -2373 2367 -3404 -3248 -2483 2731 2889 3960 -4204 -3675 3655 4646 5001" />
    </vehicle>
    <vehicle id="car2217" type="car" depart="1551.90" departLane="best" departSpeed="max">
        <route edges="3675 4204 -3960 -2889 -2882 -1942 -1612 1610 -3129 3128 3372 5852" />
    </vehicle>
    <vehicle id="car2218" type="car" depart="1552.60" departLane="best" departSpeed="max">
        <route edges="1607 -1472 -1105 -927 -701 -422 412 -299" />
    </vehicle>
    <vehicle id="car2219" type="car" depart="1553.30" departLane="best" departSpeed="max">
        <route edges="2483 3248 3404 -2367 2373 2506 2745 3008" />
    </vehicle>
    <vehicle id="car2220" type="car" depart="1554.00" departLane="best" departSpeed="max">
        <route edges="1725 3508 -3883 -1449 -152 -3 7 411 1468 1504 -2367 2373 2506 2745 3018 3546" />
    </vehicle>
    <vehicle id="truck148" type="truck_truck" depart="1554.00" departLane="best" departSpeed="max">
        <route edges="-3980 -3934 -1230 -984 -28 -22 -5 17 422 701 927 1095 1607 1610 2751 2776 3657 4203 5847" />
    </vehicle>
    <vehicle id="moto148" type="moto_motorcycle" depart="1554.00" departLane="best" departSpeed="max">
        <route edges="1607 1612 1942 -934 928 1485 2993" />
    </vehicle>
    <vehicle id="car2221" type="car" depart="1554.70" departLane="best" departSpeed="max">
        <route edges="-2500 -2264 -1733 -279 -154 -3 17 422 701 927 1111 2725" />
    </vehicle>
    <vehicle id="car2222" type="car" depart="1555.40" departLane="best" departSpeed="max">
        <route edges="-1607 -1095 -927 -701 -422 -17 5 22 30" />
    </vehicle>
    <vehicle id="car2223" type="car" depart="1556.10" departLane="best" departSpeed="max">
        <route edges="1485 -1502 1504 -2367 2373 2506 2745 3008 3538 -5611" />
    </vehicle>
    <vehicle id="car2224" type="car" depart="1556.80" departLane="best" departSpeed="max">
        <route edges="-5852 -3372 3366 3398 -3514 -2496 -412 426 807 -793 -436 290 307 552 2373 2506 2745 3008 3538 -5611" />
    </vehicle>
    <vehicle id="car2225" type="car" depart="1557.50" departLane="best" departSpeed="max">
        <route edges="4523 -4769 -3971 -3927 3919 3514 -3398 -3137 -1111 -927 -701" />
    </vehicle>
    <vehicle id="bus89" type="bus_bus" depart="1557.50" departLane="best" departSpeed="max">
        <route edges="-4659 -3953 -3946 -3655 -2776 -2619 -1612 -1472 -1105 -927 -701 -422 -17 3 152 972" />
    </vehicle>
    <vehicle id="car2226" type="car" depart="1558.20" departLane="best" departSpeed="max">
        <route edges="-3398 -3137 -1111 -927 -701 -422 -17 5 22 40 3899 5228 -4775" />
    </vehicle>
    <vehicle id="car2227" type="car" depart="1558.90" departLane="best" departSpeed="max">
        <route edges="-411 -7 5 22 30 2261" />
    </vehicle>
    <vehicle id="car2228" type="car" depart="1559.60" departLane="best" departSpeed="max">
        <route edges="-279 280 -5 17 422 701 927 1095 1607 1610 -3129" />
    </vehicle>
    <vehicle id="car2229" type="car" depart="1560.30" departLane="best" departSpeed="max">
        <route edges="-3953 -3946 -3655 -2776 -2619 1942 -934 928 1485 -1502 -1468 -436 -174 -144" />
    </vehicle>
    <vehicle id="car2230" type="car" depart="1561.00" departLane="best" departSpeed="max">
        <route edges="-934 928 1485 2993" />
    </vehicle>
    <vehicle id="car2231" type="car" depart="1561.70" departLane="best" departSpeed="max">
        <route edges="-3514 -2496 -412 422 701 749 752 802 928 -805" />
    </vehicle>
    <vehicle id="car2232" type="car" depart="1562.40" departLane="best" departSpeed="max">
        <route edges="2264 2500 -1230 -984 -28 -22 159 174 290 307 552 2373 2506 2745 3008 3532 -4892" />
    </vehicle>
    <vehicle id="car2233" type="car" depart="1563.10" departLane="best" departSpeed="max">
        <route edges="-3675 -2776 -2619 -1612 -1472 -1105 -927 -701 -422 -17 5 22 40 1733 -2261" />
    </vehicle>
    <vehicle id="car2234" type="car" depart="1563.80" departLane="best" departSpeed="max">
        <route edges="-807 -426 -17 3 152 972 -782" />
    </vehicle>
    <vehicle id="car2235" type="car" depart="1564.50" departLane="best" departSpeed="max">
        <route edges="-5345 -3982 -3934 -1230 -984 -28 -22 -5 7 411 1468 1504 -2367 -552 -307 -290" />
    </vehicle>
    <vehicle id="truck149" type="truck_truck" depart="1564.50" departLane="best" departSpeed="max">
        <route edges="-5723 -5001 -4646 -3655 -2776 -2619 -1612 -1472 -1105 -927 -701 -422 -17 3 152 1449 1488" />
    </vehicle>
    <vehicle id="moto149" type="moto_motorcycle" depart="1564.50" departLane="best" departSpeed="max">
        <route edges="-4533 -3986 -3934 -1230 -984 -28 -22 -5 17 422 701 927 1111 2725 2779 3128 3392 5493" />
    </vehicle>
    <vehicle id="car2236" type="car" depart="1565.20" departLane="best" departSpeed="max">
        <route edges="-5488 -5016 -4206 -3675 -2776 -2619 -1612 -1472 -1105 -927 -701 -422 -17 5 22 28 984 1230 3934 3980" />
    </vehicle>
    <vehicle id="car2237" type="car" depart="1565.90" departLane="best" departSpeed="max">
        <route edges="-2751 -1610 -1607 -1095 -927 -701 -422 -17" />
    </vehicle>
    <vehicle id="car2238" type="car" depart="1566.60" departLane="best" departSpeed="max">
        <route edges="-749 -701 -422 426 807 -793 -436 290 307 552 2373 2506 2745 3018 3540" />
    </vehicle>
    <vehicle id="car2239" type="car" depart="1567.30" departLane="best" departSpeed="max">
        <route edges="3899 -3890 -3512 3508 3888 3919 -2496 -412 422" />
    </vehicle>
    <vehicle id="car2240" type="car" depart="1568.00" departLane="best" departSpeed="max">
        <route edges="-927 -701 -422 426 807 -793 -436 290 307 552 2373 2506 2745 3008 3538 -5611" />
    </vehicle>
    <vehicle id="car2241" type="car" depart="1568.70" departLane="best" departSpeed="max">
        <route edges="3655 3946 -3910 -3657 3675 4204 -3960 -2889 -2731 2483 3248 3404 4644" />
    </vehicle>
    <vehicle id="car2242" type="car" depart="1569.40" departLane="best" departSpeed="max">
        <route edges="154 280 159 174 290 305" />
    </vehicle>
    <vehicle id="car2243" type="car" depart="1570.10" departLane="best" departSpeed="max">
        <route edges="793 -807 -426 412 2496 -3919 4523 4772" />
    </vehicle>
    <vehicle id="car2244" type="car" depart="1570.80" departLane="best" departSpeed="max">
        <route edges="-5484 -5016 -4206 -3675 -2776 -2619 -1612 -1472 -1105 -927 -701 -422 412 -299" />
    </vehicle>
    <vehicle id="car2245" type="car" depart="1571.50" departLane="best" departSpeed="max">
        <route edges="3532 -4892 -2510 -2373 2367 -3404 -3248 -2483 2731 2889 3960 -4204 -3675 3655 4646 5001 5723" />
    </vehicle>
    <vehicle id="car2246" type="car" depart="1572.20" departLane="best" departSpeed="max">
        <route edges="-5488 -5016 -4206 -3675 -2776 -2619 -1612 -1472 -1105 -927 -701 -422 -17 5 22 40 1733 2264 2500" />
    </vehicle>
    <vehicle id="car2247" type="car" depart="1572.90" departLane="best" departSpeed="max">
        <route edges="17 412 -299 154 279 -40 28 984 1230 3934 3986 4533" />
    </vehicle>
    <vehicle id="car2248" type="car" depart="1573.60" departLane="best" departSpeed="max">
        <route edges="-5484 -5016 -4206 -3675 -2776 -2619 -1612 -1472 -1105 -927 -701 -422 -17 3 154 279 1733 2264 -4781 4785 -5345 -3982" />
    </vehicle>
    <vehicle id="car2249" type="car" depart="1574.30" departLane="best" departSpeed="max">
        <route edges="-3540 -3018 -2745 -2506 -2373 2367 -1504 1502 -1485 -928 934 -1942 -1612 1610 -3129 3128 3392 5493" />
    </vehicle>
    <vehicle id="car2250" type="car" depart="1575.00" departLane="best" departSpeed="max">
        <route edges="-927 749 752 802 934 -1942 2619 2776 3655 4646 5001 5723" />
    </vehicle>
    <vehicle id="bus90" type="bus_bus" depart="1575.00" departLane="best" departSpeed="max">
        <route edges="-3655 3675 4204 -3960 -2889 -2731 2483 3248 3404 -2367 2373 2506 2745 3018 3540" />
    </vehicle>
    <vehicle id="truck150" type="truck_truck" depart="1575.00" departLane="best" departSpeed="max">
        <route edges="-5608 -3982 -3934 -1230 -984 -28 -22 -5 17 422 701 927 1105" />
    </vehicle>
    <vehicle id="moto150" type="moto_motorcycle" depart="1575.00" departLane="best" departSpeed="max">
        <route edges="280 -5 17 412 2496 -3919 3927 3969 5224" />
    </vehicle>
    <vehicle id="car2251" type="car" depart="1575.70" departLane="best" departSpeed="max">
        <route edges="-4772 -4523 3919 -2496 -412 422" />
    </vehicle>
    <vehicle id="car2252" type="car" depart="1576.40" departLane="best" departSpeed="max">
        <route edges="1504 -3404 -3248 -1951 -805 -735 -703 -422 412 2496 -3919 3927 3969 5224" />
    </vehicle>
    <vehicle id="car2253" type="car" depart="1577.10" departLane="best" departSpeed="max">
        <route edges="-1488 -1449 -152 -3 17 422 701 927 1095 1607 1610 2751" />
    </vehicle>
    <vehicle id="car2254" type="car" depart="1577.80" departLane="best" departSpeed="max">
        <route edges="-307 -290 -174 -159 -280 279 1733 2264 -4781 4785" />
    </vehicle>
    <vehicle id="car2255" type="car" depart="1578.50" departLane="best" departSpeed="max">
        <route edges="-793 1468 1502 -1485 -928 934 -1942 2619 2776 3675 4204 -3960 -2889" />
    </vehicle>
    <vehicle id="car2256" type="car" depart="1579.20" departLane="best" departSpeed="max">
        <route edges="-2745 -2506 -2373 2367 -3404 -3248 -2483 2731 2889 3960 -4204 -3675 3655 4646 5005 5459" />
    </vehicle>
    <vehicle id="car2257" type="car" depart="1579.90" departLane="best" departSpeed="max">
        <route edges="3398 -3514 -2496 -412 422 701 749 -718" />
    </vehicle>
    <vehicle id="car2258" type="car" depart="1580.60" departLane="best" departSpeed="max">
        <route edges="1454 1725 3508 3888 3927 3969 5224" />
    </vehicle>
    <vehicle id="car2259" type="car" depart="1581.30" departLane="best" departSpeed="max">
        <route edges="-5615 -5352 -4892 -2510 -2373 2367 -1504 1502" />
    </vehicle>
    <vehicle id="car2260" type="car" depart="1582.00" departLane="best" departSpeed="max">
        <route edges="-5016 -4206 -3675 -2776 -2751 -3129 3128 3366 3398 -3514 -3919 -3888 -3508 3512 3890" />
    </vehicle>
    <vehicle id="car2261" type="car" depart="1582.70" departLane="best" departSpeed="max">
        <route edges="-5723 -5001 -4646 -3655 -2776 -2619 1942 -934 -802 796" />
    </vehicle>
    <vehicle id="car2262" type="car" depart="1583.40" departLane="best" departSpeed="max">
        <route edges="-4772 -4523 3919 -2496 -412 426 807 -793" />
    </vehicle>
    <vehicle id="car2263" type="car" depart="1584.10" departLane="best" departSpeed="max">
        <route edges="3137 3398 -3514 -2496 -412 422 703 735 805 1951" />
    </vehicle>
    <vehicle id="car2264" type="car" depart="1584.80" departLane="best" departSpeed="max">
        <route edges="3248 -3402 -1485 -928 934 -1942 -1612 -1472 2777 2779 3129" />
    </vehicle>
    <vehicle id="car2265" type="car" depart="1585.50" departLane="best" departSpeed="max">
        <route edges="-3546 -3018 -2745 -2506 -2373 -552 -307 -290 436 793 -807 -426 412 2496 -3919 3927 3971" />
    </vehicle>
    <vehicle id="truck151" type="truck_truck" depart="1585.50" departLane="best" departSpeed="max">
        <route edges="-2367 -552 -307 -290 436 1468 1502 -1485 -928 934 -1942 -1612 -1607" />
    </vehicle>
    <vehicle id="moto151" type="moto_motorcycle" depart="1585.50" departLane="best" departSpeed="max">
        <route edges="-4533 -3986 -3934 -1230 -984 -28 -22 -5 7 411 1468 1502 2993" />
    </vehicle>
    <vehicle id="car2266" type="car" depart="1586.20" departLane="best" departSpeed="max">
        <route edges="-2367 -552 -307 -290 436 1468 1502 -1485 -928 934 -1942 2619 2776 3657 4203 5847" />
    </vehicle>
    <vehicle id="car2267" type="car" depart="1586.90" departLane="best" departSpeed="max">
        <route edges="-5852 -3372 3366 3398 -3514 -2496 -299 154 279" />
    </vehicle>
    <vehicle id="car2268" type="car" depart="1587.60" departLane="best" departSpeed="max">
        <route edges="-735 719 807 -793 -436 290 307 552 2373 2510" />
    </vehicle>
    <vehicle id="car2269" type="car" depart="1588.30" departLane="best" departSpeed="max">
        <route edges="-5847 -4203 -3657 3675 4206 5016 5484" />
    </vehicle>
    <vehicle id="car2270" type="car" depart="1589.00" departLane="best" departSpeed="max">
        <route edges="-3129 -2779 -2725 -1111 -927 -701 703 718" />
    </vehicle>
    <vehicle id="car2271" type="car" depart="1589.70" departLane="best" departSpeed="max">
        <route edges="-22 -5 17 422 701 749 752 802 968 2731 2889 3960 -4204 -3675 -2776" />
    </vehicle>
    <vehicle id="car2272" type="car" depart="1590.40" departLane="best" departSpeed="max">
        <route edges="-4769 -3971 -3927 3919 -2496 -412 422 701 749 752 802 934 2882" />
    </vehicle>
    <vehicle id="car2273" type="car" depart="1591.10" departLane="best" departSpeed="max">
        <route edges="1488 -1454 -782 280 159 174 290 307 552 2373 2510 4892 -3532 -3008 -2745 -2506" />
    </vehicle>
    <vehicle id="car2274" type="car" depart="1591.80" departLane="best" departSpeed="max">
        <route edges="3655 3946 -3910 -3657 -2776 -2619 -1612 -1472 -1105 -927 -701 -422 -17 5 22 28 984 1230 3934 3982 5608" />
    </vehicle>
    <vehicle id="car2275" type="car" depart="1592.50" departLane="best" departSpeed="max">
        <route edges="4769 -4523 3919 -2496 -412 -17 5 22 28 984 1230 3934" />
    </vehicle>
    <vehicle id="bus91" type="bus_bus" depart="1592.50" departLane="best" departSpeed="max">
        <route edges="-5615 -5352 -4892 -2510 -2373 2367 -1504 1502 -1485 -928 934 -1942 2619 -2751 -1610" />
    </vehicle>
    <vehicle id="car2276" type="car" depart="1593.20" departLane="best" departSpeed="max">
        <route edges="-1095 1111 3137 -3366 -3128" />
    </vehicle>
    <vehicle id="car2277" type="car" depart="1593.90" departLane="best" departSpeed="max">
        <route edges="-4772 -4523 3919 -2496 -412 426 807 -793 -436 290 307 552 2373 2506 2745 3008 3532" />
    </vehicle>
    <vehicle id="car2278" type="car" depart="1594.60" departLane="best" departSpeed="max">
        <route edges="-3402 -1502 -1468 -411 -7 5 22 28 984 1230 3934 3986" />
    </vehicle>
    <vehicle id="car2279" type="car" depart="1595.30" departLane="best" departSpeed="max">
        <route edges="-40 -22 -280 782 1454 1725 3508" />
    </vehicle>
    <vehicle id="car2280" type="car" depart="1596.00" departLane="best" departSpeed="max">
        <route edges="4785 -5345 -3982 -3934 -1230 -984 -28 -22 -5 17 422 701 927 1095 1607 1610 2751 2776 3657 4203 -4647 4651 -5459" />
    </vehicle>
    <vehicle id="truck152" type="truck_truck" depart="1596.00" departLane="best" departSpeed="max">
        <route edges="-2496 -412 426 807 -793 -436 290 307 552 2373 2510 4892 5352 5615" />
    </vehicle>
    <vehicle id="moto152" type="moto_motorcycle" depart="1596.00" departLane="best" departSpeed="max">
        <route edges="307 552 2367 -3404 -3248 -2483 2731 2889 3960 -4204 -3675 3655 4646 5001 5721" />
    </vehicle>
    <vehicle id="car2281" type="car" depart="1596.70" departLane="best" departSpeed="max">
        <route edges="5611 -3538 -3008 -2745 -2506 -2373 2367 -1504 1502 -1485 1951" />
    </vehicle>
    <vehicle id="car2282" type="car" depart="1597.40" departLane="best" departSpeed="max">
        <route edges="-2506 -2373 -552 -307 -290 -174 -159 22 30 -1222" />
    </vehicle>
    <vehicle id="car2283" type="car" depart="1598.10" departLane="best" departSpeed="max">
        <route edges="927 1095 1607 1612 1942 -934 928 1485 -1502 1504" />
    </vehicle>
    <vehicle id="car2284" type="car" depart="1598.80" departLane="best" departSpeed="max">
        <route edges="-4659 -3953 -3946 -3655 -2776 -2619 -1612 -1607 -1095 1111 3137" />
    </vehicle>
    <vehicle id="car2285" type="car" depart="1599.50" departLane="best" departSpeed="max">
        <route edges="3657 3910 -3946 -3655 -2776 -2619 1942 -934" />
    </vehicle>
    <vehicle id="car2286" type="car" depart="1600.20" departLane="best" departSpeed="max">
        <route edges="3971 4769 -4523 3919 -2496 -412 426 807 -793 -436 290 307 558" />
    </vehicle>
    <vehicle id="car2287" type="car" depart="1600.90" departLane="best" departSpeed="max">
        <route edges="-3546 -3018 -2745 -2506 -2373 -552 -307 -290 436 -411 -7 17 426" />
    </vehicle>
    <vehicle id="car2288" type="car" depart="1601.60" departLane="best" departSpeed="max">
        <route edges="-4775 -3892 -3512 -1725 -1454 -782 280 159 -144 -7" />
    </vehicle>
    <vehicle id="car2289" type="car" depart="1602.30" departLane="best" departSpeed="max">
        <route edges="-4772 -4523 3919 -2496 -412 -17 5 22 28 984 1230" />
    </vehicle>
    <vehicle id="car2290" type="car" depart="1603.00" departLane="best" departSpeed="max">
        <route edges="-5723 -5001 -4646 -3655 -2776 -2751 -3129 3128 3366 3398 -3514 -3919 3927 3971" />
    </vehicle>
    <vehicle id="car2291" type="car" depart="1603.70" departLane="best" departSpeed="max">
        <route edges="-5488 -5016 -4206 -3675 3657 3910 -3946 -3655" />
    </vehicle>
    <vehicle id="car2292" type="car" depart="1604.40" departLane="best" departSpeed="max">
        <route edges="-4772 -4523 3919 3514 -3398 -3366 -3128 3129 2751 2776 3657 4203 5847" />
    </vehicle>
    <vehicle id="car2293" type="car" depart="1605.10" departLane="best" departSpeed="max">
        <route edges="3910 -3946 -3655 -2776 -2751 -3129 3128 3366 -3137" />
    </vehicle>
    <vehicle id="car2294" type="car" depart="1605.80" departLane="best" departSpeed="max">
        <route edges="984 1230 3934 3980" />
    </vehicle>
    <vehicle id="car2295" type="car" depart="1606.50" departLane="best" departSpeed="max">
        <route edges="-2993 -1502 -1468 -411 -7 3 154 279 1733 -2261" />
    </vehicle>
    <vehicle id="truck153" type="truck_truck" depart="1606.50" departLane="best" departSpeed="max">
        <route edges="-4644 -1504 -1468" />
    </vehicle>
    <vehicle id="moto153" type="moto_motorcycle" depart="1606.50" departLane="best" departSpeed="max">
        <route edges="-5493 -3392 -3128 3129 -1610 1612 1942 -934 928 1485 -1502 1504 4644" />
    </vehicle>
    <vehicle id="car2296" type="car" depart="1607.20" departLane="best" departSpeed="max">
        <route edges="-1449 -152 -3 7 411 1468 1504 4644" />
    </vehicle>
    <vehicle id="car2297" type="car" depart="1607.90" departLane="best" departSpeed="max">
        <route edges="-5493 -3392 -3128 3129 -1610 1612 1942 -934 928 1951" />
    </vehicle>
    <vehicle id="car2298" type="car" depart="1608.60" departLane="best" departSpeed="max">
        <route edges="934 -1942 -1612 -1607 -1095 1111 3137 3398 -3514 -2496" />
    </vehicle>
    <vehicle id="car2299" type="car" depart="1609.30" departLane="best" departSpeed="max">
        <route edges="1230 -2500 -2264 -1733 -279 -154 -3 17 422 701 927 1095 1607" />
    </vehicle>
    <vehicle id="car2300" type="car" depart="1610.00" departLane="best" departSpeed="max">
        <route edges="-5484 -5016 -4206 -3675 -2776 -2751 -3129 3128 3366 3398 -3514 -3919 3927 3969 5224" />
    </vehicle>
    <vehicle id="bus92" type="bus_bus" depart="1610.00" departLane="best" departSpeed="max">
        <route edges="-3248 -1951 -805 -735 -703 -422 -17 5 22 28 984 1230 3934 3982 5608" />
    </vehicle>
    <vehicle id="car2301" type="car" depart="1610.70" departLane="best" departSpeed="max">
        <route edges="-793 -436 -174 -159 -280 782 1454 1725" />
    </vehicle>
    <vehicle id="car2302" type="car" depart="1611.40" departLane="best" departSpeed="max">
        <route edges="-3137 -1111 -927 -701 703 735 805 1485 2993" />
    </vehicle>
    <vehicle id="car2303" type="car" depart="1612.10" departLane="best" departSpeed="max">
        <route edges="-5723 -5001 -4646 -3655 3675 4204 -3960 -2889 -2731 2483 3248 3404 -2367 2373" />
    </vehicle>
    <vehicle id="car2304" type="car" depart="1612.80" departLane="best" departSpeed="max">
        <route edges="-793 -436 290 307 552 2373 2506 2745 3008 3532" />
    </vehicle>
    <vehicle id="car2305" type="car" depart="1613.50" departLane="best" departSpeed="max">
        <route edges="-558 -307 -290 436 -411 -7 3 154" />
    </vehicle>
    <vehicle id="car2306" type="car" depart="1614.20" departLane="best" departSpeed="max">
        <route edges="-5723 -5001 -4646 -3655 -2776 -2619 -1612 -1472 -1105 -927 -701 -422 -17 5 22 30 -1222 -984" />
    </vehicle>
    <vehicle id="car2307" type="car" depart="1614.90" departLane="best" departSpeed="max">
        <route edges="802 928 -805 -735 -703 -422 -17 5 -280 782 1454 1725 3508" />
    </vehicle>
    <vehicle id="car2308" type="car" depart="1615.60" departLane="best" departSpeed="max">
        <route edges="2264 2500 -1230 -984 -28 40 -279 -154 299 2496 3514 -3398 -3366 -3128 -2779" />
    </vehicle>
    <vehicle id="car2309" type="car" depart="1616.30" departLane="best" departSpeed="max">
        <route edges="-5493 -3392 -3128 -2779 -2725 -1111 -927 -701 -422 412" />
    </vehicle>
    <vehicle id="car2310" type="car" depart="1617.00" departLane="best" departSpeed="max">
        <route edges="-2993 -1485 -928 934 -1942 2619 2776 3657 4203 -4647 4651" />
    </vehicle>
    <vehicle id="truck154" type="truck_truck" depart="1617.00" departLane="best" departSpeed="max">
        <route edges="-4892 -2510 -2373 -552 -307 -290 436 793 -807 -426 412 2496 -3919 3927" />
    </vehicle>
    <vehicle id="moto154" type="moto_motorcycle" depart="1617.00" departLane="best" departSpeed="max">
        <route edges="412 -299 -3 7 411 -436 290 307" />
    </vehicle>
    <vehicle id="car2311" type="car" depart="1617.70" departLane="best" departSpeed="max">
        <route edges="3128 3366 -3137 -1111 1095 1607 1612 2619" />
    </vehicle>
    <vehicle id="car2312" type="car" depart="1618.40" departLane="best" departSpeed="max">
        <route edges="-2367 -552 -307 -290 -174 -159 22 28 984 1230 3934 3982 5608" />
    </vehicle>
    <vehicle id="car2313" type="car" depart="1619.10" departLane="best" departSpeed="max">
        <route edges="-2500 -2264 -1733 -279 280 159 174 290 307 552 2373 2506 2745" />
    </vehicle>
    <vehicle id="car2314" type="car" depart="1619.80" departLane="best" departSpeed="max">
        <route edges="2777 -2725 -1111 -927 -701 703 719" />
    </vehicle>
    <vehicle id="car2315" type="car" depart="1620.50" departLane="best" departSpeed="max">
        <route edges="-2367 -552 -307 -290 436 793 -807 -426 412 2496 -3919 3927" />
    </vehicle>
    <vehicle id="car2316" type="car" depart="1621.20" departLane="best" departSpeed="max">
        <route edges="3398 -3514 -2496 -412 426 807 -793 -436 290 307 552 2373 2506 2745 3008 3538 -5611" />
    </vehicle>
    <vehicle id="car2317" type="car" depart="1621.90" departLane="best" departSpeed="max">
        <route edges="-17 7 411 1468 1502 -1485 -805 -796" />
    </vehicle>
    <vehicle id="car2318" type="car" depart="1622.60" departLane="best" departSpeed="max">
        <route edges="3128 3366 -3137 -1111 -927 749 752 802 968 2731" />
    </vehicle>
    <vehicle id="car2319" type="car" depart="1623.30" departLane="best" departSpeed="max">
        <route edges="-5608 -3982 -3934 -1230 -984 -28 -22 -5 17 422 701 749 752 802 968 2731" />
    </vehicle>
    <vehicle id="car2320" type="car" depart="1624.00" departLane="best" departSpeed="max">
        <route edges="2745 3008 3532 -4892 -2510 -2373 -552 -307 -290 436 793 -807 -426 422 701 927 1095 1607 1612" />
    </vehicle>
    <vehicle id="car2321" type="car" depart="1624.70" departLane="best" departSpeed="max">
        <route edges="719 -426 -17 5 22 40 3899 5228" />
    </vehicle>
    <vehicle id="car2322" type="car" depart="1625.40" departLane="best" departSpeed="max">
        <route edges="-3967 -3927 3919 -2496 -412 422 703 735 805 1951 3248 3404 -1504" />
    </vehicle>
    <vehicle id="car2323" type="car" depart="1626.10" departLane="best" departSpeed="max">
        <route edges="5005 5479 -5721 -5001 -4646 -3655 -2776 -2751 -3129 3128 3366 3398 -3514 -3919 4523 4772" />
    </vehicle>
    <vehicle id="car2324" type="car" depart="1626.80" departLane="best" departSpeed="max">
        <route edges="2619 -2751 -1610 1612 1942 -934 928 1485 3402" />
    </vehicle>
    <vehicle id="car2325" type="car" depart="1627.50" departLane="best" departSpeed="max">
        <route edges="-174 -144 411 1468 1504 -2367 2373 2506 2745" />
    </vehicle>
    <vehicle id="bus93" type="bus_bus" depart="1627.50" departLane="best" departSpeed="max">
        <route edges="3366 3398 -3514 -3919 4523 -4769 -3971 -3927" />
    </vehicle>
    <vehicle id="truck155" type="truck_truck" depart="1627.50" departLane="best" departSpeed="max">
        <route edges="1105 1472 1612 2619 2776 3655 4646 5001 5723" />
    </vehicle>
    <vehicle id="moto155" type="moto_motorcycle" depart="1627.50" departLane="best" departSpeed="max">
        <route edges="-3128 3129 -1610 1612 1942 -934 928 1485 -1502 1504 -2367 2373 2506 2745 3008 3538" />
    </vehicle>
    <vehicle id="car2326" type="car" depart="1628.20" departLane="best" departSpeed="max">
        <route edges="-305 -290 436 1468 1502 -1485 -928 934 -1942 -1612" />
    </vehicle>
    <vehicle id="car2327" type="car" depart="1628.90" departLane="best" departSpeed="max">
        <route edges="934 -1942 -1612 -1472 -1105 -927 -701 -422 -17 5 22 40 3899 5228 5239" />
    </vehicle>
    <vehicle id="car2328" type="car" depart="1629.60" departLane="best" departSpeed="max">
        <route edges="-968 928 1485 -1502 -1468 -436 -174 -159 -5" />
    </vehicle>
    <vehicle id="car2329" type="car" depart="1630.30" departLane="best" departSpeed="max">
        <route edges="3953 4647 -4203 -3657 -2776 -2619 -1612 -1472 -1105 -927 -701 -422 -17 5 22 40 1733 2264 -4781" />
    </vehicle>
    <vehicle id="car2330" type="car" depart="1631.00" departLane="best" departSpeed="max">
        <route edges="-299 154 279 -40 28 984 1230 3934 3982 5345 -4785" />
    </vehicle>
    <vehicle id="car2331" type="car" depart="1631.70" departLane="best" departSpeed="max">
        <route edges="-2777 -1105 -927 -701 -422 -17 3 152 1449 3883 -3508" />
    </vehicle>
    <vehicle id="car2332" type="car" depart="1632.40" departLane="best" departSpeed="max">
        <route edges="-735 -703 701 927 1095 1607 1610 -3129" />
    </vehicle>
    <vehicle id="car2333" type="car" depart="1633.10" departLane="best" departSpeed="max">
        <route edges="-5352 -4892 -2510 -2373 -552 -307 -290 -174 -159 -280 279 3899 5228 5239" />
    </vehicle>
    <vehicle id="car2334" type="car" depart="1633.80" departLane="best" departSpeed="max">
        <route edges="-3910 -3657 -2776 -2619 1942 -934 928 -805 -735 719 -426 422" />
    </vehicle>
    <vehicle id="car2335" type="car" depart="1634.50" departLane="best" departSpeed="max">
        <route edges="-5493 -3392 3366 3398 -3514 -2496 -299 154 279 3899 5228 5239" />
    </vehicle>
    <vehicle id="car2336" type="car" depart="1635.20" departLane="best" departSpeed="max">
        <route edges="3982 5345 -4785 4781 -2264 -1733 -279 -154 299 -412 426 807 -793" />
    </vehicle>
    <vehicle id="car2337" type="car" depart="1635.90" departLane="best" departSpeed="max">
        <route edges="-2496 -412 426 807 -793 1468 1504 -2367 -552 -307" />
    </vehicle>
    <vehicle id="car2338" type="car" depart="1636.60" departLane="best" departSpeed="max">
        <route edges="5352 5611 -3538 -3008 -2745 -2506 -2373 -552 -307 -290 436 793 -807 -426 412 2496 3514 -3398 -3137" />
    </vehicle>
    <vehicle id="car2339" type="car" depart="1637.30" departLane="best" departSpeed="max">
        <route edges="-558 -307 -290 436 1468 1502 -1485 -928 968" />
    </vehicle>
    <vehicle id="car2340" type="car" depart="1638.00" departLane="best" departSpeed="max">
        <route edges="3008 3532 -4892 -2510 -2373 -552 -307 -290 -174 -159 -280 279 -40" />
    </vehicle>
    <vehicle id="truck156" type="truck_truck" depart="1638.00" departLane="best" departSpeed="max">
        <route edges="-4644 -1504 -1468 -411 -7 17 422 703" />
    </vehicle>
    <vehicle id="moto156" type="moto_motorcycle" depart="1638.00" departLane="best" departSpeed="max">
        <route edges="-305 -290 436 793 -807 -426 412 2496 -3919 3927" />
    </vehicle>
    <vehicle id="car2341" type="car" depart="1638.70" departLane="best" departSpeed="max">
        <route edges="-5239 -5228 -3899 -40 28 984 1230 3934" />
    </vehicle>
    <vehicle id="car2342" type="car" depart="1639.40" departLane="best" departSpeed="max">
        <route edges="-3538 -3008 -2745 -2506 -2373 2367 -3404 -3248 -2483 2731 2889 3960 -4204 -3675 3657 3910 3953 4659" />
    </vehicle>
    <vehicle id="car2343" type="car" depart="1640.10" departLane="best" departSpeed="max">
        <route edges="-4644 -3404 -3248 -2483 2731 2889 3960 -4204 -3675 3657 3910 3953" />
    </vehicle>
    <vehicle id="car2344" type="car" depart="1640.80" departLane="best" departSpeed="max">
        <route edges="2882 -2731 2483 -1951 -805 -735 -703 -422 -17 5 22 40 -279" />
    </vehicle>
    <vehicle id="car2345" type="car" depart="1641.50" departLane="best" departSpeed="max">
        <route edges="-305 -290 436 -411 -7 3 152 1449 1488" />
    </vehicle>
    <vehicle id="car2346" type="car" depart="1642.20" departLane="best" departSpeed="max">
        <route edges="-3980 -3934 -1230 -984 -28 40 3899 -3890 -3512 3508 3888 3927 3971 4769" />
    </vehicle>
    <vehicle id="car2347" type="car" depart="1642.90" departLane="best" departSpeed="max">
        <route edges="-4772 -4523 3919 -2496 -412 -17 5 159 174 436" />
    </vehicle>
    <vehicle id="car2348" type="car" depart="1643.60" departLane="best" departSpeed="max">
        <route edges="-5488 -5016 -4206 4204 -3960 -2889 -2731 2483 3248 3404 -2367 -552 -307" />
    </vehicle>
    <vehicle id="car2349" type="car" depart="1644.30" departLane="best" departSpeed="max">
        <route edges="411 -436 -174 -159 -280 279 1733 2264 2500 -1230" />
    </vehicle>
    <vehicle id="car2350" type="car" depart="1645.00" departLane="best" departSpeed="max">
        <route edges="5228 -4775 -3892 -3512 -1725 -1454 -782 280 159 174 290 307 552 2373" />
    </vehicle>
    <vehicle id="bus94" type="bus_bus" depart="1645.00" departLane="best" departSpeed="max">
        <route edges="-3137 2725 2779 3128 3372 5852" />
    </vehicle>
    <vehicle id="car2351" type="car" depart="1645.70" departLane="best" departSpeed="max">
        <route edges="1610 2751 -2619 1942 -934 -802 -752 -718 735" />
    </vehicle>
    <vehicle id="car2352" type="car" depart="1646.40" departLane="best" departSpeed="max">
        <route edges="1612 1942 -934 928 -805 -735 -703 -422 -17 5 -280 -154" />
    </vehicle>
    <vehicle id="car2353" type="car" depart="1647.10" departLane="best" departSpeed="max">
        <route edges="5 22 28 984 1230 3934" />
    </vehicle>
    <vehicle id="car2354" type="car" depart="1647.80" departLane="best" departSpeed="max">
        <route edges="718 -749 -701 -422 -17 5 159 174" />
    </vehicle>
    <vehicle id="car2355" type="car" depart="1648.50" departLane="best" departSpeed="max">
        <route edges="5 -280 -154 299 2496 3514 -3398 -3366 3392 5493" />
    </vehicle>
    <vehicle id="truck157" type="truck_truck" depart="1648.50" departLane="best" departSpeed="max">
        <route edges="-1230 -984 -28 40 -279 -154 299 2496 3514 -3398 -3366" />
    </vehicle>
    <vehicle id="moto157" type="moto_motorcycle" depart="1648.50" departLane="best" departSpeed="max">
        <route edges="-2993 -1502 -1468 -411 -7 3 152 1449 3883 -3508 3512 3892 4775" />
    </vehicle>
    <vehicle id="car2356" type="car" depart="1649.20" departLane="best" departSpeed="max">
        <route edges="-426 422 701 927 1095 1607 1610 2751 2776 3657 4203 -4647" />
    </vehicle>
    <vehicle id="car2357" type="car" depart="1649.90" departLane="best" departSpeed="max">
        <route edges="-2725 3137 3398 -3514 -3919 3927 3967" />
    </vehicle>
    <vehicle id="car2358" type="car" depart="1650.60" departLane="best" departSpeed="max">
        <route edges="-4772 -4523 3919 -2496 -412 -17 5" />
    </vehicle>
    <vehicle id="car2359" type="car" depart="1651.30" departLane="best" departSpeed="max">
        <route edges="28 984 1222 -30 -22 -5 17 422 701 927 1095 1607 1610 2751 2776 3655 3946 3953 4659" />
    </vehicle>
    <vehicle id="car2360" type="car" depart="1652.00" departLane="best" departSpeed="max">
        <route edges="-718 719 -426 412 2496 -3919 -3888 -3883" />
    </vehicle>
    <vehicle id="car2361" type="car" depart="1652.70" departLane="best" departSpeed="max">
        <route edges="-436 -174 -159 -5 17 412" />
    </vehicle>
    <vehicle id="car2362" type="car" depart="1653.40" departLane="best" departSpeed="max">
        <route edges="159 174 436 1468 1504 -3404 -3248 -2483 2731 2889 3960 -4204 4206 5016 5484" />
    </vehicle>
    <vehicle id="car2363" type="car" depart="1654.10" departLane="best" departSpeed="max">
        <route edges="-1230 -984 -28 -22 -5 17 422 701 927 1105 2777 -2725" />
    </vehicle>
    <vehicle id="car2364" type="car" depart="1654.80" departLane="best" departSpeed="max">
        <route edges="-2745 -2506 -2373 2367" />
    </vehicle>
    <vehicle id="car2365" type="car" depart="1655.50" departLane="best" departSpeed="max">
        <route edges="-3540 -3018 3008 3532 -4892" />
    </vehicle>
    <vehicle id="car2366" type="car" depart="1656.20" departLane="best" departSpeed="max">
        <route edges="-3398 -3137 -1111 1095 1607 -1472" />
    </vehicle>
    <vehicle id="car2367" type="car" depart="1656.90" departLane="best" departSpeed="max">
        <route edges="-2510 -2373 -552 -307 -290 436 793 -807 -426 412 2496 3514 -3398 -3366 3372 5852" />
    </vehicle>
    <vehicle id="car2368" type="car" depart="1657.60" departLane="best" departSpeed="max">
        <route edges="1472 1612 2619 2776 3675 4206 5016 5488" />
    </vehicle>
    <vehicle id="car2369" type="car" depart="1658.30" departLane="best" departSpeed="max">
        <route edges="701 749 -718 -703 -422 -17 5 22 28 984 1230 3934" />
    </vehicle>
    <vehicle id="car2370" type="car" depart="1659.00" departLane="best" departSpeed="max">
        <route edges="2367 -1504 -1468 -411 -7 5 22 30 -1222 -984 -28" />
    </vehicle>
    <vehicle id="truck158" type="truck_truck" depart="1659.00" departLane="best" departSpeed="max">
        <route edges="-5493 -3392 -3128 3129 -1610 1612 1942 2882 2889 3960" />
    </vehicle>
    <vehicle id="moto158" type="moto_motorcycle" depart="1659.00" departLane="best" departSpeed="max">
        <route edges="-802 -752 -749 927 1095 1607 1610 2751" />
    </vehicle>
    <vehicle id="car2371" type="car" depart="1659.70" departLane="best" departSpeed="max">
        <route edges="1472 1612 1942 -934 928 1485 -1502 1504 -2367 2373 2510 4892 5352 5615" />
    </vehicle>
    <vehicle id="car2372" type="car" depart="1660.40" departLane="best" departSpeed="max">
        <route edges="-5852 -3372 3366 -3137 -1111 -927 749 752" />
    </vehicle>
    <vehicle id="car2373" type="car" depart="1661.10" departLane="best" departSpeed="max">
        <route edges="4646 5005 5459 -4651 4647 -4203 -3657 3675 4204" />
    </vehicle>
    <vehicle id="car2374" type="car" depart="1661.80" departLane="best" departSpeed="max">
        <route edges="-3890 -3512 3508 3888 3919 3514 -3398 -3137 2725" />
    </vehicle>
    <vehicle id="car2375" type="car" depart="1662.50" departLane="best" departSpeed="max">
        <route edges="5005 5479 -5721 -5001 -4646 -3655 -2776 -2619 -1612 -1472 -1105 -927 -701 -422 -17 5 22 40 3899 5228 -4775" />
    </vehicle>
    <vehicle id="bus95" type="bus_bus" depart="1662.50" departLane="best" departSpeed="max">
        <route edges="-718 719 807 -793 1468 1504 4644" />
    </vehicle>
    <vehicle id="car2376" type="car" depart="1663.20" departLane="best" departSpeed="max">
        <route edges="-5228 -3899 -40 -22 159 174 290 307 552 2373 2510 4892 5352 5615" />
    </vehicle>
    <vehicle id="car2377" type="car" depart="1663.90" departLane="best" departSpeed="max">
        <route edges="3008 3532 -4892 -2510 -2373 -552 -307 -290 436 793 -807 -719 -703" />
    </vehicle>
    <vehicle id="car2378" type="car" depart="1664.60" departLane="best" departSpeed="max">
        <route edges="-426 -17 5 22 30 2261 -1733" />
    </vehicle>
    <vehicle id="car2379" type="car" depart="1665.30" departLane="best" departSpeed="max">
        <route edges="718 752 802 934 -1942 2619 2776 3657 4203 -4647 4651 -5459 -5005 -4646" />
    </vehicle>
    <vehicle id="car2380" type="car" depart="1666.00" departLane="best" departSpeed="max">
        <route edges="-5239 -5228 -3899 -279 280" />
    </vehicle>
    <vehicle id="car2381" type="car" depart="1666.70" departLane="best" departSpeed="max">
        <route edges="5228 -4775 -3892 -3512 3508 3888 3919 3514 -3398 -3366 -3128 3129 2751 2776 3657" />
    </vehicle>
    <vehicle id="car2382" type="car" depart="1667.40" departLane="best" departSpeed="max">
        <route edges="-3137 -1111 -927 -701 -422 -17 3 154 280" />
    </vehicle>
    <vehicle id="car2383" type="car" depart="1668.10" departLane="best" departSpeed="max">
        <route edges="-2993 -1502 -1468 -411 -7 3 154 279 1733 2264 -4781 4785" />
    </vehicle>
    <vehicle id="car2384" type="car" depart="1668.80" departLane="best" departSpeed="max">
        <route edges="-3540 -3018 -2745 -2506 -2373 2367 -3404 -3248 -2483 2731 2889 3960 -4204 -3675 3657 3910 3953" />
    </vehicle>
    <vehicle id="car2385" type="car" depart="1669.50" departLane="best" departSpeed="max">
        <route edges="4785 -5345 -3982 -3934 -1230 -984 -28 -22 -5 7 411 1468 1504 4644" />
    </vehicle>
    <vehicle id="truck159" type="truck_truck" depart="1669.50" departLane="best" departSpeed="max">
        <route edges="-5723 -5001 -4646 -3655 -2776 -2619 -1612 -1607 -1095" />
    </vehicle>
    <vehicle id="moto159" type="moto_motorcycle" depart="1669.50" departLane="best" departSpeed="max">
        <route edges="-5479 -5005 -4646 -3655 -2776 -2619 1942 -934 -802 796" />
    </vehicle>
    <vehicle id="car2386" type="car" depart="1670.20" departLane="best" departSpeed="max">
        <route edges="-2745 -2506 -2373 -552 -307 -290 -174 -159 -280 279 1733 -2261" />
    </vehicle>
    <vehicle id="car2387" type="car" depart="1670.90" departLane="best" departSpeed="max">
        <route edges="-3 17 422 701 927 1095 1607 1610 2751 2776 3655 3946" />
    </vehicle>
    <vehicle id="car2388" type="car" depart="1671.60" departLane="best" departSpeed="max">
        <route edges="5352 5611 -3538 -3008 -2745 -2506 -2373 -552 -307 -290 436 793 -807 -426 412 2496 -3919 3927 3971" />
    </vehicle>
    <vehicle id="car2389" type="car" depart="1672.30" departLane="best" departSpeed="max">
        <route edges="-3927 3919 -2496 -412 422" />
    </vehicle>
    <vehicle id="car2390" type="car" depart="1673.00" departLane="best" departSpeed="max">
        <route edges="4769 -4523 3919 3514" />
    </vehicle>
    <vehicle id="car2391" type="car" depart="1673.70" departLane="best" departSpeed="max">
        <route edges="-5608 -3982 -3934 -1230 -984 -28 40 -279 -154 299 2496 3514 -3398 -3366 3372 5852" />
    </vehicle>
    <vehicle id="car2392" type="car" depart="1674.40" departLane="best" departSpeed="max">
        <route edges="-5493 -3392 -3128 3129 -1610 1612 1942 -934 928 1951" />
    </vehicle>
    <vehicle id="car2393" type="car" depart="1675.10" departLane="best" departSpeed="max">
        <route edges="3927 3971 4769 -4523 3919 3514 -3398 -3366 -3128 3129 2751 2776 3675 4206 5016" />
    </vehicle>
    <vehicle id="car2394" type="car" depart="1675.80" departLane="best" departSpeed="max">
        <route edges="3248 3404 -1504 -1468 -436 290 307" />
    </vehicle>
    <vehicle id="car2395" type="car" depart="1676.50" departLane="best" departSpeed="max">
        <route edges="-1105 -927 -701 703" />
    </vehicle>
    <vehicle id="car2396" type="car" depart="1677.20" departLane="best" departSpeed="max">
        <route edges="3655 3946 -3910 -3657 -2776 -2619 -1612 -1472 2777 2779" />
    </vehicle>
    <vehicle id="car2397" type="car" depart="1677.90" departLane="best" departSpeed="max">
        <route edges="-4647 -3953 -3946 -3655 -2776 -2619 -1612 -1472 -1105 -927 -701 -422 -17 5 22 28 984 1230 3934 3986" />
    </vehicle>
    <vehicle id="car2398" type="car" depart="1678.60" departLane="best" departSpeed="max">
        <route edges="-4892 -2510 -2373 -552 -307 -290 436 -411 -7 3 152 1449 3883 3888 3919" />
    </vehicle>
    <vehicle id="car2399" type="car" depart="1679.30" departLane="best" departSpeed="max">
        <route edges="719 807 -793 -436 290 307 552 2373 2510 4892 -3532 -3008 -2745 -2506" />
    </vehicle>
    <vehicle id="car2400" type="car" depart="1680.00" departLane="best" departSpeed="max">
        <route edges="-5615 -5352 -4892 -2510 -2373 -552 -307 -290 436 793 -807 -719 735" />
    </vehicle>
    <vehicle id="bus96" type="bus_bus" depart="1680.00" departLane="best" departSpeed="max">
        <route edges="4775 -5228 -3890 -3512 3508 3888 3927 3971 4769 -4523" />
    </vehicle>
    <vehicle id="truck160" type="truck_truck" depart="1680.00" departLane="best" departSpeed="max">
        <route edges="-4772 -4523 3919 3514 -3398 -3366 -3128 3129 2751 2776 3655 3946" />
    </vehicle>
    <vehicle id="moto160" type="moto_motorcycle" depart="1680.00" departLane="best" departSpeed="max">
        <route edges="-3980 -3934 -1230 -984 -28 -22 -5 7 411 1468 1502 3402 3404" />
    </vehicle>
    <vehicle id="car2401" type="car" depart="1680.70" departLane="best" departSpeed="max">
        <route edges="3 152 1449 3883 3888 3927 3967" />
    </vehicle>
    <vehicle id="car2402" type="car" depart="1681.40" departLane="best" departSpeed="max">
        <route edges="-3129 -2779 -2725 -1111 -927 -701 -422 -17 5 -280 -154" />
    </vehicle>
    <vehicle id="car2403" type="car" depart="1682.10" departLane="best" departSpeed="max">
        <route edges="-4772 -4523 3919 3514 -3398 -3366 -3128 3129 2751 2776 3655 3946 -3910 -3657" />
    </vehicle>
    <vehicle id="car2404" type="car" depart="1682.80" departLane="best" departSpeed="max">
        <route edges="1942 -934 928 1485 -1502 1504 -2367 2373 2510 4892 5352 5615" />
    </vehicle>
    <vehicle id="car2405" type="car" depart="1683.50" departLane="best" departSpeed="max">
        <route edges="-984 -28 -22 -5 17 422 701 927 1095 1607 1612 1942 -934" />
    </vehicle>
    <vehicle id="car2406" type="car" depart="1684.20" departLane="best" departSpeed="max">
        <route edges="-3398 -3137 -1111 -927 -701 -422 -17 7 411 1468 1504 4644" />
    </vehicle>
    <vehicle id="car2407" type="car" depart="1684.90" departLane="best" departSpeed="max">
        <route edges="-735 -703 -422 -17 5 22 28" />
    </vehicle>
    <vehicle id="car2408" type="car" depart="1685.60" departLane="best" departSpeed="max">
        <route edges="-1942 -1612 -1472 -1105 -927 -701 -422 426 807 -793 -436 290 307" />
    </vehicle>
    <vehicle id="car2409" type="car" depart="1686.30" departLane="best" departSpeed="max">
        <route edges="-3980 -3934 -1230 -984 -28 -22 159 174 290 305" />
    </vehicle>
    <vehicle id="car2410" type="car" depart="1687.00" departLane="best" departSpeed="max">
        <route edges="3892 4775 -5228 -3899 -40 -22 159 174 290 307 552 2373" />
    </vehicle>
    <vehicle id="car2411" type="car" depart="1687.70" departLane="best" departSpeed="max">
        <route edges="-1725 -1488 3883 3888 3927 3969 5224" />
    </vehicle>
    <vehicle id="car2412" type="car" depart="1688.40" departLane="best" departSpeed="max">
        <route edges="3512 3890 -3899 -40 28 984 1230 3934 3980" />
    </vehicle>
    <vehicle id="car2413" type="car" depart="1689.10" departLane="best" departSpeed="max">
        <route edges="-5484 -5016 -4206 -3675 -2776 -2619 -1612 -1472 -1105 -927 -701 -422 -17 5 22 28 984 1230 3934 3982" />
    </vehicle>
    <vehicle id="car2414" type="car" depart="1689.80" departLane="best" departSpeed="max">
        <route edges="412 2496 3514 -3398 -3366 -3128" />
    </vehicle>
    <vehicle id="car2415" type="car" depart="1690.50" departLane="best" departSpeed="max">
        <route edges="-7 17 422 701 927 1095 1607 1610 2751 2776 3657 4203 5847" />
    </vehicle>
    <vehicle id="truck161" type="truck_truck" depart="1690.50" departLane="best" departSpeed="max">
        <route edges="-3899 -40 -22 -5 17 422 701 927 1095 1607 1610 2751 2776 3657 3910 -3946 -3655" />
    </vehicle>
    <vehicle id="moto161" type="moto_motorcycle" depart="1690.50" departLane="best" departSpeed="max">
        <route edges="-5239 -5228 -3899 -40 -22 -5 17 422 703 719" />
    </vehicle>
    <vehicle id="car2416" type="car" depart="1691.20" departLane="best" departSpeed="max">
        <route edges="1468 1504 -2367 2373 2506 2745" />
    </vehicle>
    <vehicle id="car2417" type="car" depart="1691.90" departLane="best" departSpeed="max">
        <route edges="5 -280 -154 -3 17 422 701 927 1105 1472 -1607" />
    </vehicle>
    <vehicle id="car2418" type="car" depart="1692.60" departLane="best" departSpeed="max">
        <route edges="-307 -290 436 1468 1502 -1485 -928 934 -1942 -1612" />
    </vehicle>
    <vehicle id="car2419" type="car" depart="1693.30" departLane="best" departSpeed="max">
        <route edges="-3980 -3934 -1230 -984 -28 40 3899 -3890 -3512 3508 3888 3927 3969 5224" />
    </vehicle>
    <vehicle id="car2420" type="car" depart="1694.00" departLane="best" departSpeed="max">
        <route edges="-5484 -5016 -4206 4204 -3960 -2889 -2882 -934 928 1485 -1502 1504 -3404" />
    </vehicle>
    <vehicle id="car2421" type="car" depart="1694.70" departLane="best" departSpeed="max">
        <route edges="-719 735 805 -928 934 -1942 2619 2776 3655 4646 5005 5459" />
    </vehicle>
    <vehicle id="car2422" type="car" depart="1695.40" departLane="best" departSpeed="max">
        <route edges="3402 -3248 -2483 2731 2889 3960 -4204 -3675 3657 4203 -4647 -3953" />
    </vehicle>
    <vehicle id="car2423" type="car" depart="1696.10" departLane="best" departSpeed="max">
        <route edges="3532 -4892 -2510 -2373 -552 -307 -290 436 -411 -7 17 426 807" />
    </vehicle>
    <vehicle id="car2424" type="car" depart="1696.80" departLane="best" departSpeed="max">
        <route edges="1610 2751 -2619 1942 -934 928 -805 -735 -703" />
    </vehicle>
    <vehicle id="car2425" type="car" depart="1697.50" departLane="best" departSpeed="max">
        <route edges="796 805 1951 3248 3404 -2367 2373 2506 2745 3008 3532" />
    </vehicle>
    <vehicle id="bus97" type="bus_bus" depart="1697.50" departLane="best" departSpeed="max">
        <route edges="-558 -307 -290 436 1468 1502 -1485 -928 934 -1942 2619 2776 3655 4646 5001 5723" />
    </vehicle>
    <vehicle id="car2426" type="car" depart="1698.20" departLane="best" departSpeed="max">
        <route edges="-2993 3402 -3248 -2483 2731 2889 3960 -4204 4206 5016 5488" />
    </vehicle>
    <vehicle id="car2427" type="car" depart="1698.90" departLane="best" departSpeed="max">
        <route edges="-280 -154 -3 7 411 1468 1504 -2367 2373 2510 4892 -3532 -3008" />
    </vehicle>
    <vehicle id="car2428" type="car" depart="1699.60" departLane="best" departSpeed="max">
        <route edges="-5224 -3969 -3927 3919 3514 -3398 -3366 -3128 3129 2751 2776 3675 4204" />
    </vehicle>
    <vehicle id="car2429" type="car" depart="1700.30" departLane="best" departSpeed="max">
        <route edges="-5847 -4203 -3657 -2776 -2619 -1612 -1472 -1105 -927 -701 -422 -17 5 22" />
    </vehicle>
    <vehicle id="car2430" type="car" depart="1701.00" departLane="best" departSpeed="max">
        <route edges="-2731 -968 934 2882 2889 3960 -4204 4206 5016 5488" />
    </vehicle>
    <vehicle id="truck162" type="truck_truck" depart="1701.00" departLane="best" departSpeed="max">
        <route edges="1230 -2500 -2264 -1733 -279 280 159 174 290 307 552 2373 2506" />
    </vehicle>
    <vehicle id="moto162" type="moto_motorcycle" depart="1701.00" departLane="best" departSpeed="max">
        <route edges="-4772 -4523 3919 3514 -3398 -3137 2725 -2777 -1105" />
    </vehicle>
    <vehicle id="car2431" type="car" depart="1701.70" departLane="best" departSpeed="max">
        <route edges="-805 -796 802 934 -1942 2619 2776 3655 4646 5005" />
    </vehicle>
    <vehicle id="car2432" type="car" depart="1702.40" departLane="best" departSpeed="max">
        <route edges="-1111 1105 2777 -2725 3137 3398 -3514" />
    </vehicle>
    <vehicle id="car2433" type="car" depart="1703.10" departLane="best" departSpeed="max">
        <route edges="-2506 -2373 -552 -307 -290 436 793 -807 -426 412 2496 -3919 3927 3967" />
    </vehicle>
    <vehicle id="car2434" type="car" depart="1703.80" departLane="best" departSpeed="max">
        <route edges="426 -719 718 -749 927 1095 1607" />
    </vehicle>
    <vehicle id="car2435" type="car" depart="1704.50" departLane="best" departSpeed="max">
        <route edges="3512 3890 -3899 -279 -154 -3 5" />
    </vehicle>
    <vehicle id="car2436" type="car" depart="1705.20" departLane="best" departSpeed="max">
        <route edges="1222 -30 -22 159 174 290 307 552 2373 2506 2745 3008" />
    </vehicle>
    <vehicle id="car2437" type="car" depart="1705.90" departLane="best" departSpeed="max">
        <route edges="-5016 -4206 -3675 -2776 -2751 -3129 3128 3372 5852" />
    </vehicle>
    <vehicle id="car2438" type="car" depart="1706.60" departLane="best" departSpeed="max">
        <route edges="-805 -735 -703 -422 -17 5 -280 782 -972 -152" />
    </vehicle>
    <vehicle id="car2439" type="car" depart="1707.30" departLane="best" departSpeed="max">
        <route edges="-3137 -1111 -927 -701 -422 426 807 -793 -436 290" />
    </vehicle>
    <vehicle id="car2440" type="car" depart="1708.00" departLane="best" departSpeed="max">
        <route edges="701 749 -718 -703 -422 -17 5 22 40 3899" />
    </vehicle>
    <vehicle id="car2441" type="car" depart="1708.70" departLane="best" departSpeed="max">
        <route edges="3129 -1610 1612 1942 -934 -802" />
    </vehicle>
    <vehicle id="car2442" type="car" depart="1709.40" departLane="best" departSpeed="max">
        <route edges="-1105 -927 -701 -422 -17 5 -280 279 -40" />
    </vehicle>
    <vehicle id="car2443" type="car" depart="1710.10" departLane="best" departSpeed="max">
        <route edges="-2619 1942 2882 -2731 -968" />
    </vehicle>
    <vehicle id="car2444" type="car" depart="1710.80" departLane="best" departSpeed="max">
        <route edges="-3540 -3018 -2745 -2506 2510 4892" />
    </vehicle>
    <vehicle id="car2445" type="car" depart="1711.50" departLane="best" departSpeed="max">
        <route edges="1485 -1502 -1468 -411 -7 3 154 279 3899 5228 -4775" />
    </vehicle>
    <vehicle id="truck163" type="truck_truck" depart="1711.50" departLane="best" departSpeed="max">
        <route edges="928 -805 -735 -703 701" />
    </vehicle>
    <vehicle id="moto163" type="moto_motorcycle" depart="1711.50" departLane="best" departSpeed="max">
        <route edges="-5345 -3982 -3934 -1230 -984 -28 -22 -5 17 422 701 927 1111 2725 2779 3128" />
    </vehicle>
    <vehicle id="car2446" type="car" depart="1712.20" departLane="best" departSpeed="max">
        <route edges="-3402 -1502 -1468 -411 -7 3 154 279 3899 5228" />
    </vehicle>
    <vehicle id="car2447" type="car" depart="1712.90" departLane="best" departSpeed="max">
        <route edges="17 422 701 749 752" />
    </vehicle>
    <vehicle id="car2448" type="car" depart="1713.60" departLane="best" departSpeed="max">
        <route edges="-5488 -5016 -4206 -3675 -2776 -2619 -1612 -1472 -1105 -927 -701 -422 -17 5 22 40 3899 -3890 -3512" />
    </vehicle>
    <vehicle id="car2449" type="car" depart="1714.30" departLane="best" departSpeed="max">
        <route edges="144 174 290 307 552 2373 2506 2745 3008 3532 -4892" />
    </vehicle>
    <vehicle id="car2450" type="car" depart="1715.00" departLane="best" departSpeed="max">
        <route edges="-5239 -5228 -3899 -40 -22 -5 17 422 703 718 -749" />
    </vehicle>
    <vehicle id="bus98" type="bus_bus" depart="1715.00" departLane="best" departSpeed="max">
        <route edges="-3372 3366 -3137 -1111 -927 -701 703 719 -426" />
    </vehicle>
    <vehicle id="car2451" type="car" depart="1715.70" departLane="best" departSpeed="max">
        <route edges="3508 3888 4523 4772" />
    </vehicle>
    <vehicle id="car2452" type="car" depart="1716.40" departLane="best" departSpeed="max">
        <route edges="-159 -5 17 422 701 927 1095 1607 1610 2751 2776 3655 3946 3953 4659" />
    </vehicle>
    <vehicle id="car2453" type="car" depart="1717.10" departLane="best" departSpeed="max">
        <route edges="3248 3404 -1504 -1468 -411 -7 3 154 279" />
    </vehicle>
    <vehicle id="car2454" type="car" depart="1717.80" departLane="best" departSpeed="max">
        <route edges="-279 280 159 174 290 307 552 2373 2510 4892 5352 5615" />
    </vehicle>
    <vehicle id="car2455" type="car" depart="1718.50" departLane="best" departSpeed="max">
        <route edges="2506 2745 3018 3540" />
    </vehicle>
    <vehicle id="car2456" type="car" depart="1719.20" departLane="best" departSpeed="max">
        <route edges="-4204 -3675 -2776 -2751 -3129 3128 3366 3398 -3514 -3919 -3888" />
    </vehicle>
    <vehicle id="car2457" type="car" depart="1719.90" departLane="best" departSpeed="max">
        <route edges="3128 3366 -3137 -1111 -927 749 -718" />
    </vehicle>
    <vehicle id="car2458" type="car" depart="1720.60" departLane="best" departSpeed="max">
        <route edges="-2725 -1111 1095 1607 1610 2751 2776 3655 3946 3953 4659" />
    </vehicle>
    <vehicle id="car2459" type="car" depart="1721.30" departLane="best" departSpeed="max">
        <route edges="411 793 -807 -426 422 701 927 1111" />
    </vehicle>
    <vehicle id="car2460" type="car" depart="1722.00" departLane="best" departSpeed="max">
        <route edges="-3540 -3018 -2745 -2506 -2373 2367 -3404 -3248 -2483 2731" />
    </vehicle>
    <vehicle id="truck164" type="truck_truck" depart="1722.00" departLane="best" departSpeed="max">
        <route edges="-3980 -3934 -1230 -984 -28 -22 -5 17 422 703 735 805 1485 -1502" />
    </vehicle>
    <vehicle id="moto164" type="moto_motorcycle" depart="1722.00" departLane="best" departSpeed="max">
        <route edges="279 -40 28 984 1230 3934" />
    </vehicle>
    <vehicle id="car2461" type="car" depart="1722.70" departLane="best" departSpeed="max">
        <route edges="-5493 -3392 -3128 3129 -1610 1612 1942 -934 928 1485 -1502 1504 -2367 2373 2510 4892 5352 5611" />
    </vehicle>
    <vehicle id="car2462" type="car" depart="1723.40" departLane="best" departSpeed="max">
        <route edges="-2993 -1485 -928 934 -1942 2619 2776 3657 4203 5847" />
    </vehicle>
    <vehicle id="car2463" type="car" depart="1724.10" departLane="best" departSpeed="max">
        <route edges="-5484 -5016 -4206 -3675 -2776 -2619 -1612 -1472 -1105 -927 -701 -422 -17 3 152 1449" />
    </vehicle>
    <vehicle id="car2464" type="car" depart="1724.80" departLane="best" departSpeed="max">
        <route edges="-2993 -1502 1504 4644" />
    </vehicle>
    <vehicle id="car2465" type="car" depart="1725.50" departLane="best" departSpeed="max">
        <route edges="1095 1607 1612 1942 -934 -802 796" />
    </vehicle>
    <vehicle id="car2466" type="car" depart="1726.20" departLane="best" departSpeed="max">
        <route edges="-3512 3508 3888 3919 3514 -3398 -3366 -3128 3129 2751 2776 3675 4204 -3960 -2889" />
    </vehicle>
    <vehicle id="car2467" type="car" depart="1726.90" departLane="best" departSpeed="max">
        <route edges="-2993 -1485 -928 934 -1942 -1612 1610 -3129 3128 3392 5493" />
    </vehicle>
    <vehicle id="car2468" type="car" depart="1727.60" departLane="best" departSpeed="max">
        <route edges="-5484 -5016 -4206 4204 -3960 -2889 -2882 -934 928 1485 -1502 1504 -3404" />
    </vehicle>
    <vehicle id="car2469" type="car" depart="1728.30" departLane="best" departSpeed="max">
        <route edges="-4644 -1504 -1468 -411 -7 5 22 28 984 1230 3934 3982 5608" />
    </vehicle>
    <vehicle id="car2470" type="car" depart="1729.00" departLane="best" departSpeed="max">
        <route edges="-793 -411 -7 3 152 1449 3883 3888 3927 3969 5224" />
    </vehicle>
    <vehicle id="car2471" type="car" depart="1729.70" departLane="best" departSpeed="max">
        <route edges="1111 2725 2779 3129 2751 2776 3657" />
    </vehicle>
    <vehicle id="car2472" type="car" depart="1730.40" departLane="best" departSpeed="max">
        <route edges="-305 -290 -174 -159 -280 782" />
    </vehicle>
    <vehicle id="car2473" type="car" depart="1731.10" departLane="best" departSpeed="max">
        <route edges="3960 -4204 -3675 -2776 -2619 -1612 -1472 -1105 -927 -701 -422 -17 5 22 28 984 1230 -2500" />
    </vehicle>
    <vehicle id="car2474" type="car" depart="1731.80" departLane="best" departSpeed="max">
        <route edges="972 -782 280 159 174 290 307 552 2373 2506 2745 3018 3540" />
    </vehicle>
    <vehicle id="car2475" type="car" depart="1732.50" departLane="best" departSpeed="max">
        <route edges="3899 -3890 -3512 -1725 -1454 -782 279 1733 2264 -4781" />
    </vehicle>
    <vehicle id="bus99" type="bus_bus" depart="1732.50" departLane="best" departSpeed="max">
        <route edges="-5608 -3982 -3934 -1230 -984 -28 40 -279 -154 -3" />
    </vehicle>
    <vehicle id="truck165" type="truck_truck" depart="1732.50" departLane="best" departSpeed="max">
        <route edges="-3129 -2779 -2777 1472 1612 1942" />
    </vehicle>
    <vehicle id="moto165" type="moto_motorcycle" depart="1732.50" departLane="best" departSpeed="max">
        <route edges="1095 1607 1610 2751 2776 3675 4206 5016 5484" />
    </vehicle>
    <vehicle id="car2476" type="car" depart="1733.20" departLane="best" departSpeed="max">
        <route edges="2725 2779 3129 2751 2776 3655 3946 3953 4659" />
    </vehicle>
    <vehicle id="car2477" type="car" depart="1733.90" departLane="best" departSpeed="max">
        <route edges="-3883 -1449 -152 -3 17 426 -719" />
    </vehicle>
    <vehicle id="car2478" type="car" depart="1734.60" departLane="best" departSpeed="max">
        <route edges="-7 5 159 174 290 307 552 2373 2510 4892 5352 5611" />
    </vehicle>
    <vehicle id="car2479" type="car" depart="1735.30" departLane="best" departSpeed="max">
        <route edges="-735 -703 701 927 1111 3137 -3366 -3128" />
    </vehicle>
    <vehicle id="car2480" type="car" depart="1736.00" departLane="best" departSpeed="max">
        <route edges="-5852 -3372 -3128 -2779 -2777 -1105" />
    </vehicle>
    <vehicle id="car2481" type="car" depart="1736.70" departLane="best" departSpeed="max">
        <route edges="805 1485 -1502 -1468 -411 -7 5 -280 -154" />
    </vehicle>
    <vehicle id="car2482" type="car" depart="1737.40" departLane="best" departSpeed="max">
        <route edges="-5488 -5016 -4206 -3675 -2776 -2619 -1612 -1472 -1105 -927 -701 -422 -17 5 22 40 1733 2264 -4781 4785" />
    </vehicle>
    <vehicle id="car2483" type="car" depart="1738.10" departLane="best" departSpeed="max">
        <route edges="-1502 -1468 -436 290 305" />
    </vehicle>
    <vehicle id="car2484" type="car" depart="1738.80" departLane="best" departSpeed="max">
        <route edges="-5493 -3392 3366 3398 -3514 -2496 -299 154 279 3899 5228" />
    </vehicle>
    <vehicle id="car2485" type="car" depart="1739.50" departLane="best" departSpeed="max">
        <route edges="3657 3910 -3946 -3655 3675 4204 -3960 -2889 -2731 2483" />
    </vehicle>
    <vehicle id="car2486" type="car" depart="1740.20" departLane="best" departSpeed="max">
        <route edges="-3655 -2776 -2751 -3129 3128 3392" />
    </vehicle>
    <vehicle id="car2487" type="car" depart="1740.90" departLane="best" departSpeed="max">
        <route edges="-1230 -984 -28 -22 -5 17 422 701 927 1095 1607 1610 2751 2776 3657 4203 -4647 4651" />
    </vehicle>
    <vehicle id="car2488" type="car" depart="1741.60" departLane="best" departSpeed="max">
        <route edges="-2506 -2373 2367 -1504 1502 -1485 -928 934 -1942 -1612 -1472 2777" />
    </vehicle>
    <vehicle id="car2489" type="car" depart="1742.30" departLane="best" departSpeed="max">
        <route edges="-3980 -3934 -1230 -984 -28 -22 -5 17 426" />
    </vehicle>
    <vehicle id="car2490" type="car" depart="1743.00" departLane="best" departSpeed="max">
        <route edges="-1472 -1105 -927 -701 -422 412 2496" />
    </vehicle>
    <vehicle id="truck166" type="truck_truck" depart="1743.00" departLane="best" departSpeed="max">
        <route edges="-5224 -3969 -3927 3919 -2496 -412 422 701 927 1095 1607 1612 1942" />
    </vehicle>
    <vehicle id="moto166" type="moto_motorcycle" depart="1743.00" departLane="best" departSpeed="max">
        <route edges="436 -411 -7 3 154 279 3899 5228 5239" />
    </vehicle>
    <vehicle id="car2491" type="car" depart="1743.70" departLane="best" departSpeed="max">
        <route edges="3008 3532 -4892 -2510 -2373 -552 558" />
    </vehicle>
    <vehicle id="car2492" type="car" depart="1744.40" departLane="best" departSpeed="max">
        <route edges="-5 17 412 2496 -3919 3927 3969 5224" />
    </vehicle>
    <vehicle id="car2493" type="car" depart="1745.10" departLane="best" departSpeed="max">
        <route edges="-4659 -3953 -3946 -3655 -2776 -2751 -1610 1612 2619" />
    </vehicle>
    <vehicle id="car2494" type="car" depart="1745.80" departLane="best" departSpeed="max">
        <route edges="1095 1607 1610 -3129 3128 3392 5493" />
    </vehicle>
    <vehicle id="car2495" type="car" depart="1746.50" departLane="best" departSpeed="max">
        <route edges="-2261 -30 -22 159 174 290 307 552 2373 2510 4892 5352 5615" />
    </vehicle>
    <vehicle id="car2496" type="car" depart="1747.20" departLane="best" departSpeed="max">
        <route edges="-5224 -3969 -3927 3919 3514 -3398 -3366 -3128 3129 2751 2776 3655 4646 5005 5459 -4651" />
    </vehicle>
    <vehicle id="car2497" type="car" depart="1747.90" departLane="best" departSpeed="max">
        <route edges="5721 -5479 -5005 -4646 -3655 -2776 -2751 -3129 3128" />
    </vehicle>
    <vehicle id="car2498" type="car" depart="1748.60" departLane="best" departSpeed="max">
        <route edges="-2373 -552 -307 -290 -174 -159 22 28 984 1230 3934 3982 5608" />
    </vehicle>
    <vehicle id="car2499" type="car" depart="1749.30" departLane="best" departSpeed="max">
        <route edges="2751 -2619 -1612 -1472 -1105 -927 -701 -422 -17" />
    </vehicle>
    <vehicle id="car2500" type="car" depart="1750.00" departLane="best" departSpeed="max">
        <route edges="5721 -5479 -5005 -4646 -3655 -2776 -2619 -1612 -1472 -1105 -927 -701 -422 -17 5 22 28 984 1230 3934 3980" />
    </vehicle>
    <vehicle id="bus100" type="bus_bus" depart="1750.00" departLane="best" departSpeed="max">
        <route edges="3892 4775 -5228 -3899 -40 -22 -5 17 422 701 927 1095 1607 1610 2751 2776 3655 4646 5001 5721 -5479" />
    </vehicle>
    <vehicle id="car2501" type="car" depart="1750.70" departLane="best" departSpeed="max">
        <route edges="436 793 -807 -426 422 701 927 1111 2725 -2777" />
    </vehicle>
    <vehicle id="car2502" type="car" depart="1751.40" departLane="best" departSpeed="max">
        <route edges="-4659 -3953 -3946 -3655 -2776 -2619 -1612 -1472 -1105 -927 -701 -422 -17 3 152 1449 3883 3888" />
    </vehicle>
    <vehicle id="car2503" type="car" depart="1752.10" departLane="best" departSpeed="max">
        <route edges="-4659 -3953 -3946 -3655 -2776 -2751 -3129 3128 3366 3398 -3514 -3919 -3888 -3508" />
    </vehicle>
    <vehicle id="car2504" type="car" depart="1752.80" departLane="best" departSpeed="max">
        <route edges="-5847 -4203 -3657 3675 4204 -3960 -2889 -2731 2483 -1951" />
    </vehicle>
    <vehicle id="car2505" type="car" depart="1753.50" departLane="best" departSpeed="max">
        <route edges="2367 -1504 -1468 -411 -7 3 152 1449 3883 -3508 3512 3890 -3899" />
    </vehicle>
    <vehicle id="truck167" type="truck_truck" depart="1753.50" departLane="best" departSpeed="max">
        <route edges="-2496 -299 154 279 1733 2264 -4781 4785 -5345" />
    </vehicle>
    <vehicle id="moto167" type="moto_motorcycle" depart="1753.50" departLane="best" departSpeed="max">
        <route edges="1488 -1454 -782 280 -5 17 422 701 927 1095 1607 1612" />
    </vehicle>
    <vehicle id="car2506" type="car" depart="1754.20" departLane="best" departSpeed="max">
        <route edges="-2779 -2777 1472 1612 2619 2776" />
    </vehicle>
    <vehicle id="car2507" type="car" depart="1754.90" departLane="best" departSpeed="max">
        <route edges="5479 -5721 -5001 -4646 -3655 3675 4204 -3960 -2889 -2731 2483 3248 3404 -2367 2373 2506 2745 3008 3538" />
    </vehicle>
    <vehicle id="car2508" type="car" depart="1755.60" departLane="best" departSpeed="max">
        <route edges="719 -426 412 2496 -3919" />
    </vehicle>
    <vehicle id="car2509" type="car" depart="1756.30" departLane="best" departSpeed="max">
        <route edges="-4644 -3404 -3248 -2483 2731 2889 3960 -4204 -3675 3657 4203 -4647" />
    </vehicle>
    <vehicle id="car2510" type="car" depart="1757.00" departLane="best" departSpeed="max">
        <route edges="1610 -3129 3128 3366 3398 -3514 -2496 -299 154 279 3899 5228 -4775" />
    </vehicle>
    <vehicle id="car2511" type="car" depart="1757.70" departLane="best" departSpeed="max">
        <route edges="-5493 -3392 3366 3398 -3514 -2496 -412 426 807 -793 -436 290 305" />
    </vehicle>
    <vehicle id="car2512" type="car" depart="1758.40" departLane="best" departSpeed="max">
        <route edges="-280 279 -40 28 984 1230 3934 3986 4533" />
    </vehicle>
    <vehicle id="car2513" type="car" depart="1759.10" departLane="best" departSpeed="max">
        <route edges="1610 2751 -2619 1942 -934 928 1485 -1502 -1468 -436 290 305" />
    </vehicle>
    <vehicle id="car2514" type="car" depart="1759.80" departLane="best" departSpeed="max">
        <route edges="-3969 -3927 -3888 -3508 3512 3890" />
    </vehicle>
    <vehicle id="car2515" type="car" depart="1760.50" departLane="best" departSpeed="max">
        <route edges="3402 -3248 -2483 -968 934 -1942 -1612 1610 -3129 3128 3372 5852" />
    </vehicle>
    <vehicle id="car2516" type="car" depart="1761.20" departLane="best" departSpeed="max">
        <route edges="3512 3890 -3899 -279 -154 299 2496 3514 -3398 -3366 3372 5852" />
    </vehicle>
    <vehicle id="car2517" type="car" depart="1761.90" departLane="best" departSpeed="max">
        <route edges="-1951 1485 -1502 1504 -2367 2373 2510 4892 5352 5611" />
    </vehicle>
    <vehicle id="car2518" type="car" depart="1762.60" departLane="best" departSpeed="max">
        <route edges="-5484 -5016 -4206 4204 -3960 -2889 -2731 2483 3248 3404 -2367 2373 2510 4892 -3532 -3008 -2745 -2506 -2373" />
    </vehicle>
    <vehicle id="car2519" type="car" depart="1763.30" departLane="best" departSpeed="max">
        <route edges="718 752 802 968 2731 2889 3960 -4204 -3675 -2776" />
    </vehicle>
    <vehicle id="car2520" type="car" depart="1764.00" departLane="best" departSpeed="max">
        <route edges="-5608 -3982 -3934 -1230 -984 -28 40 3899" />
    </vehicle>
    <vehicle id="truck168" type="truck_truck" depart="1764.00" departLane="best" departSpeed="max">
        <route edges="-5005 -4646 -3655 -2776 -2751 -3129 3128 3366 3398 -3514 -3919 4523 4772" />
    </vehicle>
    <vehicle id="moto168" type="moto_motorcycle" depart="1764.00" departLane="best" departSpeed="max">
        <route edges="5005 5459 -4651 4659" />
    </vehicle>
    <vehicle id="car2521" type="car" depart="1764.70" departLane="best" departSpeed="max">
        <route edges="-3969 -3927 3919 -2496 -299 154 782" />
    </vehicle>
    <vehicle id="car2522" type="car" depart="1765.40" departLane="best" departSpeed="max">
        <route edges="-5723 -5001 -4646 -3655 -2776 -2619 -1612 -1472 -1105 -927 -701 -422 412 -299" />
    </vehicle>
    <vehicle id="car2523" type="car" depart="1766.10" departLane="best" departSpeed="max">
        <route edges="-4644 -1504 -1468 -411 -7 3 154 279 1733 2264" />
    </vehicle>
    <vehicle id="car2524" type="car" depart="1766.80" departLane="best" departSpeed="max">
        <route edges="144 174 436 1468 1502 -1485 -928 934 -1942 2619 2776 3657 4203 -4647 4651 -5459 -5005" />
    </vehicle>
    <vehicle id="car2525" type="car" depart="1767.50" departLane="best" departSpeed="max">
        <route edges="-1942 -1612 -1472 -1105 -927 -701 -422 426 807 -793 -436 290 307 558" />
    </vehicle>
    <vehicle id="bus101" type="bus_bus" depart="1767.50" departLane="best" departSpeed="max">
        <route edges="2889 3960 -4204 -3675 -2776 -2619 1942 -934 928 -805 -735 719 -426" />
    </vehicle>
    <vehicle id="car2526" type="car" depart="1768.20" departLane="best" departSpeed="max">
        <route edges="-3546 -3018 -2745 -2506 -2373 -552 -307 -290 436 793 -807 -426 412 2496 3514 -3398 -3366 3372 5852" />
    </vehicle>
    <vehicle id="car2527" type="car" depart="1768.90" departLane="best" departSpeed="max">
        <route edges="-4533 -3986 -3934 -1230 -984 -28 -22 -5 17 422 701 749 752 802 968 2731 2889 3960" />
    </vehicle>
    <vehicle id="car2528" type="car" depart="1769.60" departLane="best" departSpeed="max">
        <route edges="-4204 -3675 -2776 -2619 1942 -934 928 1485 -1502 1504 -2367 2373 2506 2745 3018 3540" />
    </vehicle>
    <vehicle id="car2529" type="car" depart="1770.30" departLane="best" departSpeed="max">
        <route edges="1951 -2483 2731 2889 3960 -4204 4206 5016 5488" />
    </vehicle>
    <vehicle id="car2530" type="car" depart="1771.00" departLane="best" departSpeed="max">
        <route edges="-5352 -4892 -2510 -2373 2367 -3404 -3248 -2483 2731 2889 3960 -4204 -3675 3657 4203 -4647 4651 -5459" />
    </vehicle>
    <vehicle id="car2531" type="car" depart="1771.70" departLane="best" departSpeed="max">
        <route edges="-299 152 1449 3883 3888 3927 3969 5224" />
    </vehicle>
    <vehicle id="car2532" type="car" depart="1772.40" departLane="best" departSpeed="max">
        <route edges="-307 -290 436 793 -807 -426 412 2496 -3919 3927 3971 4769 -4523" />
    </vehicle>
    <vehicle id="car2533" type="car" depart="1773.10" departLane="best" departSpeed="max">
        <route edges="-5493 -3392 3366 3398 -3514 -2496 -299 154 782" />
    </vehicle>
    <vehicle id="car2534" type="car" depart="1773.80" departLane="best" departSpeed="max">
        <route edges="3008 3532 -4892 -2510 -2373 2367 -1504 1502 -1485 -928 934 -1942 2619 -2751 -1610" />
    </vehicle>
    <vehicle id="car2535" type="car" depart="1774.50" departLane="best" departSpeed="max">
        <route edges="-4644 -1504 -1468 -411 -7 3 154 279 1733 2264 2500" />
    </vehicle>
    <vehicle id="truck169" type="truck_truck" depart="1774.50" departLane="best" departSpeed="max">
        <route edges="-279 -154 299 2496 -3919 3927" />
    </vehicle>
    <vehicle id="moto169" type="moto_motorcycle" depart="1774.50" departLane="best" departSpeed="max">
        <route edges="-5239 -5228 -3899 -279 -154 299 2496 3514 -3398 -3366 3372 5852" />
    </vehicle>
    <vehicle id="car2536" type="car" depart="1775.20" departLane="best" departSpeed="max">
        <route edges="-305 -290 436 1468 1502 -1485 -928 934 -1942 2619 2776 3657 4203 5847" />
    </vehicle>
    <vehicle id="car2537" type="car" depart="1775.90" departLane="best" departSpeed="max">
        <route edges="793 -807 -719 735 805 1951 -2483 2731 2889 3960 -4204 4206 5016 5488" />
    </vehicle>
    <vehicle id="car2538" type="car" depart="1776.60" departLane="best" departSpeed="max">
        <route edges="174 436 -411 -7 5 22 28 984 1230 3934 3980" />
    </vehicle>
    <vehicle id="car2539" type="car" depart="1777.30" departLane="best" departSpeed="max">
        <route edges="-3008 -2745 -2506 -2373 -552 -307 -290 -174 -159 -280 279 -40" />
    </vehicle>
    <vehicle id="car2540" type="car" depart="1778.00" departLane="best" departSpeed="max">
        <route edges="-154 -3 17 422 701 927 1095 1607 1610 2751 2776 3655 4646 5005 5479 -5721" />
    </vehicle>
    <vehicle id="car2541" type="car" depart="1778.70" departLane="best" departSpeed="max">
        <route edges="-2889 -2731 2483 -1951 -805 -735 -703 -422 412 2496 -3919 3927 3971 4769 -4523" />
    </vehicle>
    <vehicle id="car2542" type="car" depart="1779.40" departLane="best" departSpeed="max">
        <route edges="-1504 -1468 -411 -7" />
    </vehicle>
    <vehicle id="car2543" type="car" depart="1780.10" departLane="best" departSpeed="max">
        <route edges="-4644 -1504 -1468 -411 -7 17 422 701 927 1105" />
    </vehicle>
    <vehicle id="car2544" type="car" depart="1780.80" departLane="best" departSpeed="max">
        <route edges="-3980 -3934 -1230 -984 -28 -22 -5 17 422 701 927 1095 1607 1610 2751 2776 3655 4646 5001 5723" />
    </vehicle>
    <vehicle id="car2545" type="car" depart="1781.50" departLane="best" departSpeed="max">
        <route edges="-2993 -1502 -1468 -411 -7 3 154 279 1733 2264 2500" />
    </vehicle>
    <vehicle id="car2546" type="car" depart="1782.20" departLane="best" departSpeed="max">
        <route edges="-412 422 701 927 1111 2725 -2777 -1105" />
    </vehicle>
    <vehicle id="car2547" type="car" depart="1782.90" departLane="best" departSpeed="max">
        <route edges="2776 3675 4204 -3960 -2889 -2731 -968 -802 796" />
    </vehicle>
    <vehicle id="car2548" type="car" depart="1783.60" departLane="best" departSpeed="max">
        <route edges="-422 -17 5 159 174 436" />
    </vehicle>
    <vehicle id="car2549" type="car" depart="1784.30" departLane="best" departSpeed="max">
        <route edges="-5488 -5016 -4206 -3675 3655 4646 5005 5479 -5721 -5001" />
    </vehicle>
    <vehicle id="car2550" type="car" depart="1785.00" departLane="best" departSpeed="max">
        <route edges="5611 -3538 -3008 -2745 -2506 -2373 -552 -307 -290 436 793 -807 -719 735 805" />
    </vehicle>
    <vehicle id="bus102" type="bus_bus" depart="1785.00" departLane="best" departSpeed="max">
        <route edges="-3008 -2745 -2506 -2373 2367 -3404 -3248 -2483 2731 2889 3960 -4204 -3675 3657 4203" />
    </vehicle>
    <vehicle id="truck170" type="truck_truck" depart="1785.00" departLane="best" departSpeed="max">
        <route edges="-4769 -3971 -3927 3919 -2496 -412 -17 5" />
    </vehicle>
    <vehicle id="moto170" type="moto_motorcycle" depart="1785.00" departLane="best" departSpeed="max">
        <route edges="7 411 793 -807 -426 412 2496 3514 -3398 -3366 3372 5852" />
    </vehicle>
    <vehicle id="car2551" type="car" depart="1785.70" departLane="best" departSpeed="max">
        <route edges="-5847 -4203 -3657 3655 4646 5001 5721" />
    </vehicle>
    <vehicle id="car2552" type="car" depart="1786.40" departLane="best" departSpeed="max">
        <route edges="-5239 -5228 -3899 -40 -22 -5 17 412" />
    </vehicle>
    <vehicle id="car2553" type="car" depart="1787.10" departLane="best" departSpeed="max">
        <route edges="2731 -2882 -934 928 1485 -1502 1504 -2367 2373 2510 4892 5352 5615" />
    </vehicle>
    <vehicle id="car2554" type="car" depart="1787.80" departLane="best" departSpeed="max">
        <route edges="-3980 -3934 -1230 -984 -28 -22 -5 7 411 1468 1502" />
    </vehicle>
    <vehicle id="car2555" type="car" depart="1788.50" departLane="best" departSpeed="max">
        <route edges="3919 -2496 -412 426 807 -793 -436 290 307 552 2367" />
    </vehicle>
    <vehicle id="car2556" type="car" depart="1789.20" departLane="best" departSpeed="max">
        <route edges="-2510 -2373 -552 -307 -290 436 -411 -7 3 152 1449 3883 -3508 -1725" />
    </vehicle>
    <vehicle id="car2557" type="car" depart="1789.90" departLane="best" departSpeed="max">
        <route edges="1222 -30 -22 159 174 290 307 552 2373 2506 2745 3018 3540" />
    </vehicle>
    <vehicle id="car2558" type="car" depart="1790.60" departLane="best" departSpeed="max">
        <route edges="-3540 -3018 -2745 -2506 -2373 -552 -307 -290 436 793 -807 -426 412 2496 3514 -3398 -3366 3372 5852" />
    </vehicle>
    <vehicle id="car2559" type="car" depart="1791.30" departLane="best" departSpeed="max">
        <route edges="-3967 -3927 3919 -2496 -412 422 703 735 805 1485 -1502 -1468" />
    </vehicle>
    <vehicle id="car2560" type="car" depart="1792.00" departLane="best" departSpeed="max">
        <route edges="-5721 -5001 -4646 -3655 -2776 -2619 1942 -934 928 1485 -1502 -1468 -436 290 307 552 2367" />
    </vehicle>
    <vehicle id="car2561" type="car" depart="1792.70" departLane="best" departSpeed="max">
        <route edges="154 279 -40 28 984 1230 -2500" />
    </vehicle>
    <vehicle id="car2562" type="car" depart="1793.40" departLane="best" departSpeed="max">
        <route edges="-5608 -3982 -3934 -1230 -984 -28 40 3899 -3890 -3512 3508 -3883" />
    </vehicle>
    <vehicle id="car2563" type="car" depart="1794.10" departLane="best" departSpeed="max">
        <route edges="-411 144 174 290 307 552 2373 2506 2745 3018 3546" />
    </vehicle>
    <vehicle id="car2564" type="car" depart="1794.80" departLane="best" departSpeed="max">
        <route edges="5611 -3538 -3008 -2745 -2506 -2373 2367 -3404 -3248 -2483 2731 2889 3960 -4204 -3675 3655 4646 5001 5723" />
    </vehicle>
    <vehicle id="car2565" type="car" depart="1795.50" departLane="best" departSpeed="max">
        <route edges="3960 -4204 -3675 -2776 -2619 -1612 -1472 -1105 1095" />
    </vehicle>
    <vehicle id="truck171" type="truck_truck" depart="1795.50" departLane="best" departSpeed="max">
        <route edges="2264 2500 -1230 -984 -28 -22 -5 17 422 701 927 1095" />
    </vehicle>
    <vehicle id="moto171" type="moto_motorcycle" depart="1795.50" departLane="best" departSpeed="max">
        <route edges="-5224 -3969 -3927 -3888 -3883 -1449 -152 -3 7 411 1468 1502" />
    </vehicle>
    <vehicle id="car2566" type="car" depart="1796.20" departLane="best" departSpeed="max">
        <route edges="-4659 4647 -4203 -3657 3675 4204 -3960 -2889 -2731 2483 3248 3404 -2367 2373 2506 2745 3008 3532 -4892" />
    </vehicle>
    <vehicle id="car2567" type="car" depart="1796.90" departLane="best" departSpeed="max">
        <route edges="-4644 -1504 1502 -1485 -805 -796 802" />
    </vehicle>
    <vehicle id="car2568" type="car" depart="1797.60" departLane="best" departSpeed="max">
        <route edges="412 -299 154 279 -40 28 984 1230 -2500" />
    </vehicle>
    <vehicle id="car2569" type="car" depart="1798.30" departLane="best" departSpeed="max">
        <route edges="2725 -2777 -1105 -927 -701 -422 -17 5 22 40 1733 2264" />
    </vehicle>
    <vehicle id="car2570" type="car" depart="1799.00" departLane="best" departSpeed="max">
        <route edges="968 2483 -1951 -805 -735 -703 -422 -17 5 22 40 3899 5228 5239" />
    </vehicle>
    <vehicle id="car2571" type="car" depart="1799.70" departLane="best" departSpeed="max">
        <route edges="-3967 -3927 -3888 -3508 3512 3892 4775 5239" />
    </vehicle>
</routes>