<?xml version="1.0" encoding="UTF-8"?>
<edges>
    <edge id="row0_0" from="g0_0" to="g1_0" numLanes="1" speed="8.333" priority="3" shape="0.00,0.00,115.00 250.00,0.00,115.82">
        <param key="road_class" value="urban"/>
    </edge>
    <edge id="row0_0_r" from="g1_0" to="g0_0" numLanes="1" speed="8.333" priority="3" shape="250.00,0.00,115.82 0.00,0.00,115.00">
        <param key="road_class" value="urban"/>
    </edge>
    <edge id="row0_1" from="g1_0" to="g2_0" numLanes="1" speed="8.333" priority="3" shape="250.00,0.00,115.82 500.00,0.00,116.65">
        <param key="road_class" value="urban"/>
    </edge>
    <edge id="row0_1_r" from="g2_0" to="g1_0" numLanes="1" speed="8.333" priority="3" shape="500.00,0.00,116.65 250.00,0.00,115.82">
        <param key="road_class" value="urban"/>
    </edge>
    <edge id="row0_2" from="g2_0" to="g3_0" numLanes="1" speed="8.333" priority="3" shape="500.00,0.00,116.65 750.00,0.00,117.47">
        <param key="road_class" value="urban"/>
    </edge>
    <edge id="row0_2_r" from="g3_0" to="g2_0" numLanes="1" speed="8.333" priority="3" shape="750.00,0.00,117.47 500.00,0.00,116.65">
        <param key="road_class" value="urban"/>
    </edge>
    <edge id="row0_3" from="g3_0" to="g4_0" numLanes="1" speed="8.333" priority="3" shape="750.00,0.00,117.47 1000.00,0.00,118.30">
        <param key="road_class" value="urban"/>
    </edge>
    <edge id="row0_3_r" from="g4_0" to="g3_0" numLanes="1" speed="8.333" priority="3" shape="1000.00,0.00,118.30 750.00,0.00,117.47">
        <param key="road_class" value="urban"/>
    </edge>
    <edge id="row0_4" from="g4_0" to="g5_0" numLanes="1" speed="8.333" priority="3" shape="1000.00,0.00,118.30 1250.00,0.00,119.12">
        <param key="road_class" value="urban"/>
    </edge>
    <edge id="row0_4_r" from="g5_0" to="g4_0" numLanes="1" speed="8.333" priority="3" shape="1250.00,0.00,119.12 1000.00,0.00,118.30">
        <param key="road_class" value="urban"/>
    </edge>
    <edge id="row0_5" from="g5_0" to="g6_0" numLanes="1" speed="8.333" priority="3" shape="1250.00,0.00,119.12 1500.00,0.00,119.94">
        <param key="road_class" value="urban"/>
    </edge>
    <edge id="row0_5_r" from="g6_0" to="g5_0" numLanes="1" speed="8.333" priority="3" shape="1500.00,0.00,119.94 1250.00,0.00,119.12">
        <param key="road_class" value="urban"/>
    </edge>
    <edge id="row0_6" from="g6_0" to="g7_0" numLanes="1" speed="8.333" priority="3" shape="1500.00,0.00,119.94 1750.00,0.00,120.77">
        <param key="road_class" value="urban"/>
    </edge>
    <edge id="row0_6_r" from="g7_0" to="g6_0" numLanes="1" speed="8.333" priority="3" shape="1750.00,0.00,120.77 1500.00,0.00,119.94">
        <param key="road_class" value="urban"/>
    </edge>
    <edge id="row1_0" from="g0_1" to="g1_1" numLanes="2" speed="13.889" priority="3" shape="0.00,250.00,116.23 250.00,250.00,117.05">
        <param key="road_class" value="urban"/>
    </edge>
    <edge id="row1_0_r" from="g1_1" to="g0_1" numLanes="2" speed="13.889" priority="3" shape="250.00,250.00,117.05 0.00,250.00,116.23">
        <param key="road_class" value="urban"/>
    </edge>
    <edge id="row1_1" from="g1_1" to="g2_1" numLanes="2" speed="13.889" priority="3" shape="250.00,250.00,117.05 500.00,250.00,117.87">
        <param key="road_class" value="urban"/>
    </edge>
    <edge id="row1_1_r" from="g2_1" to="g1_1" numLanes="2" speed="13.889" priority="3" shape="500.00,250.00,117.87 250.00,250.00,117.05">
        <param key="road_class" value="urban"/>
    </edge>
    <edge id="row1_2" from="g2_1" to="g3_1" numLanes="2" speed="13.889" priority="3" shape="500.00,250.00,117.87 750.00,250.00,118.70">
        <param key="road_class" value="urban"/>
    </edge>
    <edge id="row1_2_r" from="g3_1" to="g2_1" numLanes="2" speed="13.889" priority="3" shape="750.00,250.00,118.70 500.00,250.00,117.87">
        <param key="road_class" value="urban"/>
    </edge>
    <edge id="row1_3" from="g3_1" to="g4_1" numLanes="2" speed="13.889" priority="3" shape="750.00,250.00,118.70 1000.00,250.00,119.52">
        <param key="road_class" value="urban"/>
    </edge>
    <edge id="row1_3_r" from="g4_1" to="g3_1" numLanes="2" speed="13.889" priority="3" shape="1000.00,250.00,119.52 750.00,250.00,118.70">
        <param key="road_class" value="urban"/>
    </edge>
    <edge id="row1_4" from="g4_1" to="g5_1" numLanes="2" speed="13.889" priority="3" shape="1000.00,250.00,119.52 1250.00,250.00,120.35">
        <param key="road_class" value="urban"/>
    </edge>
    <edge id="row1_4_r" from="g5_1" to="g4_1" numLanes="2" speed="13.889" priority="3" shape="1250.00,250.00,120.35 1000.00,250.00,119.52">
        <param key="road_class" value="urban"/>
    </edge>
    <edge id="row1_5" from="g5_1" to="g6_1" numLanes="2" speed="13.889" priority="3" shape="1250.00,250.00,120.35 1500.00,250.00,121.17">
        <param key="road_class" value="urban"/>
    </edge>
    <edge id="row1_5_r" from="g6_1" to="g5_1" numLanes="2" speed="13.889" priority="3" shape="1500.00,250.00,121.17 1250.00,250.00,120.35">
        <param key="road_class" value="urban"/>
    </edge>
    <edge id="row1_6" from="g6_1" to="g7_1" numLanes="2" speed="13.889" priority="3" shape="1500.00,250.00,121.17 1750.00,250.00,121.99">
        <param key="road_class" value="urban"/>
    </edge>
    <edge id="row1_6_r" from="g7_1" to="g6_1" numLanes="2" speed="13.889" priority="3" shape="1750.00,250.00,121.99 1500.00,250.00,121.17">
        <param key="road_class" value="urban"/>
    </edge>
    <edge id="row2_0" from="g0_2" to="g1_2" numLanes="2" speed="13.889" priority="3" shape="0.00,500.00,117.45 250.00,500.00,118.28">
        <param key="road_class" value="urban"/>
    </edge>
    <edge id="row2_0_r" from="g1_2" to="g0_2" numLanes="2" speed="13.889" priority="3" shape="250.00,500.00,118.28 0.00,500.00,117.45">
        <param key="road_class" value="urban"/>
    </edge>
    <edge id="row2_1" from="g1_2" to="g2_2" numLanes="2" speed="13.889" priority="3" shape="250.00,500.00,118.28 500.00,500.00,119.10">
        <param key="road_class" value="urban"/>
    </edge>
    <edge id="row2_1_r" from="g2_2" to="g1_2" numLanes="2" speed="13.889" priority="3" shape="500.00,500.00,119.10 250.00,500.00,118.28">
        <param key="road_class" value="urban"/>
    </edge>
    <edge id="row2_2" from="g2_2" to="g3_2" numLanes="2" speed="13.889" priority="3" shape="500.00,500.00,119.10 750.00,500.00,119.92">
        <param key="road_class" value="urban"/>
    </edge>
    <edge id="row2_2_r" from="g3_2" to="g2_2" numLanes="2" speed="13.889" priority="3" shape="750.00,500.00,119.92 500.00,500.00,119.10">
        <param key="road_class" value="urban"/>
    </edge>
    <edge id="row2_3" from="g3_2" to="g4_2" numLanes="2" speed="13.889" priority="3" shape="750.00,500.00,119.92 1000.00,500.00,120.75">
        <param key="road_class" value="urban"/>
    </edge>
    <edge id="row2_3_r" from="g4_2" to="g3_2" numLanes="2" speed="13.889" priority="3" shape="1000.00,500.00,120.75 750.00,500.00,119.92">
        <param key="road_class" value="urban"/>
    </edge>
    <edge id="row2_4" from="g4_2" to="g5_2" numLanes="2" speed="13.889" priority="3" shape="1000.00,500.00,120.75 1250.00,500.00,121.57">
        <param key="road_class" value="urban"/>
    </edge>
    <edge id="row2_4_r" from="g5_2" to="g4_2" numLanes="2" speed="13.889" priority="3" shape="1250.00,500.00,121.57 1000.00,500.00,120.75">
        <param key="road_class" value="urban"/>
    </edge>
    <edge id="row2_5" from="g5_2" to="g6_2" numLanes="2" speed="13.889" priority="3" shape="1250.00,500.00,121.57 1500.00,500.00,122.40">
        <param key="road_class" value="urban"/>
    </edge>
    <edge id="row2_5_r" from="g6_2" to="g5_2" numLanes="2" speed="13.889" priority="3" shape="1500.00,500.00,122.40 1250.00,500.00,121.57">
        <param key="road_class" value="urban"/>
    </edge>
    <edge id="row2_6" from="g6_2" to="g7_2" numLanes="2" speed="13.889" priority="3" shape="1500.00,500.00,122.40 1750.00,500.00,123.22">
        <param key="road_class" value="urban"/>
    </edge>
    <edge id="row2_6_r" from="g7_2" to="g6_2" numLanes="2" speed="13.889" priority="3" shape="1750.00,500.00,123.22 1500.00,500.00,122.40">
        <param key="road_class" value="urban"/>
    </edge>
    <edge id="row3_0" from="g0_3" to="g1_3" numLanes="2" speed="13.889" priority="3" shape="0.00,750.00,118.68 250.00,750.00,119.50">
        <param key="road_class" value="urban"/>
    </edge>
    <edge id="row3_0_r" from="g1_3" to="g0_3" numLanes="2" speed="13.889" priority="3" shape="250.00,750.00,119.50 0.00,750.00,118.68">
        <param key="road_class" value="urban"/>
    </edge>
    <edge id="row3_1" from="g1_3" to="g2_3" numLanes="2" speed="13.889" priority="3" shape="250.00,750.00,119.50 500.00,750.00,120.33">
        <param key="road_class" value="urban"/>
    </edge>
    <edge id="row3_1_r" from="g2_3" to="g1_3" numLanes="2" speed="13.889" priority="3" shape="500.00,750.00,120.33 250.00,750.00,119.50">
        <param key="road_class" value="urban"/>
    </edge>
    <edge id="row3_2" from="g2_3" to="g3_3" numLanes="2" speed="13.889" priority="3" shape="500.00,750.00,120.33 750.00,750.00,121.15">
        <param key="road_class" value="urban"/>
    </edge>
    <edge id="row3_2_r" from="g3_3" to="g2_3" numLanes="2" speed="13.889" priority="3" shape="750.00,750.00,121.15 500.00,750.00,120.33">
        <param key="road_class" value="urban"/>
    </edge>
    <edge id="row3_3" from="g3_3" to="g4_3" numLanes="2" speed="13.889" priority="3" shape="750.00,750.00,121.15 1000.00,750.00,121.97">
        <param key="road_class" value="urban"/>
    </edge>
    <edge id="row3_3_r" from="g4_3" to="g3_3" numLanes="2" speed="13.889" priority="3" shape="1000.00,750.00,121.97 750.00,750.00,121.15">
        <param key="road_class" value="urban"/>
    </edge>
    <edge id="row3_4" from="g4_3" to="g5_3" numLanes="2" speed="13.889" priority="3" shape="1000.00,750.00,121.97 1250.00,750.00,122.80">
        <param key="road_class" value="urban"/>
    </edge>
    <edge id="row3_4_r" from="g5_3" to="g4_3" numLanes="2" speed="13.889" priority="3" shape="1250.00,750.00,122.80 1000.00,750.00,121.97">
        <param key="road_class" value="urban"/>
    </edge>
    <edge id="row3_5" from="g5_3" to="g6_3" numLanes="2" speed="13.889" priority="3" shape="1250.00,750.00,122.80 1500.00,750.00,123.62">
        <param key="road_class" value="urban"/>
    </edge>
    <edge id="row3_5_r" from="g6_3" to="g5_3" numLanes="2" speed="13.889" priority="3" shape="1500.00,750.00,123.62 1250.00,750.00,122.80">
        <param key="road_class" value="urban"/>
    </edge>
    <edge id="row3_6" from="g6_3" to="g7_3" numLanes="2" speed="13.889" priority="3" shape="1500.00,750.00,123.62 1750.00,750.00,124.45">
        <param key="road_class" value="urban"/>
    </edge>
    <edge id="row3_6_r" from="g7_3" to="g6_3" numLanes="2" speed="13.889" priority="3" shape="1750.00,750.00,124.45 1500.00,750.00,123.62">
        <param key="road_class" value="urban"/>
    </edge>
    <edge id="row4_0" from="g0_4" to="g1_4" numLanes="1" speed="8.333" priority="3" shape="0.00,1000.00,119.91 250.00,1000.00,120.73">
        <param key="road_class" value="urban"/>
    </edge>
    <edge id="row4_0_r" from="g1_4" to="g0_4" numLanes="1" speed="8.333" priority="3" shape="250.00,1000.00,120.73 0.00,1000.00,119.91">
        <param key="road_class" value="urban"/>
    </edge>
    <edge id="row4_1" from="g1_4" to="g2_4" numLanes="1" speed="8.333" priority="3" shape="250.00,1000.00,120.73 500.00,1000.00,121.55">
        <param key="road_class" value="urban"/>
    </edge>
    <edge id="row4_1_r" from="g2_4" to="g1_4" numLanes="1" speed="8.333" priority="3" shape="500.00,1000.00,121.55 250.00,1000.00,120.73">
        <param key="road_class" value="urban"/>
    </edge>
    <edge id="row4_2" from="g2_4" to="g3_4" numLanes="1" speed="8.333" priority="3" shape="500.00,1000.00,121.55 750.00,1000.00,122.38">
        <param key="road_class" value="urban"/>
    </edge>
    <edge id="row4_2_r" from="g3_4" to="g2_4" numLanes="1" speed="8.333" priority="3" shape="750.00,1000.00,122.38 500.00,1000.00,121.55">
        <param key="road_class" value="urban"/>
    </edge>
    <edge id="row4_3" from="g3_4" to="g4_4" numLanes="1" speed="8.333" priority="3" shape="750.00,1000.00,122.38 1000.00,1000.00,123.20">
        <param key="road_class" value="urban"/>
    </edge>
    <edge id="row4_3_r" from="g4_4" to="g3_4" numLanes="1" speed="8.333" priority="3" shape="1000.00,1000.00,123.20 750.00,1000.00,122.38">
        <param key="road_class" value="urban"/>
    </edge>
    <edge id="row4_4" from="g4_4" to="g5_4" numLanes="1" speed="8.333" priority="3" shape="1000.00,1000.00,123.20 1250.00,1000.00,124.02">
        <param key="road_class" value="urban"/>
    </edge>
    <edge id="row4_4_r" from="g5_4" to="g4_4" numLanes="1" speed="8.333" priority="3" shape="1250.00,1000.00,124.02 1000.00,1000.00,123.20">
        <param key="road_class" value="urban"/>
    </edge>
    <edge id="row4_5" from="g5_4" to="g6_4" numLanes="1" speed="8.333" priority="3" shape="1250.00,1000.00,124.02 1500.00,1000.00,124.85">
        <param key="road_class" value="urban"/>
    </edge>
    <edge id="row4_5_r" from="g6_4" to="g5_4" numLanes="1" speed="8.333" priority="3" shape="1500.00,1000.00,124.85 1250.00,1000.00,124.02">
        <param key="road_class" value="urban"/>
    </edge>
    <edge id="row4_6" from="g6_4" to="g7_4" numLanes="1" speed="8.333" priority="3" shape="1500.00,1000.00,124.85 1750.00,1000.00,125.67">
        <param key="road_class" value="urban"/>
    </edge>
    <edge id="row4_6_r" from="g7_4" to="g6_4" numLanes="1" speed="8.333" priority="3" shape="1750.00,1000.00,125.67 1500.00,1000.00,124.85">
        <param key="road_class" value="urban"/>
    </edge>
    <edge id="row5_0" from="g0_5" to="g1_5" numLanes="2" speed="13.889" priority="3" shape="0.00,1250.00,121.13 250.00,1250.00,121.96">
        <param key="road_class" value="urban"/>
    </edge>
    <edge id="row5_0_r" from="g1_5" to="g0_5" numLanes="2" speed="13.889" priority="3" shape="250.00,1250.00,121.96 0.00,1250.00,121.13">
        <param key="road_class" value="urban"/>
    </edge>
    <edge id="row5_1" from="g1_5" to="g2_5" numLanes="2" speed="13.889" priority="3" shape="250.00,1250.00,121.96 500.00,1250.00,122.78">
        <param key="road_class" value="urban"/>
    </edge>
    <edge id="row5_1_r" from="g2_5" to="g1_5" numLanes="2" speed="13.889" priority="3" shape="500.00,1250.00,122.78 250.00,1250.00,121.96">
        <param key="road_class" value="urban"/>
    </edge>
    <edge id="row5_2" from="g2_5" to="g3_5" numLanes="2" speed="13.889" priority="3" shape="500.00,1250.00,122.78 750.00,1250.00,123.60">
        <param key="road_class" value="urban"/>
    </edge>
    <edge id="row5_2_r" from="g3_5" to="g2_5" numLanes="2" speed="13.889" priority="3" shape="750.00,1250.00,123.60 500.00,1250.00,122.78">
        <param key="road_class" value="urban"/>
    </edge>
    <edge id="row5_3" from="g3_5" to="g4_5" numLanes="2" speed="13.889" priority="3" shape="750.00,1250.00,123.60 1000.00,1250.00,124.43">
        <param key="road_class" value="urban"/>
    </edge>
    <edge id="row5_3_r" from="g4_5" to="g3_5" numLanes="2" speed="13.889" priority="3" shape="1000.00,1250.00,124.43 750.00,1250.00,123.60">
        <param key="road_class" value="urban"/>
    </edge>
    <edge id="row5_4" from="g4_5" to="g5_5" numLanes="2" speed="13.889" priority="3" shape="1000.00,1250.00,124.43 1250.00,1250.00,125.25">
        <param key="road_class" value="urban"/>
    </edge>
    <edge id="row5_4_r" from="g5_5" to="g4_5" numLanes="2" speed="13.889" priority="3" shape="1250.00,1250.00,125.25 1000.00,1250.00,124.43">
        <param key="road_class" value="urban"/>
    </edge>
    <edge id="row5_5" from="g5_5" to="g6_5" numLanes="2" speed="13.889" priority="3" shape="1250.00,1250.00,125.25 1500.00,1250.00,126.07">
        <param key="road_class" value="urban"/>
    </edge>
    <edge id="row5_5_r" from="g6_5" to="g5_5" numLanes="2" speed="13.889" priority="3" shape="1500.00,1250.00,126.07 1250.00,1250.00,125.25">
        <param key="road_class" value="urban"/>
    </edge>
    <edge id="row5_6" from="g6_5" to="g7_5" numLanes="2" speed="13.889" priority="3" shape="1500.00,1250.00,126.07 1750.00,1250.00,126.90">
        <param key="road_class" value="urban"/>
    </edge>
    <edge id="row5_6_r" from="g7_5" to="g6_5" numLanes="2" speed="13.889" priority="3" shape="1750.00,1250.00,126.90 1500.00,1250.00,126.07">
        <param key="road_class" value="urban"/>
    </edge>
    <edge id="row6_0" from="g0_6" to="g1_6" numLanes="2" speed="13.889" priority="3" shape="0.00,1500.00,122.36 250.00,1500.00,123.18">
        <param key="road_class" value="urban"/>
    </edge>
    <edge id="row6_0_r" from="g1_6" to="g0_6" numLanes="2" speed="13.889" priority="3" shape="250.00,1500.00,123.18 0.00,1500.00,122.36">
        <param key="road_class" value="urban"/>
    </edge>
    <edge id="row6_1" from="g1_6" to="g2_6" numLanes="2" speed="13.889" priority="3" shape="250.00,1500.00,123.18 500.00,1500.00,124.01">
        <param key="road_class" value="urban"/>
    </edge>
    <edge id="row6_1_r" from="g2_6" to="g1_6" numLanes="2" speed="13.889" priority="3" shape="500.00,1500.00,124.01 250.00,1500.00,123.18">
        <param key="road_class" value="urban"/>
    </edge>
    <edge id="row6_2" from="g2_6" to="g3_6" numLanes="2" speed="13.889" priority="3" shape="500.00,1500.00,124.01 750.00,1500.00,124.83">
        <param key="road_class" value="urban"/>
    </edge>
    <edge id="row6_2_r" from="g3_6" to="g2_6" numLanes="2" speed="13.889" priority="3" shape="750.00,1500.00,124.83 500.00,1500.00,124.01">
        <param key="road_class" value="urban"/>
    </edge>
    <edge id="row6_3" from="g3_6" to="g4_6" numLanes="2" speed="13.889" priority="3" shape="750.00,1500.00,124.83 1000.00,1500.00,125.65">
        <param key="road_class" value="urban"/>
    </edge>
    <edge id="row6_3_r" from="g4_6" to="g3_6" numLanes="2" speed="13.889" priority="3" shape="1000.00,1500.00,125.65 750.00,1500.00,124.83">
        <param key="road_class" value="urban"/>
    </edge>
    <edge id="row6_4" from="g4_6" to="g5_6" numLanes="2" speed="13.889" priority="3" shape="1000.00,1500.00,125.65 1250.00,1500.00,126.48">
        <param key="road_class" value="urban"/>
    </edge>
    <edge id="row6_4_r" from="g5_6" to="g4_6" numLanes="2" speed="13.889" priority="3" shape="1250.00,1500.00,126.48 1000.00,1500.00,125.65">
        <param key="road_class" value="urban"/>
    </edge>
    <edge id="row6_5" from="g5_6" to="g6_6" numLanes="2" speed="13.889" priority="3" shape="1250.00,1500.00,126.48 1500.00,1500.00,127.30">
        <param key="road_class" value="urban"/>
    </edge>
    <edge id="row6_5_r" from="g6_6" to="g5_6" numLanes="2" speed="13.889" priority="3" shape="1500.00,1500.00,127.30 1250.00,1500.00,126.48">
        <param key="road_class" value="urban"/>
    </edge>
    <edge id="row6_6" from="g6_6" to="g7_6" numLanes="2" speed="13.889" priority="3" shape="1500.00,1500.00,127.30 1750.00,1500.00,128.12">
        <param key="road_class" value="urban"/>
    </edge>
    <edge id="row6_6_r" from="g7_6" to="g6_6" numLanes="2" speed="13.889" priority="3" shape="1750.00,1500.00,128.12 1500.00,1500.00,127.30">
        <param key="road_class" value="urban"/>
    </edge>
    <edge id="col0_0" from="g0_0" to="g0_1" numLanes="1" speed="13.889" priority="3" shape="0.00,0.00,115.00 0.00,250.00,116.23">
        <param key="road_class" value="urban"/>
    </edge>
    <edge id="col0_0_r" from="g0_1" to="g0_0" numLanes="1" speed="13.889" priority="3" shape="0.00,250.00,116.23 0.00,0.00,115.00">
        <param key="road_class" value="urban"/>
    </edge>
    <edge id="col0_1" from="g0_1" to="g0_2" numLanes="1" speed="13.889" priority="3" shape="0.00,250.00,116.23 0.00,500.00,117.45">
        <param key="road_class" value="urban"/>
    </edge>
    <edge id="col0_1_r" from="g0_2" to="g0_1" numLanes="1" speed="13.889" priority="3" shape="0.00,500.00,117.45 0.00,250.00,116.23">
        <param key="road_class" value="urban"/>
    </edge>
    <edge id="col0_2" from="g0_2" to="g0_3" numLanes="1" speed="13.889" priority="3" shape="0.00,500.00,117.45 0.00,750.00,118.68">
        <param key="road_class" value="urban"/>
    </edge>
    <edge id="col0_2_r" from="g0_3" to="g0_2" numLanes="1" speed="13.889" priority="3" shape="0.00,750.00,118.68 0.00,500.00,117.45">
        <param key="road_class" value="urban"/>
    </edge>
    <edge id="col0_3" from="g0_3" to="g0_4" numLanes="1" speed="13.889" priority="3" shape="0.00,750.00,118.68 0.00,1000.00,119.91">
        <param key="road_class" value="urban"/>
    </edge>
    <edge id="col0_3_r" from="g0_4" to="g0_3" numLanes="1" speed="13.889" priority="3" shape="0.00,1000.00,119.91 0.00,750.00,118.68">
        <param key="road_class" value="urban"/>
    </edge>
    <edge id="col0_4" from="g0_4" to="g0_5" numLanes="1" speed="13.889" priority="3" shape="0.00,1000.00,119.91 0.00,1250.00,121.13">
        <param key="road_class" value="urban"/>
    </edge>
    <edge id="col0_4_r" from="g0_5" to="g0_4" numLanes="1" speed="13.889" priority="3" shape="0.00,1250.00,121.13 0.00,1000.00,119.91">
        <param key="road_class" value="urban"/>
    </edge>
    <edge id="col0_5" from="g0_5" to="g0_6" numLanes="1" speed="13.889" priority="3" shape="0.00,1250.00,121.13 0.00,1500.00,122.36">
        <param key="road_class" value="urban"/>
    </edge>
    <edge id="col0_5_r" from="g0_6" to="g0_5" numLanes="1" speed="13.889" priority="3" shape="0.00,1500.00,122.36 0.00,1250.00,121.13">
        <param key="road_class" value="urban"/>
    </edge>
    <edge id="col1_0" from="g1_0" to="g1_1" numLanes="1" speed="13.889" priority="2" shape="250.00,0.00,115.82 250.00,250.00,117.05">
        <param key="road_class" value="urban"/>
    </edge>
    <edge id="col1_0_r" from="g1_1" to="g1_0" numLanes="1" speed="13.889" priority="2" shape="250.00,250.00,117.05 250.00,0.00,115.82">
        <param key="road_class" value="urban"/>
    </edge>
    <edge id="col1_1" from="g1_1" to="g1_2" numLanes="1" speed="8.333" priority="2" shape="250.00,250.00,117.05 250.00,500.00,118.28">
        <param key="road_class" value="urban"/>
    </edge>
    <edge id="col1_1_r" from="g1_2" to="g1_1" numLanes="1" speed="8.333" priority="2" shape="250.00,500.00,118.28 250.00,250.00,117.05">
        <param key="road_class" value="urban"/>
    </edge>
    <edge id="col1_2" from="g1_2" to="g1_3" numLanes="1" speed="8.333" priority="2" shape="250.00,500.00,118.28 250.00,750.00,119.50">
        <param key="road_class" value="urban"/>
    </edge>
    <edge id="col1_2_r" from="g1_3" to="g1_2" numLanes="1" speed="8.333" priority="2" shape="250.00,750.00,119.50 250.00,500.00,118.28">
        <param key="road_class" value="urban"/>
    </edge>
    <edge id="col1_3" from="g1_3" to="g1_4" numLanes="1" speed="8.333" priority="2" shape="250.00,750.00,119.50 250.00,1000.00,120.73">
        <param key="road_class" value="urban"/>
    </edge>
    <edge id="col1_3_r" from="g1_4" to="g1_3" numLanes="1" speed="8.333" priority="2" shape="250.00,1000.00,120.73 250.00,750.00,119.50">
        <param key="road_class" value="urban"/>
    </edge>
    <edge id="col1_4" from="g1_4" to="g1_5" numLanes="1" speed="8.333" priority="2" shape="250.00,1000.00,120.73 250.00,1250.00,121.96">
        <param key="road_class" value="urban"/>
    </edge>
    <edge id="col1_4_r" from="g1_5" to="g1_4" numLanes="1" speed="8.333" priority="2" shape="250.00,1250.00,121.96 250.00,1000.00,120.73">
        <param key="road_class" value="urban"/>
    </edge>
    <edge id="col1_5" from="g1_5" to="g1_6" numLanes="1" speed="13.889" priority="2" shape="250.00,1250.00,121.96 250.00,1500.00,123.18">
        <param key="road_class" value="urban"/>
    </edge>
    <edge id="col1_5_r" from="g1_6" to="g1_5" numLanes="1" speed="13.889" priority="2" shape="250.00,1500.00,123.18 250.00,1250.00,121.96">
        <param key="road_class" value="urban"/>
    </edge>
    <edge id="col2_0" from="g2_0" to="g2_1" numLanes="1" speed="8.333" priority="2" shape="500.00,0.00,116.65 500.00,250.00,117.87">
        <param key="road_class" value="urban"/>
    </edge>
    <edge id="col2_0_r" from="g2_1" to="g2_0" numLanes="1" speed="8.333" priority="2" shape="500.00,250.00,117.87 500.00,0.00,116.65">
        <param key="road_class" value="urban"/>
    </edge>
    <edge id="col2_1" from="g2_1" to="g2_2" numLanes="1" speed="13.889" priority="2" shape="500.00,250.00,117.87 500.00,500.00,119.10">
        <param key="road_class" value="urban"/>
    </edge>
    <edge id="col2_1_r" from="g2_2" to="g2_1" numLanes="1" speed="13.889" priority="2" shape="500.00,500.00,119.10 500.00,250.00,117.87">
        <param key="road_class" value="urban"/>
    </edge>
    <edge id="col2_2" from="g2_2" to="g2_3" numLanes="1" speed="13.889" priority="2" shape="500.00,500.00,119.10 500.00,750.00,120.33">
        <param key="road_class" value="urban"/>
    </edge>
    <edge id="col2_2_r" from="g2_3" to="g2_2" numLanes="1" speed="13.889" priority="2" shape="500.00,750.00,120.33 500.00,500.00,119.10">
        <param key="road_class" value="urban"/>
    </edge>
    <edge id="col2_3" from="g2_3" to="g2_4" numLanes="1" speed="8.333" priority="2" shape="500.00,750.00,120.33 500.00,1000.00,121.55">
        <param key="road_class" value="urban"/>
    </edge>
    <edge id="col2_3_r" from="g2_4" to="g2_3" numLanes="1" speed="8.333" priority="2" shape="500.00,1000.00,121.55 500.00,750.00,120.33">
        <param key="road_class" value="urban"/>
    </edge>
    <edge id="col2_4" from="g2_4" to="g2_5" numLanes="1" speed="13.889" priority="2" shape="500.00,1000.00,121.55 500.00,1250.00,122.78">
        <param key="road_class" value="urban"/>
    </edge>
    <edge id="col2_4_r" from="g2_5" to="g2_4" numLanes="1" speed="13.889" priority="2" shape="500.00,1250.00,122.78 500.00,1000.00,121.55">
        <param key="road_class" value="urban"/>
    </edge>
    <edge id="col2_5" from="g2_5" to="g2_6" numLanes="1" speed="8.333" priority="2" shape="500.00,1250.00,122.78 500.00,1500.00,124.01">
        <param key="road_class" value="urban"/>
    </edge>
    <edge id="col2_5_r" from="g2_6" to="g2_5" numLanes="1" speed="8.333" priority="2" shape="500.00,1500.00,124.01 500.00,1250.00,122.78">
        <param key="road_class" value="urban"/>
    </edge>
    <edge id="col3_0" from="g3_0" to="g3_1" numLanes="1" speed="8.333" priority="2" shape="750.00,0.00,117.47 750.00,250.00,118.70">
        <param key="road_class" value="urban"/>
    </edge>
    <edge id="col3_0_r" from="g3_1" to="g3_0" numLanes="1" speed="8.333" priority="2" shape="750.00,250.00,118.70 750.00,0.00,117.47">
        <param key="road_class" value="urban"/>
    </edge>
    <edge id="col3_1" from="g3_1" to="g3_2" numLanes="1" speed="8.333" priority="2" shape="750.00,250.00,118.70 750.00,500.00,119.92">
        <param key="road_class" value="urban"/>
    </edge>
    <edge id="col3_1_r" from="g3_2" to="g3_1" numLanes="1" speed="8.333" priority="2" shape="750.00,500.00,119.92 750.00,250.00,118.70">
        <param key="road_class" value="urban"/>
    </edge>
    <edge id="col3_2" from="g3_2" to="g3_3" numLanes="1" speed="13.889" priority="2" shape="750.00,500.00,119.92 750.00,750.00,121.15">
        <param key="road_class" value="urban"/>
    </edge>
    <edge id="col3_2_r" from="g3_3" to="g3_2" numLanes="1" speed="13.889" priority="2" shape="750.00,750.00,121.15 750.00,500.00,119.92">
        <param key="road_class" value="urban"/>
    </edge>
    <edge id="col3_3" from="g3_3" to="g3_4" numLanes="1" speed="13.889" priority="2" shape="750.00,750.00,121.15 750.00,1000.00,122.38">
        <param key="road_class" value="urban"/>
    </edge>
    <edge id="col3_3_r" from="g3_4" to="g3_3" numLanes="1" speed="13.889" priority="2" shape="750.00,1000.00,122.38 750.00,750.00,121.15">
        <param key="road_class" value="urban"/>
    </edge>
    <edge id="col3_4" from="g3_4" to="g3_5" numLanes="1" speed="8.333" priority="2" shape="750.00,1000.00,122.38 750.00,1250.00,123.60">
        <param key="road_class" value="urban"/>
    </edge>
    <edge id="col3_4_r" from="g3_5" to="g3_4" numLanes="1" speed="8.333" priority="2" shape="750.00,1250.00,123.60 750.00,1000.00,122.38">
        <param key="road_class" value="urban"/>
    </edge>
    <edge id="col3_5" from="g3_5" to="g3_6" numLanes="1" speed="13.889" priority="2" shape="750.00,1250.00,123.60 750.00,1500.00,124.83">
        <param key="road_class" value="urban"/>
    </edge>
    <edge id="col3_5_r" from="g3_6" to="g3_5" numLanes="1" speed="13.889" priority="2" shape="750.00,1500.00,124.83 750.00,1250.00,123.60">
        <param key="road_class" value="urban"/>
    </edge>
    <edge id="col4_0" from="g4_0" to="g4_1" numLanes="1" speed="13.889" priority="2" shape="1000.00,0.00,118.30 1000.00,250.00,119.52">
        <param key="road_class" value="urban"/>
    </edge>
    <edge id="col4_0_r" from="g4_1" to="g4_0" numLanes="1" speed="13.889" priority="2" shape="1000.00,250.00,119.52 1000.00,0.00,118.30">
        <param key="road_class" value="urban"/>
    </edge>
    <edge id="col4_1" from="g4_1" to="g4_2" numLanes="1" speed="8.333" priority="2" shape="1000.00,250.00,119.52 1000.00,500.00,120.75">
        <param key="road_class" value="urban"/>
    </edge>
    <edge id="col4_1_r" from="g4_2" to="g4_1" numLanes="1" speed="8.333" priority="2" shape="1000.00,500.00,120.75 1000.00,250.00,119.52">
        <param key="road_class" value="urban"/>
    </edge>
    <edge id="col4_2" from="g4_2" to="g4_3" numLanes="1" speed="13.889" priority="2" shape="1000.00,500.00,120.75 1000.00,750.00,121.97">
        <param key="road_class" value="urban"/>
    </edge>
    <edge id="col4_2_r" from="g4_3" to="g4_2" numLanes="1" speed="13.889" priority="2" shape="1000.00,750.00,121.97 1000.00,500.00,120.75">
        <param key="road_class" value="urban"/>
    </edge>
    <edge id="col4_3" from="g4_3" to="g4_4" numLanes="1" speed="13.889" priority="2" shape="1000.00,750.00,121.97 1000.00,1000.00,123.20">
        <param key="road_class" value="urban"/>
    </edge>
    <edge id="col4_3_r" from="g4_4" to="g4_3" numLanes="1" speed="13.889" priority="2" shape="1000.00,1000.00,123.20 1000.00,750.00,121.97">
        <param key="road_class" value="urban"/>
    </edge>
    <edge id="col4_4" from="g4_4" to="g4_5" numLanes="1" speed="8.333" priority="2" shape="1000.00,1000.00,123.20 1000.00,1250.00,124.43">
        <param key="road_class" value="urban"/>
    </edge>
    <edge id="col4_4_r" from="g4_5" to="g4_4" numLanes="1" speed="8.333" priority="2" shape="1000.00,1250.00,124.43 1000.00,1000.00,123.20">
        <param key="road_class" value="urban"/>
    </edge>
    <edge id="col4_5" from="g4_5" to="g4_6" numLanes="1" speed="13.889" priority="2" shape="1000.00,1250.00,124.43 1000.00,1500.00,125.65">
        <param key="road_class" value="urban"/>
    </edge>
    <edge id="col4_5_r" from="g4_6" to="g4_5" numLanes="1" speed="13.889" priority="2" shape="1000.00,1500.00,125.65 1000.00,1250.00,124.43">
        <param key="road_class" value="urban"/>
    </edge>
    <edge id="col5_0" from="g5_0" to="g5_1" numLanes="1" speed="13.889" priority="2" shape="1250.00,0.00,119.12 1250.00,250.00,120.35">
        <param key="road_class" value="urban"/>
    </edge>
    <edge id="col5_0_r" from="g5_1" to="g5_0" numLanes="1" speed="13.889" priority="2" shape="1250.00,250.00,120.35 1250.00,0.00,119.12">
        <param key="road_class" value="urban"/>
    </edge>
    <edge id="col5_1" from="g5_1" to="g5_2" numLanes="1" speed="13.889" priority="2" shape="1250.00,250.00,120.35 1250.00,500.00,121.57">
        <param key="road_class" value="urban"/>
    </edge>
    <edge id="col5_1_r" from="g5_2" to="g5_1" numLanes="1" speed="13.889" priority="2" shape="1250.00,500.00,121.57 1250.00,250.00,120.35">
        <param key="road_class" value="urban"/>
    </edge>
    <edge id="col5_2" from="g5_2" to="g5_3" numLanes="1" speed="13.889" priority="2" shape="1250.00,500.00,121.57 1250.00,750.00,122.80">
        <param key="road_class" value="urban"/>
    </edge>
    <edge id="col5_2_r" from="g5_3" to="g5_2" numLanes="1" speed="13.889" priority="2" shape="1250.00,750.00,122.80 1250.00,500.00,121.57">
        <param key="road_class" value="urban"/>
    </edge>
    <edge id="col5_3" from="g5_3" to="g5_4" numLanes="1" speed="8.333" priority="2" shape="1250.00,750.00,122.80 1250.00,1000.00,124.02">
        <param key="road_class" value="urban"/>
    </edge>
    <edge id="col5_3_r" from="g5_4" to="g5_3" numLanes="1" speed="8.333" priority="2" shape="1250.00,1000.00,124.02 1250.00,750.00,122.80">
        <param key="road_class" value="urban"/>
    </edge>
    <edge id="col5_4" from="g5_4" to="g5_5" numLanes="1" speed="13.889" priority="2" shape="1250.00,1000.00,124.02 1250.00,1250.00,125.25">
        <param key="road_class" value="urban"/>
    </edge>
    <edge id="col5_4_r" from="g5_5" to="g5_4" numLanes="1" speed="13.889" priority="2" shape="1250.00,1250.00,125.25 1250.00,1000.00,124.02">
        <param key="road_class" value="urban"/>
    </edge>
    <edge id="col5_5" from="g5_5" to="g5_6" numLanes="1" speed="8.333" priority="2" shape="1250.00,1250.00,125.25 1250.00,1500.00,126.48">
        <param key="road_class" value="urban"/>
    </edge>
    <edge id="col5_5_r" from="g5_6" to="g5_5" numLanes="1" speed="8.333" priority="2" shape="1250.00,1500.00,126.48 1250.00,1250.00,125.25">
        <param key="road_class" value="urban"/>
    </edge>
    <edge id="col6_0" from="g6_0" to="g6_1" numLanes="1" speed="13.889" priority="2" shape="1500.00,0.00,119.94 1500.00,250.00,121.17">
        <param key="road_class" value="urban"/>
    </edge>
    <edge id="col6_0_r" from="g6_1" to="g6_0" numLanes="1" speed="13.889" priority="2" shape="1500.00,250.00,121.17 1500.00,0.00,119.94">
        <param key="road_class" value="urban"/>
    </edge>
    <edge id="col6_1" from="g6_1" to="g6_2" numLanes="1" speed="13.889" priority="2" shape="1500.00,250.00,121.17 1500.00,500.00,122.40">
        <param key="road_class" value="urban"/>
    </edge>
    <edge id="col6_1_r" from="g6_2" to="g6_1" numLanes="1" speed="13.889" priority="2" shape="1500.00,500.00,122.40 1500.00,250.00,121.17">
        <param key="road_class" value="urban"/>
    </edge>
    <edge id="col6_2" from="g6_2" to="g6_3" numLanes="1" speed="8.333" priority="2" shape="1500.00,500.00,122.40 1500.00,750.00,123.62">
        <param key="road_class" value="urban"/>
    </edge>
    <edge id="col6_2_r" from="g6_3" to="g6_2" numLanes="1" speed="8.333" priority="2" shape="1500.00,750.00,123.62 1500.00,500.00,122.40">
        <param key="road_class" value="urban"/>
    </edge>
    <edge id="col6_3" from="g6_3" to="g6_4" numLanes="1" speed="13.889" priority="2" shape="1500.00,750.00,123.62 1500.00,1000.00,124.85">
        <param key="road_class" value="urban"/>
    </edge>
    <edge id="col6_3_r" from="g6_4" to="g6_3" numLanes="1" speed="13.889" priority="2" shape="1500.00,1000.00,124.85 1500.00,750.00,123.62">
        <param key="road_class" value="urban"/>
    </edge>
    <edge id="col6_4" from="g6_4" to="g6_5" numLanes="1" speed="8.333" priority="2" shape="1500.00,1000.00,124.85 1500.00,1250.00,126.07">
        <param key="road_class" value="urban"/>
    </edge>
    <edge id="col6_4_r" from="g6_5" to="g6_4" numLanes="1" speed="8.333" priority="2" shape="1500.00,1250.00,126.07 1500.00,1000.00,124.85">
        <param key="road_class" value="urban"/>
    </edge>
    <edge id="col6_5" from="g6_5" to="g6_6" numLanes="1" speed="13.889" priority="2" shape="1500.00,1250.00,126.07 1500.00,1500.00,127.30">
        <param key="road_class" value="urban"/>
    </edge>
    <edge id="col6_5_r" from="g6_6" to="g6_5" numLanes="1" speed="13.889" priority="2" shape="1500.00,1500.00,127.30 1500.00,1250.00,126.07">
        <param key="road_class" value="urban"/>
    </edge>
    <edge id="col7_0" from="g7_0" to="g7_1" numLanes="1" speed="13.889" priority="3" shape="1750.00,0.00,120.77 1750.00,250.00,121.99">
        <param key="road_class" value="urban"/>
    </edge>
    <edge id="col7_0_r" from="g7_1" to="g7_0" numLanes="1" speed="13.889" priority="3" shape="1750.00,250.00,121.99 1750.00,0.00,120.77">
        <param key="road_class" value="urban"/>
    </edge>
    <edge id="col7_1" from="g7_1" to="g7_2" numLanes="1" speed="13.889" priority="3" shape="1750.00,250.00,121.99 1750.00,500.00,123.22">
        <param key="road_class" value="urban"/>
    </edge>
    <edge id="col7_1_r" from="g7_2" to="g7_1" numLanes="1" speed="13.889" priority="3" shape="1750.00,500.00,123.22 1750.00,250.00,121.99">
        <param key="road_class" value="urban"/>
    </edge>
    <edge id="col7_2" from="g7_2" to="g7_3" numLanes="1" speed="13.889" priority="3" shape="1750.00,500.00,123.22 1750.00,750.00,124.45">
        <param key="road_class" value="urban"/>
    </edge>
    <edge id="col7_2_r" from="g7_3" to="g7_2" numLanes="1" speed="13.889" priority="3" shape="1750.00,750.00,124.45 1750.00,500.00,123.22">
        <param key="road_class" value="urban"/>
    </edge>
    <edge id="col7_3" from="g7_3" to="g7_4" numLanes="1" speed="13.889" priority="3" shape="1750.00,750.00,124.45 1750.00,1000.00,125.67">
        <param key="road_class" value="urban"/>
    </edge>
    <edge id="col7_3_r" from="g7_4" to="g7_3" numLanes="1" speed="13.889" priority="3" shape="1750.00,1000.00,125.67 1750.00,750.00,124.45">
        <param key="road_class" value="urban"/>
    </edge>
    <edge id="col7_4" from="g7_4" to="g7_5" numLanes="1" speed="13.889" priority="3" shape="1750.00,1000.00,125.67 1750.00,1250.00,126.90">
        <param key="road_class" value="urban"/>
    </edge>
    <edge id="col7_4_r" from="g7_5" to="g7_4" numLanes="1" speed="13.889" priority="3" shape="1750.00,1250.00,126.90 1750.00,1000.00,125.67">
        <param key="road_class" value="urban"/>
    </edge>
    <edge id="col7_5" from="g7_5" to="g7_6" numLanes="1" speed="13.889" priority="3" shape="1750.00,1250.00,126.90 1750.00,1500.00,128.12">
        <param key="road_class" value="urban"/>
    </edge>
    <edge id="col7_5_r" from="g7_6" to="g7_5" numLanes="1" speed="13.889" priority="3" shape="1750.00,1500.00,128.12 1750.00,1250.00,126.90">
        <param key="road_class" value="urban"/>
    </edge>
    <edge id="exit_link" from="g7_6" to="city_exit" numLanes="1" speed="13.889" priority="3" shape="1750.00,1500.00,128.12 1950.00,1700.00,129.12">
        <param key="road_class" value="urban"/>
    </edge>
    <edge id="exit_link_r" from="city_exit" to="g7_6" numLanes="1" speed="13.889" priority="3" shape="1950.00,1700.00,129.12 1750.00,1500.00,128.12">
        <param key="road_class" value="urban"/>
    </edge>
    <edge id="exit_road" from="city_exit" to="r0" numLanes="1" speed="13.889" priority="4" shape="1950.00,1700.00,129.12 2583.57,3102.64,128.12">
        <param key="road_class" value="suburban"/>
    </edge>
    <edge id="exit_road_r" from="r0" to="city_exit" numLanes="1" speed="13.889" priority="4" shape="2583.57,3102.64,128.12 1950.00,1700.00,129.12">
        <param key="road_class" value="suburban"/>
    </edge>
    <edge id="rural0" from="r0" to="r1" numLanes="1" speed="13.889" priority="4" shape="2583.57,3102.64,128.12 2633.28,3108.04,128.14 2683.14,3112.31,128.20 2733.15,3115.55,128.31 2783.31,3117.90,128.45 2833.59,3119.58,128.63 2883.97,3120.82,128.85 2934.42,3121.90,129.10 2984.88,3123.11,129.40 3035.33,3124.75,129.73 3085.71,3127.09,130.11 3135.97,3130.41,130.51 3186.08,3134.92,130.96 3235.97,3140.81,131.43 3285.64,3148.19,131.94 3335.02,3157.14,132.49 3384.14,3167.66,133.06 3432.97,3179.68,133.67 3481.51,3193.09,134.30 3529.81,3207.70,134.97 3577.86,3223.31,135.65 3625.74,3239.64,136.37 3673.47,3256.42,137.11 3721.12,3273.35,137.87 3768.75,3290.15,138.65 3816.41,3306.54,139.45 3864.17,3322.27,140.26 3912.08,3337.14,141.10 3960.19,3350.99,141.94 4008.52,3363.72,142.80 4057.12,3375.29,143.67 4105.97,3385.73,144.55 4155.08,3395.11,145.44 4204.42,3403.58,146.33 4253.97,3411.33,147.23 4303.67,3418.60,148.12">
        <param key="road_class" value="suburban"/>
    </edge>
    <edge id="rural0_r" from="r1" to="r0" numLanes="1" speed="13.889" priority="4" shape="4303.67,3418.60,148.12 4253.97,3411.33,147.23 4204.42,3403.58,146.33 4155.08,3395.11,145.44 4105.97,3385.73,144.55 4057.12,3375.29,143.67 4008.52,3363.72,142.80 3960.19,3350.99,141.94 3912.08,3337.14,141.10 3864.17,3322.27,140.26 3816.41,3306.54,139.45 3768.75,3290.15,138.65 3721.12,3273.35,137.87 3673.47,3256.42,137.11 3625.74,3239.64,136.37 3577.86,3223.31,135.65 3529.81,3207.70,134.97 3481.51,3193.09,134.30 3432.97,3179.68,133.67 3384.14,3167.66,133.06 3335.02,3157.14,132.49 3285.64,3148.19,131.94 3235.97,3140.81,131.43 3186.08,3134.92,130.96 3135.97,3130.41,130.51 3085.71,3127.09,130.11 3035.33,3124.75,129.73 2984.88,3123.11,129.40 2934.42,3121.90,129.10 2883.97,3120.82,128.85 2833.59,3119.58,128.63 2783.31,3117.90,128.45 2733.15,3115.55,128.31 2683.14,3112.31,128.20 2633.28,3108.04,128.14 2583.57,3102.64,128.12">
        <param key="road_class" value="suburban"/>
    </edge>
    <edge id="rural1" from="r1" to="r2" numLanes="1" speed="19.444" priority="4" shape="4303.67,3418.60,148.12 4352.33,3430.12,149.02 4401.28,3440.54,149.92 4450.50,3449.96,150.81 4499.98,3458.53,151.70 4549.66,3466.44,152.57 4599.50,3473.95,153.45 4649.41,3481.31,154.30 4699.34,3488.82,155.15 4749.20,3496.75,155.98 4798.89,3505.39,156.80 4848.35,3514.99,157.60 4897.50,3525.75,158.38 4946.27,3537.87,159.14 4994.62,3551.46,159.88 5042.49,3566.57,160.59 5089.90,3583.21,161.28 5136.82,3601.32,161.95 5183.29,3620.77,162.58 5229.34,3641.40,163.19 5275.03,3662.99,163.76 5320.44,3685.29,164.30 5365.65,3708.03,164.82 5410.75,3730.91,165.29 5455.84,3753.67,165.74 5501.01,3776.04,166.14 5546.35,3797.77,166.52 5591.95,3818.68,166.85 5637.86,3838.61,167.15 5684.15,3857.48,167.40 5730.83,3875.23,167.62 5777.92,3891.90,167.80 5825.39,3907.57,167.94 5873.22,3922.38,168.04 5921.33,3936.52,168.10 5969.66,3950.20,168.12">
        <param key="road_class" value="suburban"/>
    </edge>
    <edge id="rural1_r" from="r2" to="r1" numLanes="1" speed="19.444" priority="4" shape="5969.66,3950.20,168.12 5921.33,3936.52,168.10 5873.22,3922.38,168.04 5825.39,3907.57,167.94 5777.92,3891.90,167.80 5730.83,3875.23,167.62 5684.15,3857.48,167.40 5637.86,3838.61,167.15 5591.95,3818.68,166.85 5546.35,3797.77,166.52 5501.01,3776.04,166.14 5455.84,3753.67,165.74 5410.75,3730.91,165.29 5365.65,3708.03,164.82 5320.44,3685.29,164.30 5275.03,3662.99,163.76 5229.34,3641.40,163.19 5183.29,3620.77,162.58 5136.82,3601.32,161.95 5089.90,3583.21,161.28 5042.49,3566.57,160.59 4994.62,3551.46,159.88 4946.27,3537.87,159.14 4897.50,3525.75,158.38 4848.35,3514.99,157.60 4798.89,3505.39,156.80 4749.20,3496.75,155.98 4699.34,3488.82,155.15 4649.41,3481.31,154.30 4599.50,3473.95,153.45 4549.66,3466.44,152.57 4499.98,3458.53,151.70 4450.50,3449.96,150.81 4401.28,3440.54,149.92 4352.33,3430.12,149.02 4303.67,3418.60,148.12">
        <param key="road_class" value="suburban"/>
    </edge>
    <edge id="rural2" from="r2" to="r3" numLanes="1" speed="27.778" priority="4" shape="5969.66,3950.20,168.12 6017.07,3968.24,168.12 6064.90,3985.27,168.12 6113.12,4001.37,168.12 6161.69,4016.69,168.12 6210.54,4031.41,168.12 6259.59,4045.77,168.12 6308.73,4060.02,168.12 6357.86,4074.42,168.12 6406.86,4089.25,168.12 6455.61,4104.77,168.12 6503.99,4121.22,168.12 6551.90,4138.79,168.12 6599.25,4157.65,168.12 6645.99,4177.92,168.12 6692.07,4199.64,168.12 6737.45,4222.82,168.12 6782.16,4247.40,168.12 6826.23,4273.27,168.12 6869.73,4300.26,168.12 6912.73,4328.17,168.12 6955.33,4356.76,168.12 6997.67,4385.78,168.12 7039.87,4414.97,168.12 7082.06,4444.05,168.12 7124.37,4472.77,168.12 7166.92,4500.92,168.12 7209.82,4528.30,168.12 7253.16,4554.78,168.12 7297.00,4580.25,168.12 7341.38,4604.69,168.12 7386.30,4628.10,168.12 7431.74,4650.57,168.12 7477.65,4672.21,168.12 7523.95,4693.19,168.12 7570.53,4713.72,168.12 7617.27,4734.04,168.12">
        <param key="road_class" value="suburban"/>
    </edge>
    <edge id="rural2_r" from="r3" to="r2" numLanes="1" speed="27.778" priority="4" shape="7617.27,4734.04,168.12 7570.53,4713.72,168.12 7523.95,4693.19,168.12 7477.65,4672.21,168.12 7431.74,4650.57,168.12 7386.30,4628.10,168.12 7341.38,4604.69,168.12 7297.00,4580.25,168.12 7253.16,4554.78,168.12 7209.82,4528.30,168.12 7166.92,4500.92,168.12 7124.37,4472.77,168.12 7082.06,4444.05,168.12 7039.87,4414.97,168.12 6997.67,4385.78,168.12 6955.33,4356.76,168.12 6912.73,4328.17,168.12 6869.73,4300.26,168.12 6826.23,4273.27,168.12 6782.16,4247.40,168.12 6737.45,4222.82,168.12 6692.07,4199.64,168.12 6645.99,4177.92,168.12 6599.25,4157.65,168.12 6551.90,4138.79,168.12 6503.99,4121.22,168.12 6455.61,4104.77,168.12 6406.86,4089.25,168.12 6357.86,4074.42,168.12 6308.73,4060.02,168.12 6259.59,4045.77,168.12 6210.54,4031.41,168.12 6161.69,4016.69,168.12 6113.12,4001.37,168.12 6064.90,3985.27,168.12 6017.07,3968.24,168.12 5969.66,3950.20,168.12">
        <param key="road_class" value="suburban"/>
    </edge>
    <edge id="rural3" from="r3" to="r4" numLanes="1" speed="19.444" priority="4" shape="7617.27,4734.04,168.12 7661.78,4758.36,168.12 7706.86,4781.71,168.12 7752.46,4804.18,168.12 7798.52,4825.90,168.12 7844.95,4847.05,168.12 7891.63,4867.85,168.12 7938.42,4888.52,168.12 7985.19,4909.32,168.12 8031.77,4930.50,168.12 8078.02,4952.29,168.12 8123.80,4974.93,168.12 8168.98,4998.60,168.12 8213.46,5023.44,168.12 8257.14,5049.56,168.12 8300.01,5077.01,168.12 8342.02,5105.78,168.12 8383.22,5135.82,168.12 8423.63,5167.03,168.12 8463.36,5199.24,168.12 8502.52,5232.28,168.12 8541.24,5265.92,168.12 8579.67,5299.92,168.12 8617.98,5334.02,168.12 8656.33,5367.99,168.12 8694.88,5401.58,168.12 8733.79,5434.60,168.12 8773.17,5466.86,168.12 8813.13,5498.23,168.12 8853.74,5528.62,168.12 8895.04,5557.99,168.12 8937.03,5586.37,168.12 8979.68,5613.80,168.12 9022.92,5640.42,168.12 9066.64,5666.37,168.12 9110.72,5691.85,168.12 9155.01,5717.07,168.12">
        <param key="road_class" value="suburban"/>
    </edge>
    <edge id="rural3_r" from="r4" to="r3" numLanes="1" speed="19.444" priority="4" shape="9155.01,5717.07,168.12 9110.72,5691.85,168.12 9066.64,5666.37,168.12 9022.92,5640.42,168.12 8979.68,5613.80,168.12 8937.03,5586.37,168.12 8895.04,5557.99,168.12 8853.74,5528.62,168.12 8813.13,5498.23,168.12 8773.17,5466.86,168.12 8733.79,5434.60,168.12 8694.88,5401.58,168.12 8656.33,5367.99,168.12 8617.98,5334.02,168.12 8579.67,5299.92,168.12 8541.24,5265.92,168.12 8502.52,5232.28,168.12 8463.36,5199.24,168.12 8423.63,5167.03,168.12 8383.22,5135.82,168.12 8342.02,5105.78,168.12 8300.01,5077.01,168.12 8257.14,5049.56,168.12 8213.46,5023.44,168.12 8168.98,4998.60,168.12 8123.80,4974.93,168.12 8078.02,4952.29,168.12 8031.77,4930.50,168.12 7985.19,4909.32,168.12 7938.42,4888.52,168.12 7891.63,4867.85,168.12 7844.95,4847.05,168.12 7798.52,4825.90,168.12 7752.46,4804.18,168.12 7706.86,4781.71,168.12 7661.78,4758.36,168.12 7617.27,4734.04,168.12">
        <param key="road_class" value="suburban"/>
    </edge>
    <edge id="rural4" from="r4" to="r5" numLanes="1" speed="27.778" priority="4" shape="9155.01,5717.07,168.12 9196.70,5745.97,168.12 9239.08,5773.91,168.13 9282.11,5800.96,168.19 9325.71,5827.26,168.32 9369.76,5852.96,168.52 9414.13,5878.27,168.79 9458.65,5903.39,169.12 9503.17,5928.56,169.52 9547.49,5954.03,169.99 9591.46,5980.01,170.52 9634.92,6006.70,171.12 9677.71,6034.30,171.77 9719.75,6062.93,172.49 9760.93,6092.71,173.27 9801.22,6123.67,174.11 9840.60,6155.81,175.00 9879.11,6189.09,175.95 9916.82,6223.42,176.95 9953.82,6258.63,178.01 9990.26,6294.57,179.11 10026.27,6331.02,180.26 10062.05,6367.75,181.46 10097.76,6404.53,182.70 10133.59,6441.13,183.98 10169.72,6477.32,185.30 10206.30,6512.90,186.66 10243.48,6547.71,188.05 10281.35,6581.60,189.47 10319.99,6614.50,190.92 10359.43,6646.37,192.39 10399.68,6677.22,193.89 10440.68,6707.11,195.40 10482.36,6736.15,196.93 10524.60,6764.48,198.48 10567.26,6792.28,200.04 10610.19,6819.77,201.61">
        <param key="road_class" value="suburban"/>
    </edge>
    <edge id="rural4_r" from="r5" to="r4" numLanes="1" speed="27.778" priority="4" shape="10610.19,6819.77,201.61 10567.26,6792.28,200.04 10524.60,6764.48,198.48 10482.36,6736.15,196.93 10440.68,6707.11,195.40 10399.68,6677.22,193.89 10359.43,6646.37,192.39 10319.99,6614.50,190.92 10281.35,6581.60,189.47 10243.48,6547.71,188.05 10206.30,6512.90,186.66 10169.72,6477.32,185.30 10133.59,6441.13,183.98 10097.76,6404.53,182.70 10062.05,6367.75,181.46 10026.27,6331.02,180.26 9990.26,6294.57,179.11 9953.82,6258.63,178.01 9916.82,6223.42,176.95 9879.11,6189.09,175.95 9840.60,6155.81,175.00 9801.22,6123.67,174.11 9760.93,6092.71,173.27 9719.75,6062.93,172.49 9677.71,6034.30,171.77 9634.92,6006.70,171.12 9591.46,5980.01,170.52 9547.49,5954.03,169.99 9503.17,5928.56,169.52 9458.65,5903.39,169.12 9414.13,5878.27,168.79 9369.76,5852.96,168.52 9325.71,5827.26,168.32 9282.11,5800.96,168.19 9239.08,5773.91,168.13 9196.70,5745.97,168.12 9155.01,5717.07,168.12">
        <param key="road_class" value="suburban"/>
    </edge>
    <edge id="rural5" from="r5" to="r6" numLanes="1" speed="27.778" priority="4" shape="10610.19,6819.77,201.61 10650.36,6850.75,203.18 10691.32,6880.73,204.75 10733.01,6909.80,206.32 10775.34,6938.08,207.89 10818.18,6965.72,209.46 10861.38,6992.91,211.01 10904.79,7019.86,212.55 10948.20,7046.81,214.07 10991.45,7073.98,215.58 11034.35,7101.59,217.07 11076.74,7129.85,218.53 11118.48,7158.93,219.97 11159.44,7188.98,221.37 11199.55,7220.09,222.75 11238.76,7252.32,224.09 11277.06,7285.66,225.39 11314.50,7320.09,226.65 11351.13,7355.50,227.87 11387.06,7391.75,229.05 11422.44,7428.69,230.18 11457.42,7466.10,231.26 11492.19,7503.77,232.29 11526.92,7541.47,233.27 11561.80,7578.98,234.20 11597.00,7616.06,235.06 11632.70,7652.53,235.87 11669.03,7688.23,236.63 11706.08,7723.02,237.32 11743.94,7756.83,237.94 11782.63,7789.61,238.51 11822.15,7821.39,239.01 11862.45,7852.22,239.45 11903.45,7882.20,239.82 11945.03,7911.50,240.12 11987.04,7940.28,240.36 12029.32,7968.76,240.52">
        <param key="road_class" value="suburban"/>
    </edge>
    <edge id="rural5_r" from="r6" to="r5" numLanes="1" speed="27.778" priority="4" shape="12029.32,7968.76,240.52 11987.04,7940.28,240.36 11945.03,7911.50,240.12 11903.45,7882.20,239.82 11862.45,7852.22,239.45 11822.15,7821.39,239.01 11782.63,7789.61,238.51 11743.94,7756.83,237.94 11706.08,7723.02,237.32 11669.03,7688.23,236.63 11632.70,7652.53,235.87 11597.00,7616.06,235.06 11561.80,7578.98,234.20 11526.92,7541.47,233.27 11492.19,7503.77,232.29 11457.42,7466.10,231.26 11422.44,7428.69,230.18 11387.06,7391.75,229.05 11351.13,7355.50,227.87 11314.50,7320.09,226.65 11277.06,7285.66,225.39 11238.76,7252.32,224.09 11199.55,7220.09,222.75 11159.44,7188.98,221.37 11118.48,7158.93,219.97 11076.74,7129.85,218.53 11034.35,7101.59,217.07 10991.45,7073.98,215.58 10948.20,7046.81,214.07 10904.79,7019.86,212.55 10861.38,6992.91,211.01 10818.18,6965.72,209.46 10775.34,6938.08,207.89 10733.01,6909.80,206.32 10691.32,6880.73,204.75 10650.36,6850.75,203.18 10610.19,6819.77,201.61">
        <param key="road_class" value="suburban"/>
    </edge>
    <edge id="rural6" from="r6" to="r7" numLanes="1" speed="22.222" priority="4" shape="12029.32,7968.76,240.52 12068.75,8000.67,240.62 12108.99,8031.61,240.66 12149.97,8061.68,240.66 12191.59,8090.98,240.66 12233.74,8119.68,240.66 12276.25,8147.97,240.66 12318.95,8176.05,240.66 12361.65,8204.16,240.66 12404.16,8232.52,240.66 12446.29,8261.35,240.66 12487.87,8290.85,240.66 12528.76,8321.20,240.66 12568.82,8352.53,240.66 12607.96,8384.94,240.66 12646.13,8418.48,240.66 12683.32,8453.15,240.66 12719.56,8488.92,240.66 12754.92,8525.69,240.66 12789.50,8563.32,240.66 12823.44,8601.65,240.66 12856.90,8640.48,240.66 12890.06,8679.61,240.66 12923.13,8718.81,240.66 12956.28,8757.87,240.66 12989.70,8796.57,240.66 13023.57,8834.73,240.66 13058.03,8872.21,240.66 13093.20,8908.87,240.66 13129.14,8944.66,240.66 13165.91,8979.54,240.66 13203.49,9013.53,240.66 13241.84,9046.71,240.66 13280.87,9079.16,240.66 13320.46,9111.05,240.66 13360.46,9142.55,240.66 13400.67,9173.86,240.66">
        <param key="road_class" value="suburban"/>
    </edge>
    <edge id="rural6_r" from="r7" to="r6" numLanes="1" speed="22.222" priority="4" shape="13400.67,9173.86,240.66 13360.46,9142.55,240.66 13320.46,9111.05,240.66 13280.87,9079.16,240.66 13241.84,9046.71,240.66 13203.49,9013.53,240.66 13165.91,8979.54,240.66 13129.14,8944.66,240.66 13093.20,8908.87,240.66 13058.03,8872.21,240.66 13023.57,8834.73,240.66 12989.70,8796.57,240.66 12956.28,8757.87,240.66 12923.13,8718.81,240.66 12890.06,8679.61,240.66 12856.90,8640.48,240.66 12823.44,8601.65,240.66 12789.50,8563.32,240.66 12754.92,8525.69,240.66 12719.56,8488.92,240.66 12683.32,8453.15,240.66 12646.13,8418.48,240.66 12607.96,8384.94,240.66 12568.82,8352.53,240.66 12528.76,8321.20,240.66 12487.87,8290.85,240.66 12446.29,8261.35,240.66 12404.16,8232.52,240.66 12361.65,8204.16,240.66 12318.95,8176.05,240.66 12276.25,8147.97,240.66 12233.74,8119.68,240.66 12191.59,8090.98,240.66 12149.97,8061.68,240.66 12108.99,8031.61,240.66 12068.75,8000.67,240.62 12029.32,7968.76,240.52">
        <param key="road_class" value="suburban"/>
    </edge>
    <edge id="rural7" from="r7" to="r8" numLanes="1" speed="27.778" priority="4" shape="13400.67,9173.86,240.66 13437.75,9208.48,240.66 13475.62,9242.28,240.60 13514.22,9275.36,240.23 13553.46,9307.82,239.54 13593.19,9339.83,238.58 13633.25,9371.56,237.38 13673.45,9403.22,236.02 13713.58,9435.00,234.55 13753.43,9467.14,233.06 13792.78,9499.82,231.62 13831.46,9533.23,230.30 13869.27,9567.52,229.18 13906.08,9602.82,228.31 13941.77,9639.20,227.73 13976.29,9676.70,227.48 14009.59,9715.31,227.47 14041.72,9754.99,227.47 14072.75,9795.65,227.47 14102.78,9837.15,227.47 14131.96,9879.35,227.47 14160.47,9922.05,227.47 14188.51,9965.07,227.47 14216.30,10008.22,227.47 14244.06,10051.30,227.47 14272.00,10094.13,227.47 14300.32,10136.57,227.47 14329.18,10178.47,227.47 14358.71,10219.75,227.47 14389.02,10260.36,227.47 14420.15,10300.27,227.47 14452.10,10339.53,227.47 14484.83,10378.20,227.47 14518.22,10416.37,227.47 14552.14,10454.19,227.47 14586.42,10491.79,227.47 14620.84,10529.37,227.47">
        <param key="road_class" value="suburban"/>
    </edge>
    <edge id="rural7_r" from="r8" to="r7" numLanes="1" speed="27.778" priority="4" shape="14620.84,10529.37,227.47 14586.42,10491.79,227.47 14552.14,10454.19,227.47 14518.22,10416.37,227.47 14484.83,10378.20,227.47 14452.10,10339.53,227.47 14420.15,10300.27,227.47 14389.02,10260.36,227.47 14358.71,10219.75,227.47 14329.18,10178.47,227.47 14300.32,10136.57,227.47 14272.00,10094.13,227.47 14244.06,10051.30,227.47 14216.30,10008.22,227.47 14188.51,9965.07,227.47 14160.47,9922.05,227.47 14131.96,9879.35,227.47 14102.78,9837.15,227.47 14072.75,9795.65,227.47 14041.72,9754.99,227.47 14009.59,9715.31,227.47 13976.29,9676.70,227.48 13941.77,9639.20,227.73 13906.08,9602.82,228.31 13869.27,9567.52,229.18 13831.46,9533.23,230.30 13792.78,9499.82,231.62 13753.43,9467.14,233.06 13713.58,9435.00,234.55 13673.45,9403.22,236.02 13633.25,9371.56,237.38 13593.19,9339.83,238.58 13553.46,9307.82,239.54 13514.22,9275.36,240.23 13475.62,9242.28,240.60 13437.75,9208.48,240.66 13400.67,9173.86,240.66">
        <param key="road_class" value="suburban"/>
    </edge>
    <edge id="rural8" from="r8" to="r9" numLanes="1" speed="27.778" priority="4" shape="14620.84,10529.37,227.47 14651.50,10569.79,227.47 14682.95,10609.64,227.47 14715.14,10649.01,227.47 14747.94,10687.99,227.47 14781.19,10726.73,227.47 14814.72,10765.38,227.47 14848.28,10804.10,227.47 14881.64,10843.06,227.47 14914.54,10882.42,227.47 14946.74,10922.33,227.47 14978.01,10962.94,227.47 15008.14,11004.35,227.47 15036.95,11046.62,227.47 15064.30,11089.81,227.47 15090.14,11133.93,227.47 15114.43,11178.97,227.47 15137.20,11224.85,227.47 15158.51,11271.49,227.47 15178.52,11318.78,227.47 15197.39,11366.59,227.47 15215.34,11414.80,227.47 15232.61,11463.24,227.47 15249.45,11511.77,227.47 15266.12,11560.25,227.47 15282.87,11608.57,227.47 15299.94,11656.63,227.47 15317.52,11704.34,227.47 15335.78,11751.66,227.47 15354.82,11798.57,227.47 15374.69,11845.07,227.47 15395.40,11891.20,227.47 15416.88,11937.02,227.47 15439.03,11982.60,227.47 15461.66,12028.05,227.47 15484.58,12073.46,227.47 15507.53,12118.95,227.47">
        <param key="road_class" value="suburban"/>
    </edge>
    <edge id="rural8_r" from="r9" to="r8" numLanes="1" speed="27.778" priority="4" shape="15507.53,12118.95,227.47 15484.58,12073.46,227.47 15461.66,12028.05,227.47 15439.03,11982.60,227.47 15416.88,11937.02,227.47 15395.40,11891.20,227.47 15374.69,11845.07,227.47 15354.82,11798.57,227.47 15335.78,11751.66,227.47 15317.52,11704.34,227.47 15299.94,11656.63,227.47 15282.87,11608.57,227.47 15266.12,11560.25,227.47 15249.45,11511.77,227.47 15232.61,11463.24,227.47 15215.34,11414.80,227.47 15197.39,11366.59,227.47 15178.52,11318.78,227.47 15158.51,11271.49,227.47 15137.20,11224.85,227.47 15114.43,11178.97,227.47 15090.14,11133.93,227.47 15064.30,11089.81,227.47 15036.95,11046.62,227.47 15008.14,11004.35,227.47 14978.01,10962.94,227.47 14946.74,10922.33,227.47 14914.54,10882.42,227.47 14881.64,10843.06,227.47 14848.28,10804.10,227.47 14814.72,10765.38,227.47 14781.19,10726.73,227.47 14747.94,10687.99,227.47 14715.14,10649.01,227.47 14682.95,10609.64,227.47 14651.50,10569.79,227.47 14620.84,10529.37,227.47">
        <param key="road_class" value="suburban"/>
    </edge>
    <edge id="rural9" from="r9" to="r10" numLanes="1" speed="22.222" priority="4" shape="15507.53,12118.95,227.47 15528.01,12167.24,227.47 15551.83,12214.37,227.47 15577.85,12260.85,227.47 15604.41,12307.34,227.47 15629.53,12354.50,227.47 15651.33,12402.88,227.47 15668.34,12452.87,227.47 15679.76,12504.56,227.47 15685.60,12557.79,227.47 15686.73,12612.13,227.47 15684.75,12667.05,227.47">
        <param key="road_class" value="suburban"/>
    </edge>
    <edge id="rural9_r" from="r10" to="r9" numLanes="1" speed="22.222" priority="4" shape="15684.75,12667.05,227.47 15686.73,12612.13,227.47 15685.60,12557.79,227.47 15679.76,12504.56,227.47 15668.34,12452.87,227.47 15651.33,12402.88,227.47 15629.53,12354.50,227.47 15604.41,12307.34,227.47 15577.85,12260.85,227.47 15551.83,12214.37,227.47 15528.01,12167.24,227.47 15507.53,12118.95,227.47">
        <param key="road_class" value="suburban"/>
    </edge>
    <edge id="rural10" from="r10" to="r11" numLanes="1" speed="13.889" priority="4" shape="15684.75,12667.05,227.47 15697.46,12715.41,227.47 15709.73,12763.88,227.47 15721.57,12812.46,227.47 15732.97,12861.14,227.47 15743.93,12909.93,227.47 15754.45,12958.81,227.47 15764.53,13007.78,227.47 15774.17,13056.84,227.47 15783.36,13105.99,227.52 15792.11,13155.22,227.68 15800.42,13204.52,227.93 15808.29,13253.90,228.28 15815.72,13303.34,228.72 15822.70,13352.85,229.26">
        <param key="road_class" value="urban"/>
    </edge>
    <edge id="rural10_r" from="r11" to="r10" numLanes="1" speed="13.889" priority="4" shape="15822.70,13352.85,229.26 15815.72,13303.34,228.72 15808.29,13253.90,228.28 15800.42,13204.52,227.93 15792.11,13155.22,227.68 15783.36,13105.99,227.52 15774.17,13056.84,227.47 15764.53,13007.78,227.47 15754.45,12958.81,227.47 15743.93,12909.93,227.47 15732.97,12861.14,227.47 15721.57,12812.46,227.47 15709.73,12763.88,227.47 15697.46,12715.41,227.47 15684.75,12667.05,227.47">
        <param key="road_class" value="urban"/>
    </edge>
    <edge id="rural11" from="r11" to="r12" numLanes="1" speed="13.889" priority="4" shape="15822.70,13352.85,229.26 15829.24,13402.42,229.90 15835.34,13452.05,230.62 15841.00,13501.73,231.44 15846.21,13551.46,232.34 15850.99,13601.23,233.34 15855.33,13651.04,234.41 15859.24,13700.89,235.57 15862.71,13750.76,236.80 15865.74,13800.67,238.11 15868.35,13850.60,239.49 15870.52,13900.56,240.93 15872.27,13950.53,242.44 15873.59,14000.51,244.02 15874.49,14050.50,245.64">
        <param key="road_class" value="urban"/>
    </edge>
    <edge id="rural11_r" from="r12" to="r11" numLanes="1" speed="13.889" priority="4" shape="15874.49,14050.50,245.64 15873.59,14000.51,244.02 15872.27,13950.53,242.44 15870.52,13900.56,240.93 15868.35,13850.60,239.49 15865.74,13800.67,238.11 15862.71,13750.76,236.80 15859.24,13700.89,235.57 15855.33,13651.04,234.41 15850.99,13601.23,233.34 15846.21,13551.46,232.34 15841.00,13501.73,231.44 15835.34,13452.05,230.62 15829.24,13402.42,229.90 15822.70,13352.85,229.26">
        <param key="road_class" value="urban"/>
    </edge>
    <edge id="rural12" from="r12" to="r13" numLanes="1" speed="22.222" priority="4" shape="15874.49,14050.50,245.64 15875.70,14101.27,247.35 15877.89,14152.06,249.11 15880.96,14202.91,250.91 15884.74,14253.82,252.75 15888.99,14304.83,254.63 15893.44,14355.94,256.53 15897.78,14407.15,258.46 15901.69,14458.43,260.42 15904.84,14509.78,262.39 15906.93,14561.16,264.36 15907.67,14612.50,266.35 15906.83,14663.80,268.33 15904.25,14714.99,270.31 15899.81,14766.00,272.27 15893.47,14816.82,274.22 15885.28,14867.43,276.15 15875.35,14917.76,278.06 15863.85,14967.83,279.93 15851.01,15017.66,281.77 15837.12,15067.22,283.56 15822.48,15116.58,285.31 15807.42,15165.77,287.01 15792.29,15214.84,288.66 15777.38,15263.86,290.25 15762.99,15312.88,291.77 15749.36,15361.97,293.23 15736.68,15411.19,294.62 15725.05,15460.58,295.93 15714.54,15510.18,297.17 15705.12,15560.02,298.32 15696.70,15610.09,299.39 15689.13,15660.40,300.38 15682.18,15710.89,301.27">
        <param key="road_class" value="suburban"/>
    </edge>
    <edge id="rural12_r" from="r13" to="r12" numLanes="1" speed="22.222" priority="4" shape="15682.18,15710.89,301.27 15689.13,15660.40,300.38 15696.70,15610.09,299.39 15705.12,15560.02,298.32 15714.54,15510.18,297.17 15725.05,15460.58,295.93 15736.68,15411.19,294.62 15749.36,15361.97,293.23 15762.99,15312.88,291.77 15777.38,15263.86,290.25 15792.29,15214.84,288.66 15807.42,15165.77,287.01 15822.48,15116.58,285.31 15837.12,15067.22,283.56 15851.01,15017.66,281.77 15863.85,14967.83,279.93 15875.35,14917.76,278.06 15885.28,14867.43,276.15 15893.47,14816.82,274.22 15899.81,14766.00,272.27 15904.25,14714.99,270.31 15906.83,14663.80,268.33 15907.67,14612.50,266.35 15906.93,14561.16,264.36 15904.84,14509.78,262.39 15901.69,14458.43,260.42 15897.78,14407.15,258.46 15893.44,14355.94,256.53 15888.99,14304.83,254.63 15884.74,14253.82,252.75 15880.96,14202.91,250.91 15877.89,14152.06,249.11 15875.70,14101.27,247.35 15874.49,14050.50,245.64">
        <param key="road_class" value="suburban"/>
    </edge>
    <edge id="rural13" from="r13" to="r14" numLanes="1" speed="19.444" priority="4" shape="15682.18,15710.89,301.27 15671.09,15760.39,302.07 15660.97,15810.14,302.78 15651.72,15860.14,303.39 15643.20,15910.37,303.91 15635.21,15960.78,304.33 15627.53,16011.34,304.64 15619.88,16061.97,304.86 15612.01,16112.60,304.98 15603.61,16163.15,305.00 15594.43,16213.53,305.00 15584.24,16263.65,305.00 15572.80,16313.45,305.00 15559.96,16362.84,305.00 15545.62,16411.76,305.00 15529.70,16460.19,305.00 15512.22,16508.11,305.00 15493.23,16555.50,305.00 15472.88,16602.39,305.00 15451.31,16648.84,305.00 15428.75,16694.89,305.00 15405.46,16740.61,305.00 15381.70,16786.12,305.00 15357.76,16831.50,305.00 15333.92,16876.85,305.00 15310.45,16922.29,305.00 15287.59,16967.90,305.00 15265.54,17013.78,305.00 15244.46,17059.99,305.00 15224.45,17106.59,305.00 15205.56,17153.60,305.00 15187.78,17201.05,305.00 15171.04,17248.91,305.00 15155.21,17297.15,305.00 15140.13,17345.70,305.00 15125.57,17394.48,305.00 15111.30,17443.41,305.00">
        <param key="road_class" value="suburban"/>
    </edge>
    <edge id="rural13_r" from="r14" to="r13" numLanes="1" speed="19.444" priority="4" shape="15111.30,17443.41,305.00 15125.57,17394.48,305.00 15140.13,17345.70,305.00 15155.21,17297.15,305.00 15171.04,17248.91,305.00 15187.78,17201.05,305.00 15205.56,17153.60,305.00 15224.45,17106.59,305.00 15244.46,17059.99,305.00 15265.54,17013.78,305.00 15287.59,16967.90,305.00 15310.45,16922.29,305.00 15333.92,16876.85,305.00 15357.76,16831.50,305.00 15381.70,16786.12,305.00 15405.46,16740.61,305.00 15428.75,16694.89,305.00 15451.31,16648.84,305.00 15472.88,16602.39,305.00 15493.23,16555.50,305.00 15512.22,16508.11,305.00 15529.70,16460.19,305.00 15545.62,16411.76,305.00 15559.96,16362.84,305.00 15572.80,16313.45,305.00 15584.24,16263.65,305.00 15594.43,16213.53,305.00 15603.61,16163.15,305.00 15612.01,16112.60,304.98 15619.88,16061.97,304.86 15627.53,16011.34,304.64 15635.21,15960.78,304.33 15643.20,15910.37,303.91 15651.72,15860.14,303.39 15660.97,15810.14,302.78 15671.09,15760.39,302.07 15682.18,15710.89,301.27">
        <param key="road_class" value="suburban"/>
    </edge>
    <edge id="rural14" from="r14" to="r15" numLanes="1" speed="19.444" priority="4" shape="15111.30,17443.41,305.00 15092.83,17490.66,305.00 15075.45,17538.35,305.00 15059.07,17586.47,305.00 15043.56,17634.97,305.00 15028.74,17683.77,305.00 15014.39,17732.78,305.00 15000.26,17781.91,305.00 14986.08,17831.03,305.00 14971.59,17880.04,305.00 14956.54,17928.83,305.00 14940.69,17977.28,305.00 14923.84,18025.32,305.00 14905.83,18072.85,305.00 14886.54,18119.82,305.00 14865.92,18166.22,305.00 14843.97,18212.03,305.00 14820.74,18257.27,305.00 14796.35,18302.00,305.00 14770.96,18346.29,305.00 14744.78,18390.22,305.00 14718.05,18433.90,305.00 14691.03,18477.44,305.00 14663.99,18520.98,305.00 14637.21,18564.63,305.00 14610.96,18608.51,305.00 14585.46,18652.72,305.00 14560.92,18697.36,305.00 14537.49,18742.49,305.00 14515.29,18788.16,305.00 14494.37,18834.38,305.00 14474.71,18881.16,305.00 14456.25,18928.46,305.00 14438.89,18976.22,305.00 14422.44,19024.38,305.00 14406.71,19072.83,305.00 14391.45,19121.47,305.00">
        <param key="road_class" value="suburban"/>
    </edge>
    <edge id="rural14_r" from="r15" to="r14" numLanes="1" speed="19.444" priority="4" shape="14391.45,19121.47,305.00 14406.71,19072.83,305.00 14422.44,19024.38,305.00 14438.89,18976.22,305.00 14456.25,18928.46,305.00 14474.71,18881.16,305.00 14494.37,18834.38,305.00 14515.29,18788.16,305.00 14537.49,18742.49,305.00 14560.92,18697.36,305.00 14585.46,18652.72,305.00 14610.96,18608.51,305.00 14637.21,18564.63,305.00 14663.99,18520.98,305.00 14691.03,18477.44,305.00 14718.05,18433.90,305.00 14744.78,18390.22,305.00 14770.96,18346.29,305.00 14796.35,18302.00,305.00 14820.74,18257.27,305.00 14843.97,18212.03,305.00 14865.92,18166.22,305.00 14886.54,18119.82,305.00 14905.83,18072.85,305.00 14923.84,18025.32,305.00 14940.69,17977.28,305.00 14956.54,17928.83,305.00 14971.59,17880.04,305.00 14986.08,17831.03,305.00 15000.26,17781.91,305.00 15014.39,17732.78,305.00 15028.74,17683.77,305.00 15043.56,17634.97,305.00 15059.07,17586.47,305.00 15075.45,17538.35,305.00 15092.83,17490.66,305.00 15111.30,17443.41,305.00">
        <param key="road_class" value="suburban"/>
    </edge>
    <edge id="rural15" from="r15" to="r16" numLanes="1" speed="19.444" priority="4" shape="14391.45,19121.47,305.00 14372.21,19168.40,305.00 14354.23,19215.87,305.00 14337.44,19263.83,305.00 14321.70,19312.22,305.00 14306.83,19360.95,305.00 14292.61,19409.94,305.00 14278.80,19459.07,305.00 14265.14,19508.23,305.00 14251.35,19557.31,305.00 14237.17,19606.20,304.98 14222.36,19654.82,304.89 14206.71,19703.07,304.75 14190.06,19750.91,304.54 14172.27,19798.28,304.26 14153.29,19845.18,303.93 14133.11,19891.61,303.53 14111.77,19937.60,303.08 14089.39,19983.21,302.56 14066.12,20028.50,301.98 14042.16,20073.56,301.34 14017.76,20118.49,300.65 13993.19,20163.40,299.89 13968.71,20208.38,299.08 13944.61,20253.54,298.21 13921.14,20298.97,297.29 13898.56,20344.76,296.31 13877.07,20390.96,295.28 13856.82,20437.64,294.20 13837.93,20484.80,293.07 13820.44,20532.47,291.89 13804.34,20580.63,290.66 13789.57,20629.23,289.38 13776.00,20678.23,288.05 13763.45,20727.56,286.69 13751.70,20777.14,285.28 13740.51,20826.88,283.83">
        <param key="road_class" value="suburban"/>
    </edge>
    <edge id="rural15_r" from="r16" to="r15" numLanes="1" speed="19.444" priority="4" shape="13740.51,20826.88,283.83 13751.70,20777.14,285.28 13763.45,20727.56,286.69 13776.00,20678.23,288.05 13789.57,20629.23,289.38 13804.34,20580.63,290.66 13820.44,20532.47,291.89 13837.93,20484.80,293.07 13856.82,20437.64,294.20 13877.07,20390.96,295.28 13898.56,20344.76,296.31 13921.14,20298.97,297.29 13944.61,20253.54,298.21 13968.71,20208.38,299.08 13993.19,20163.40,299.89 14017.76,20118.49,300.65 14042.16,20073.56,301.34 14066.12,20028.50,301.98 14089.39,19983.21,302.56 14111.77,19937.60,303.08 14133.11,19891.61,303.53 14153.29,19845.18,303.93 14172.27,19798.28,304.26 14190.06,19750.91,304.54 14206.71,19703.07,304.75 14222.36,19654.82,304.89 14237.17,19606.20,304.98 14251.35,19557.31,305.00 14265.14,19508.23,305.00 14278.80,19459.07,305.00 14292.61,19409.94,305.00 14306.83,19360.95,305.00 14321.70,19312.22,305.00 14337.44,19263.83,305.00 14354.23,19215.87,305.00 14372.21,19168.40,305.00 14391.45,19121.47,305.00">
        <param key="road_class" value="suburban"/>
    </edge>
    <edge id="rural16" from="r16" to="r17" numLanes="1" speed="27.778" priority="4" shape="13740.51,20826.88,283.83 13725.25,20875.25,282.34 13711.34,20924.07,280.81 13698.70,20973.28,279.25 13687.17,21022.84,277.65 13676.56,21072.67,276.02 13666.64,21122.70,274.36 13657.15,21172.83,272.67 13647.80,21223.00,270.95 13638.32,21273.10,269.21 13628.41,21323.05,267.45 13617.84,21372.78,265.66 13606.37,21422.22,263.86 13593.82,21471.34,262.04 13580.06,21520.09,260.20 13565.02,21568.45,258.35 13548.68,21616.44,256.49 13531.10,21664.07,254.62 13512.38,21711.37,252.74 13492.68,21758.40,250.86 13472.20,21805.21,248.98 13451.19,21851.88,247.09 13429.90,21898.48,245.21 13408.63,21945.10,243.33 13387.65,21991.81,241.46 13367.22,22038.69,239.59 13347.59,22085.80,237.74 13328.95,22133.20,235.89 13311.45,22180.94,234.06 13295.21,22229.03,232.25 13280.27,22277.51,230.45 13266.60,22326.35,228.68 13254.12,22375.53,226.92 13242.70,22425.03,225.19 13232.16,22474.79,223.49 13222.27,22524.75,221.81 13212.76,22574.82,220.17">
        <param key="road_class" value="suburban"/>
    </edge>
    <edge id="rural16_r" from="r17" to="r16" numLanes="1" speed="27.778" priority="4" shape="13212.76,22574.82,220.17 13222.27,22524.75,221.81 13232.16,22474.79,223.49 13242.70,22425.03,225.19 13254.12,22375.53,226.92 13266.60,22326.35,228.68 13280.27,22277.51,230.45 13295.21,22229.03,232.25 13311.45,22180.94,234.06 13328.95,22133.20,235.89 13347.59,22085.80,237.74 13367.22,22038.69,239.59 13387.65,21991.81,241.46 13408.63,21945.10,243.33 13429.90,21898.48,245.21 13451.19,21851.88,247.09 13472.20,21805.21,248.98 13492.68,21758.40,250.86 13512.38,21711.37,252.74 13531.10,21664.07,254.62 13548.68,21616.44,256.49 13565.02,21568.45,258.35 13580.06,21520.09,260.20 13593.82,21471.34,262.04 13606.37,21422.22,263.86 13617.84,21372.78,265.66 13628.41,21323.05,267.45 13638.32,21273.10,269.21 13647.80,21223.00,270.95 13657.15,21172.83,272.67 13666.64,21122.70,274.36 13676.56,21072.67,276.02 13687.17,21022.84,277.65 13698.70,20973.28,279.25 13711.34,20924.07,280.81 13725.25,20875.25,282.34 13740.51,20826.88,283.83">
        <param key="road_class" value="suburban"/>
    </edge>
    <edge id="rural17" from="r17" to="r18" numLanes="1" speed="27.778" priority="4" shape="13212.76,22574.82,220.17 13198.98,22623.64,218.55 13186.39,22672.82,216.97 13174.89,22722.33,215.42 13164.34,22772.13,213.91 13154.52,22822.17,212.44 13145.22,22872.38,211.01 13136.15,22922.69,209.62 13127.03,22973.01,208.27 13117.58,23023.25,206.97 13107.51,23073.33,205.72 13096.59,23123.16,204.51 13084.57,23172.67,203.35 13071.29,23221.80,202.24 13056.61,23270.50,201.18 13040.48,23318.73,200.18 13022.89,23366.49,199.22 13003.87,23413.77,198.33 12983.56,23460.61,197.49 12962.10,23507.03,196.70 12939.71,23553.11,195.97 12916.62,23598.92,195.31 12893.11,23644.53,194.70 12869.45,23690.04,194.15 12845.91,23735.55,193.66 12822.76,23781.15,193.23 12800.22,23826.92,192.86 12778.50,23872.95,192.56 12757.75,23919.31,192.31 12738.06,23966.03,192.13 12719.46,24013.16,192.02 12701.95,24060.69,191.96 12685.44,24108.61,191.96 12669.79,24156.88,191.96 12654.82,24205.45,191.96 12640.31,24254.25,191.96 12626.02,24303.16,191.96">
        <param key="road_class" value="suburban"/>
    </edge>
    <edge id="rural17_r" from="r18" to="r17" numLanes="1" speed="27.778" priority="4" shape="12626.02,24303.16,191.96 12640.31,24254.25,191.96 12654.82,24205.45,191.96 12669.79,24156.88,191.96 12685.44,24108.61,191.96 12701.95,24060.69,191.96 12719.46,24013.16,192.02 12738.06,23966.03,192.13 12757.75,23919.31,192.31 12778.50,23872.95,192.56 12800.22,23826.92,192.86 12822.76,23781.15,193.23 12845.91,23735.55,193.66 12869.45,23690.04,194.15 12893.11,23644.53,194.70 12916.62,23598.92,195.31 12939.71,23553.11,195.97 12962.10,23507.03,196.70 12983.56,23460.61,197.49 13003.87,23413.77,198.33 13022.89,23366.49,199.22 13040.48,23318.73,200.18 13056.61,23270.50,201.18 13071.29,23221.80,202.24 13084.57,23172.67,203.35 13096.59,23123.16,204.51 13107.51,23073.33,205.72 13117.58,23023.25,206.97 13127.03,22973.01,208.27 13136.15,22922.69,209.62 13145.22,22872.38,211.01 13154.52,22822.17,212.44 13164.34,22772.13,213.91 13174.89,22722.33,215.42 13186.39,22672.82,216.97 13198.98,22623.64,218.55 13212.76,22574.82,220.17">
        <param key="road_class" value="suburban"/>
    </edge>
    <edge id="rural18" from="r18" to="r19" numLanes="1" speed="19.444" priority="4" shape="12626.02,24303.16,191.96 12607.44,24350.37,191.96 12589.86,24397.99,191.96 12573.19,24446.02,191.96 12557.27,24494.40,191.96 12541.91,24543.07,191.96 12526.89,24591.93,191.96 12511.95,24640.88,191.96 12496.82,24689.82,191.96 12481.23,24738.60,191.96 12464.91,24787.12,191.96 12447.64,24835.25,191.96 12429.21,24882.88,191.96 12409.45,24929.92,191.96 12388.26,24976.30,191.96 12365.58,25021.97,191.96 12341.41,25066.90,191.96 12315.82,25111.09,191.96 12288.90,25154.59,191.96 12260.83,25197.45,191.96 12231.81,25239.76,191.96 12202.06,25281.61,191.96 12171.85,25323.15,191.96 12141.43,25364.49,191.96 12111.08,25405.78,191.96 12081.02,25447.15,191.96 12051.48,25488.74,191.96 12022.64,25530.66,191.96 11994.63,25573.01,191.96 11967.55,25615.84,191.96 11941.43,25659.22,191.96 11916.24,25703.14,191.96 11891.92,25747.58,191.96 11868.32,25792.49,191.96 11845.30,25837.79,191.96 11822.64,25883.35,191.96 11800.11,25929.06,191.96">
        <param key="road_class" value="suburban"/>
    </edge>
    <edge id="rural18_r" from="r19" to="r18" numLanes="1" speed="19.444" priority="4" shape="11800.11,25929.06,191.96 11822.64,25883.35,191.96 11845.30,25837.79,191.96 11868.32,25792.49,191.96 11891.92,25747.58,191.96 11916.24,25703.14,191.96 11941.43,25659.22,191.96 11967.55,25615.84,191.96 11994.63,25573.01,191.96 12022.64,25530.66,191.96 12051.48,25488.74,191.96 12081.02,25447.15,191.96 12111.08,25405.78,191.96 12141.43,25364.49,191.96 12171.85,25323.15,191.96 12202.06,25281.61,191.96 12231.81,25239.76,191.96 12260.83,25197.45,191.96 12288.90,25154.59,191.96 12315.82,25111.09,191.96 12341.41,25066.90,191.96 12365.58,25021.97,191.96 12388.26,24976.30,191.96 12409.45,24929.92,191.96 12429.21,24882.88,191.96 12447.64,24835.25,191.96 12464.91,24787.12,191.96 12481.23,24738.60,191.96 12496.82,24689.82,191.96 12511.95,24640.88,191.96 12526.89,24591.93,191.96 12541.91,24543.07,191.96 12557.27,24494.40,191.96 12573.19,24446.02,191.96 12589.86,24397.99,191.96 12607.44,24350.37,191.96 12626.02,24303.16,191.96">
        <param key="road_class" value="suburban"/>
    </edge>
    <edge id="rural19" from="r19" to="r20" numLanes="1" speed="19.444" priority="4" shape="11800.11,25929.06,191.96 11773.61,25972.32,191.96 11747.98,26016.14,191.96 11723.13,26060.50,191.96 11698.92,26105.32,191.96 11675.17,26150.50,191.96 11651.69,26195.92,191.96 11628.23,26241.43,191.96 11604.56,26286.87,191.96 11580.44,26332.07,191.96 11555.63,26376.87,191.96 11529.92,26421.10,191.96 11503.15,26464.62,191.96 11475.16,26507.30,191.96 11445.88,26549.07,191.96 11415.24,26589.84,191.96 11383.28,26629.61,191.96 11350.03,26668.40,191.96 11315.61,26706.25,191.96 11280.17,26743.25,191.96 11243.89,26779.53,191.96 11206.98,26815.24,191.96 11169.68,26850.54,191.96 11132.22,26885.61,191.96 11094.82,26920.65,191.96 11057.71,26955.84,191.96 11021.07,26991.33,191.96 10985.06,27027.29,191.96 10949.81,27063.82,191.96 10915.39,27101.03,191.96 10881.82,27138.94,191.96 10849.08,27177.57,191.96 10817.11,27216.88,191.96 10785.79,27256.80,191.96 10754.98,27297.21,191.96 10724.50,27337.97,191.96 10694.14,27378.90,191.96">
        <param key="road_class" value="suburban"/>
    </edge>
    <edge id="rural19_r" from="r20" to="r19" numLanes="1" speed="19.444" priority="4" shape="10694.14,27378.90,191.96 10724.50,27337.97,191.96 10754.98,27297.21,191.96 10785.79,27256.80,191.96 10817.11,27216.88,191.96 10849.08,27177.57,191.96 10881.82,27138.94,191.96 10915.39,27101.03,191.96 10949.81,27063.82,191.96 10985.06,27027.29,191.96 11021.07,26991.33,191.96 11057.71,26955.84,191.96 11094.82,26920.65,191.96 11132.22,26885.61,191.96 11169.68,26850.54,191.96 11206.98,26815.24,191.96 11243.89,26779.53,191.96 11280.17,26743.25,191.96 11315.61,26706.25,191.96 11350.03,26668.40,191.96 11383.28,26629.61,191.96 11415.24,26589.84,191.96 11445.88,26549.07,191.96 11475.16,26507.30,191.96 11503.15,26464.62,191.96 11529.92,26421.10,191.96 11555.63,26376.87,191.96 11580.44,26332.07,191.96 11604.56,26286.87,191.96 11628.23,26241.43,191.96 11651.69,26195.92,191.96 11675.17,26150.50,191.96 11698.92,26105.32,191.96 11723.13,26060.50,191.96 11747.98,26016.14,191.96 11773.61,25972.32,191.96 11800.11,25929.06,191.96">
        <param key="road_class" value="suburban"/>
    </edge>
    <edge id="village_n_out" from="r11" to="village_n_1" numLanes="1" speed="13.889" priority="2" shape="15822.70,13352.85,229.26 15356.36,13277.38,229.26">
        <param key="road_class" value="urban"/>
    </edge>
    <edge id="village_n_far" from="village_n_1" to="village_n_2" numLanes="1" speed="13.889" priority="2" shape="15356.36,13277.38,229.26 15393.66,13550.64,229.26">
        <param key="road_class" value="urban"/>
    </edge>
    <edge id="village_n_back" from="village_n_2" to="r11" numLanes="1" speed="13.889" priority="2" shape="15393.66,13550.64,229.26 15822.70,13352.85,229.26">
        <param key="road_class" value="urban"/>
    </edge>
    <edge id="village_s_out" from="r11" to="village_s_1" numLanes="1" speed="13.889" priority="2" shape="15822.70,13352.85,229.26 16244.49,13131.67,229.26">
        <param key="road_class" value="urban"/>
    </edge>
    <edge id="village_s_far" from="village_s_1" to="village_s_2" numLanes="1" speed="13.889" priority="2" shape="16244.49,13131.67,229.26 16288.33,13452.82,229.26">
        <param key="road_class" value="urban"/>
    </edge>
    <edge id="village_s_back" from="village_s_2" to="r11" numLanes="1" speed="13.889" priority="2" shape="16288.33,13452.82,229.26 15822.70,13352.85,229.26">
        <param key="road_class" value="urban"/>
    </edge>
    <edge id="hwA0" from="a0" to="a1" numLanes="2" speed="33.333" priority="10" shape="10430.48,27680.48,191.96 10395.32,27716.13,191.96 10359.99,27751.62,191.96 10324.52,27786.95,191.96 10288.89,27822.13,191.96 10253.10,27857.15,191.96 10217.17,27892.02,191.96 10181.08,27926.72,191.96 10144.85,27961.28,191.96 10108.47,27995.68,191.96 10071.94,28029.92,191.96">
        <param key="road_class" value="highway"/>
    </edge>
    <edge id="hwB0" from="b1" to="b0" numLanes="2" speed="33.333" priority="10" shape="10050.10,28006.53,191.96 10086.53,27972.38,191.96 10122.82,27938.07,191.96 10158.95,27903.62,191.96 10194.94,27869.00,191.96 10230.77,27834.23,191.96 10266.45,27799.31,191.96 10301.99,27764.23,191.96 10337.36,27728.99,191.96 10372.58,27693.61,191.96 10407.65,27658.06,191.96">
        <param key="road_class" value="highway"/>
    </edge>
    <edge id="hwA1" from="a1" to="a2" numLanes="2" speed="33.333" priority="10" shape="10071.94,28029.92,191.96 10035.16,28064.10,191.96 9998.24,28098.13,191.97 9961.18,28132.00,191.98 9923.97,28165.72,192.00 9886.62,28199.28,192.03 9849.13,28232.68,192.06 9811.51,28265.92,192.10 9773.75,28299.02,192.14 9735.85,28331.95,192.19 9697.82,28364.73,192.24 9659.66,28397.35,192.30 9621.36,28429.82,192.36 9582.93,28462.14,192.43 9544.38,28494.29,192.51 9505.69,28526.29,192.59 9466.87,28558.14,192.68 9427.93,28589.83,192.77 9388.87,28621.37,192.87 9349.68,28652.75,192.97 9310.36,28683.97,193.08 9270.92,28715.04,193.19 9231.36,28745.96,193.31 9191.68,28776.71,193.43 9151.89,28807.32,193.56 9111.97,28837.76,193.69 9071.93,28868.06,193.82 9031.78,28898.19,193.97 8991.51,28928.17,194.11 8951.12,28958.00,194.26 8910.62,28987.67,194.42 8870.01,29017.18,194.58 8829.28,29046.54,194.74 8788.44,29075.74,194.91 8747.49,29104.78,195.08 8706.43,29133.66,195.26 8665.26,29162.39,195.44 8623.98,29190.97,195.62 8582.59,29219.38,195.81 8541.09,29247.64,196.00 8499.49,29275.74,196.19 8457.78,29303.68,196.39 8415.97,29331.47,196.59 8374.05,29359.09,196.79 8332.02,29386.56,197.00 8289.90,29413.86,197.21 8247.67,29441.01,197.42 8205.34,29468.00,197.64 8162.90,29494.83,197.86 8120.37,29521.50,198.08 8077.73,29548.00,198.30 8035.00,29574.35,198.52 7992.17,29600.54,198.75 7949.24,29626.56,198.98 7906.20,29652.42,199.21 7863.08,29678.12,199.44 7819.86,29703.66,199.68 7776.54,29729.03,199.91 7733.12,29754.24,200.15 7689.61,29779.29,200.39 7646.01,29804.17,200.62 7602.32,29828.89,200.86 7558.53,29853.44,201.10 7514.64,29877.83,201.35 7470.67,29902.05,201.59 7426.61,29926.11,201.83 7382.45,29950.00,202.07 7338.21,29973.72,202.31 7293.87,29997.27,202.56 7249.45,30020.66,202.80 7204.94,30043.88,203.04">
        <param key="road_class" value="highway"/>
    </edge>
    <edge id="hwB1" from="b2" to="b1" numLanes="2" speed="33.333" priority="10" shape="7190.19,30015.48,203.04 7234.60,29992.32,202.80 7278.91,29968.99,202.56 7323.14,29945.49,202.31 7367.28,29921.82,202.07 7411.33,29897.99,201.83 7455.28,29873.99,201.59 7499.15,29849.83,201.35 7542.93,29825.50,201.10 7586.61,29801.01,200.86 7630.20,29776.35,200.62 7673.70,29751.53,200.39 7717.11,29726.54,200.15 7760.42,29701.39,199.91 7803.63,29676.08,199.68 7846.75,29650.60,199.44 7889.77,29624.96,199.21 7932.70,29599.16,198.98 7975.53,29573.20,198.75 8018.26,29547.08,198.52 8060.89,29520.80,198.30 8103.42,29494.35,198.08 8145.85,29467.75,197.86 8188.18,29440.98,197.64 8230.41,29414.06,197.42 8272.54,29386.98,197.21 8314.57,29359.74,197.00 8356.49,29332.34,196.79 8398.31,29304.78,196.59 8440.02,29277.06,196.39 8481.63,29249.19,196.19 8523.13,29221.15,196.00 8564.53,29192.97,195.81 8605.81,29164.62,195.62 8647.00,29136.12,195.44 8688.07,29107.46,195.26 8729.03,29078.64,195.08 8769.88,29049.67,194.91 8810.62,29020.54,194.74 8851.24,28991.26,194.58 8891.76,28961.82,194.42 8932.16,28932.22,194.26 8972.45,28902.47,194.11 9012.62,28872.56,193.97 9052.67,28842.50,193.82 9092.61,28812.28,193.69 9132.43,28781.91,193.56 9172.13,28751.38,193.43 9211.71,28720.70,193.31 9251.17,28689.87,193.19 9290.51,28658.87,193.08 9329.73,28627.73,192.97 9368.82,28596.43,192.87 9407.78,28564.97,192.77 9446.63,28533.36,192.68 9485.34,28501.60,192.59 9523.93,28469.68,192.51 9562.39,28437.60,192.43 9600.72,28405.37,192.36 9638.91,28372.99,192.30 9676.98,28340.45,192.24 9714.91,28307.75,192.19 9752.71,28274.91,192.14 9790.37,28241.90,192.10 9827.90,28208.74,192.06 9865.28,28175.43,192.03 9902.53,28141.96,192.00 9939.64,28108.33,191.98 9976.60,28074.55,191.97 10013.43,28040.62,191.96 10050.10,28006.53,191.96">
        <param key="road_class" value="highway"/>
    </edge>
    <edge id="hwA2" from="a2" to="a3" numLanes="2" speed="33.333" priority="10" shape="7204.94,30043.88,203.04 7160.34,30066.93,203.28 7115.65,30089.81,203.52 7070.88,30112.53,203.76 7026.02,30135.07,204.00 6981.08,30157.44,204.24 6936.05,30179.64,204.47 6890.94,30201.68,204.71 6845.75,30223.54,204.94 6800.47,30245.22,205.18 6755.11,30266.74,205.41 6709.67,30288.08,205.64 6664.15,30309.26,205.87 6618.55,30330.25,206.09 6572.87,30351.08,206.31 6527.11,30371.73,206.53 6481.27,30392.21,206.75 6435.36,30412.51,206.97 6389.36,30432.64,207.18 6343.30,30452.59,207.39 6297.15,30472.37,207.60 6250.93,30491.97,207.81 6204.64,30511.40,208.01 6158.27,30530.65,208.21 6111.83,30549.72,208.40 6065.32,30568.62,208.59 6018.74,30587.34,208.78 5972.09,30605.88,208.97 5925.36,30624.24,209.15 5878.57,30642.43,209.33 5831.71,30660.44,209.50 5784.78,30678.27,209.67 5737.78,30695.93,209.83 5690.72,30713.40,209.99 5643.59,30730.70,210.15 5596.39,30747.81,210.30 5549.13,30764.75,210.45 5501.81,30781.51,210.59 5454.42,30798.09,210.73 5406.97,30814.49,210.87 5359.46,30830.72,210.99 5311.89,30846.76,211.12 5264.26,30862.62,211.24 5216.57,30878.30,211.35 5168.82,30893.81,211.46 5121.01,30909.13,211.57 5073.15,30924.28,211.66 5025.23,30939.24,211.76 4977.25,30954.02,211.85 4929.22,30968.63,211.93 4881.14,30983.05,212.01 4832.99,30997.30,212.08 4784.80,31011.36,212.14 4736.56,31025.25,212.21 4688.26,31038.95,212.26 4639.92,31052.48,212.31 4591.52,31065.82,212.36 4543.08,31078.99,212.39 4494.58,31091.97,212.43 4446.04,31104.78,212.46 4397.45,31117.41,212.48 4348.82,31129.85,212.49 4300.14,31142.12,212.50 4251.42,31154.21,212.51 4202.65,31166.12,212.51 4153.83,31177.85,212.50 4104.98,31189.40,212.48 4056.08,31200.78,212.45 4007.15,31211.97,212.41 3958.17,31222.98,212.36 3909.15,31233.82,212.30">
        <param key="road_class" value="highway"/>
    </edge>
    <edge id="hwB2" from="b3" to="b2" numLanes="2" speed="33.333" priority="10" shape="3902.30,31202.56,212.30 3951.20,31191.75,212.36 4000.07,31180.76,212.41 4048.89,31169.59,212.45 4097.67,31158.25,212.48 4146.42,31146.72,212.50 4195.11,31135.02,212.51 4243.77,31123.14,212.51 4292.38,31111.08,212.50 4340.94,31098.84,212.49 4389.46,31086.42,212.48 4437.94,31073.82,212.46 4486.36,31061.05,212.43 4534.74,31048.09,212.39 4583.07,31034.96,212.36 4631.35,31021.64,212.31 4679.59,31008.15,212.26 4727.76,30994.48,212.21 4775.90,30980.63,212.14 4823.97,30966.59,212.08 4872.00,30952.38,212.01 4919.97,30937.99,211.93 4967.89,30923.42,211.85 5015.75,30908.68,211.76 5063.55,30893.75,211.66 5111.30,30878.64,211.57 5159.00,30863.35,211.46 5206.63,30847.89,211.35 5254.21,30832.24,211.24 5301.72,30816.42,211.12 5349.18,30800.41,210.99 5396.57,30784.23,210.87 5443.91,30767.87,210.73 5491.18,30751.33,210.59 5538.39,30734.61,210.45 5585.54,30717.71,210.30 5632.62,30700.63,210.15 5679.63,30683.38,209.99 5726.58,30665.95,209.83 5773.47,30648.34,209.67 5820.28,30630.55,209.50 5867.03,30612.58,209.33 5913.71,30594.44,209.15 5960.32,30576.12,208.97 6006.86,30557.62,208.78 6053.33,30538.95,208.59 6099.73,30520.10,208.40 6146.06,30501.07,208.21 6192.31,30481.87,208.01 6238.50,30462.49,207.81 6284.60,30442.93,207.60 6330.63,30423.20,207.39 6376.59,30403.30,207.18 6422.47,30383.22,206.97 6468.28,30362.97,206.75 6514.00,30342.54,206.53 6559.65,30321.94,206.31 6605.22,30301.16,206.09 6650.71,30280.22,205.87 6696.12,30259.10,205.64 6741.45,30237.80,205.41 6786.70,30216.34,205.18 6831.87,30194.70,204.94 6876.96,30172.89,204.71 6921.96,30150.92,204.47 6966.88,30128.77,204.24 7011.71,30106.45,204.00 7056.46,30083.96,203.76 7101.12,30061.30,203.52 7145.70,30038.48,203.28 7190.19,30015.48,203.04">
        <param key="road_class" value="highway"/>
    </edge>
    <edge id="hwA3" from="a3" to="a4" numLanes="2" speed="36.111" priority="10" shape="3909.15,31233.82,212.30 3856.57,31245.24,212.22 3803.93,31256.45,212.14 3751.26,31267.46,212.05 3698.54,31278.26,211.94 3645.78,31288.86,211.83 3592.98,31299.25,211.70 3540.15,31309.44,211.56 3487.27,31319.43,211.41">
        <param key="road_class" value="highway"/>
    </edge>
    <edge id="hwB3" from="b4" to="b3" numLanes="2" speed="36.111" priority="10" shape="3481.39,31287.97,211.41 3534.15,31278.01,211.56 3586.87,31267.84,211.70 3639.54,31257.47,211.83 3692.18,31246.90,211.94 3744.77,31236.12,212.05 3797.33,31225.14,212.14 3849.83,31213.95,212.22 3902.30,31202.56,212.30">
        <param key="road_class" value="highway"/>
    </edge>
    <edge id="hwA4" from="a4" to="a5" numLanes="2" speed="36.111" priority="10" shape="3487.27,31319.43,211.41 3438.05,31328.53,211.27 3388.79,31337.46,211.11 3339.51,31346.21,210.95 3290.19,31354.79,210.78 3240.84,31363.19,210.60 3191.47,31371.42,210.41 3142.06,31379.46,210.21 3092.63,31387.34,210.01 3043.17,31395.03,209.79 2993.68,31402.56,209.57 2944.16,31409.90,209.34 2894.62,31417.07,209.10 2845.06,31424.07,208.86 2795.47,31430.89,208.61">
        <param key="road_class" value="highway"/>
    </edge>
    <edge id="hwB4" from="b5" to="b4" numLanes="2" speed="36.111" priority="10" shape="2791.16,31399.18,208.61 2840.64,31392.37,208.86 2890.10,31385.39,209.10 2939.52,31378.24,209.34 2988.92,31370.91,209.57 3038.30,31363.41,209.79 3087.65,31355.73,210.01 3136.97,31347.87,210.21 3186.26,31339.84,210.41 3235.53,31331.64,210.60 3284.76,31323.25,210.78 3333.97,31314.70,210.95 3383.14,31305.96,211.11 3432.28,31297.06,211.27 3481.39,31287.97,211.41">
        <param key="road_class" value="highway"/>
    </edge>
    <edge id="hwA5" from="a5" to="a6" numLanes="2" speed="36.111" priority="10" shape="2795.47,31430.89,208.61 2745.85,31437.53,208.35 2696.22,31444.00,208.08 2646.56,31450.30,207.81 2596.88,31456.42,207.53 2547.17,31462.36,207.24 2497.45,31468.13,206.94 2447.71,31473.73,206.64 2397.95,31479.15,206.34 2348.17,31484.40,206.03 2298.37,31489.47,205.71 2248.55,31494.36,205.38 2198.72,31499.08,205.05 2148.87,31503.63,204.72 2099.01,31508.01,204.38 2049.13,31512.20,204.03 1999.23,31516.23,203.68 1949.33,31520.08,203.33 1899.40,31523.75,202.97 1849.47,31527.25,202.61 1799.53,31530.58,202.24 1749.57,31533.73,201.87 1699.60,31536.70,201.49 1649.62,31539.50,201.11 1599.64,31542.13,200.73 1549.64,31544.58,200.35 1499.64,31546.86,199.96 1449.63,31548.96,199.57 1399.61,31550.89,199.18 1349.58,31552.64,198.79 1299.55,31554.22,198.39 1249.52,31555.62,197.99 1199.47,31556.85,197.60 1149.43,31557.91,197.20 1099.38,31558.78,196.79 1049.33,31559.49,196.39 999.28,31560.01,195.99 949.22,31560.36,195.59 899.17,31560.54,195.18 849.11,31560.54,194.78 799.05,31560.37,194.38 749.00,31560.02,193.98 698.95,31559.49,193.57 648.90,31558.79,193.17 598.85,31557.92,192.78 548.80,31556.87,192.38 498.76,31555.64,191.98 448.72,31554.24,191.59 398.69,31552.66,191.20 348.67,31550.90,190.81 298.65,31548.97,190.42 248.64,31546.87,190.03 198.63,31544.59,189.65 148.64,31542.13,189.27 98.65,31539.50,188.90 48.67,31536.69,188.53 -1.29,31533.71,188.16 -51.25,31530.55,187.80 -101.19,31527.21,187.44 -151.13,31523.70,187.08 -201.05,31520.02,186.73 -250.96,31516.15,186.38 -300.85,31512.12,186.04 -350.73,31507.91,185.71 -400.59,31503.52,185.38 -450.44,31498.96,185.05 -500.27,31494.23,184.73 -550.09,31489.32,184.42 -599.88,31484.23,184.11 -649.66,31478.98,183.81 -699.42,31473.55,183.52 -749.16,31467.94,183.23">
        <param key="road_class" value="highway"/>
    </edge>
    <edge id="hwB5" from="b6" to="b5" numLanes="2" speed="36.111" priority="10" shape="-745.52,31436.15,183.23 -695.90,31441.74,183.52 -646.24,31447.16,183.81 -596.58,31452.41,184.11 -546.89,31457.48,184.42 -497.19,31462.38,184.73 -447.47,31467.10,185.05 -397.73,31471.65,185.38 -347.98,31476.03,185.71 -298.21,31480.23,186.04 -248.43,31484.25,186.38 -198.64,31488.11,186.73 -148.83,31491.78,187.08 -99.01,31495.29,187.44 -49.17,31498.61,187.80 0.67,31501.77,188.16 50.52,31504.74,188.53 100.39,31507.54,188.90 150.26,31510.17,189.27 200.15,31512.62,189.65 250.04,31514.90,190.03 299.94,31517.00,190.42 349.85,31518.93,190.81 399.76,31520.68,191.20 449.68,31522.25,191.59 499.60,31523.65,191.98 549.53,31524.88,192.38 599.46,31525.92,192.78 649.40,31526.80,193.17 699.34,31527.50,193.57 749.28,31528.02,193.98 799.22,31528.37,194.38 849.17,31528.54,194.78 899.11,31528.54,195.18 949.05,31528.37,195.59 998.99,31528.01,195.99 1048.94,31527.49,196.39 1098.88,31526.79,196.79 1148.81,31525.91,197.20 1198.75,31524.86,197.60 1248.67,31523.64,197.99 1298.60,31522.24,198.39 1348.52,31520.66,198.79 1398.43,31518.91,199.18 1448.34,31516.99,199.57 1498.24,31514.89,199.96 1548.13,31512.62,200.35 1598.01,31510.17,200.73 1647.89,31507.55,201.11 1697.76,31504.76,201.49 1747.61,31501.79,201.87 1797.46,31498.64,202.24 1847.29,31495.33,202.61 1897.11,31491.83,202.97 1946.92,31488.17,203.33 1996.72,31484.33,203.68 2046.50,31480.31,204.03 2096.27,31476.12,204.38 2146.02,31471.76,204.72 2195.76,31467.22,205.05 2245.48,31462.51,205.38 2295.18,31457.63,205.71 2344.87,31452.57,206.03 2394.54,31447.33,206.34 2444.19,31441.92,206.64 2493.82,31436.34,206.94 2543.43,31430.58,207.24 2593.02,31424.65,207.53 2642.59,31418.55,207.81 2692.14,31412.26,208.08 2741.66,31405.81,208.35 2791.16,31399.18,208.61">
        <param key="road_class" value="highway"/>
    </edge>
    <edge id="hwA6" from="a6" to="a7" numLanes="2" speed="36.111" priority="10" shape="-749.16,31467.94,183.23 -798.88,31462.16,182.95 -848.58,31456.21,182.67 -898.27,31450.09,182.40 -947.92,31443.79,182.14 -997.56,31437.32,181.89 -1047.17,31430.68,181.64 -1096.76,31423.87,181.41 -1146.33,31416.88,181.18 -1195.87,31409.73,180.95 -1245.38,31402.40,180.74 -1294.87,31394.91,180.53 -1344.34,31387.25,180.33 -1393.78,31379.41,180.14 -1443.19,31371.41,179.96 -1492.57,31363.24,179.79 -1541.92,31354.90,179.62 -1591.25,31346.39,179.47 -1640.55,31337.72,179.32 -1689.81,31328.88,179.18 -1739.05,31319.88,179.05 -1788.26,31310.71,178.93 -1837.43,31301.38,178.82 -1886.58,31291.88,178.72 -1935.69,31282.22,178.62 -1984.77,31272.40,178.54 -2033.82,31262.41,178.46 -2082.83,31252.26,178.40 -2131.81,31241.96,178.34 -2180.75,31231.49,178.30 -2229.67,31220.87,178.26 -2278.54,31210.08,178.23 -2327.38,31199.14,178.21 -2376.19,31188.04,178.20 -2424.96,31176.79,178.20 -2473.69,31165.38,178.21 -2522.39,31153.81,178.21 -2571.05,31142.09,178.22 -2619.67,31130.22,178.22 -2668.25,31118.20,178.23 -2716.80,31106.02,178.24 -2765.31,31093.70,178.25 -2813.78,31081.23,178.27 -2862.21,31068.60,178.29 -2910.60,31055.83,178.30 -2958.95,31042.91,178.32 -3007.26,31029.85,178.34 -3055.54,31016.64,178.37 -3103.77,31003.28,178.39 -3151.96,30989.79,178.42 -3200.12,30976.14,178.45 -3248.23,30962.36,178.48 -3296.30,30948.44,178.51 -3344.33,30934.38,178.54 -3392.32,30920.17,178.57 -3440.27,30905.83,178.61 -3488.17,30891.35,178.65 -3536.04,30876.74,178.69 -3583.86,30861.99,178.73 -3631.64,30847.10,178.77 -3679.37,30832.08,178.81 -3727.07,30816.93,178.86 -3774.72,30801.64,178.90 -3822.33,30786.22,178.95 -3869.90,30770.67,179.00 -3917.42,30754.99,179.05 -3964.90,30739.18,179.10 -4012.34,30723.25,179.16 -4059.74,30707.18,179.21 -4107.09,30690.99,179.27 -4154.39,30674.67,179.32 -4201.66,30658.22,179.38">
        <param key="road_class" value="highway"/>
    </edge>
    <edge id="hwB6" from="b7" to="b6" numLanes="2" speed="36.111" priority="10" shape="-4191.10,30628.01,179.38 -4143.92,30644.43,179.32 -4096.69,30660.72,179.27 -4049.42,30676.89,179.21 -4002.11,30692.93,179.16 -3954.75,30708.84,179.10 -3907.36,30724.62,179.05 -3859.91,30740.27,179.00 -3812.43,30755.79,178.95 -3764.90,30771.18,178.90 -3717.34,30786.44,178.86 -3669.73,30801.57,178.81 -3622.07,30816.56,178.77 -3574.38,30831.42,178.73 -3526.65,30846.15,178.69 -3478.87,30860.73,178.65 -3431.05,30875.19,178.61 -3383.19,30889.50,178.57 -3335.29,30903.68,178.54 -3287.35,30917.72,178.51 -3239.37,30931.61,178.48 -3191.35,30945.37,178.45 -3143.29,30958.98,178.42 -3095.19,30972.46,178.39 -3047.05,30985.79,178.37 -2998.87,30998.97,178.34 -2950.64,31012.01,178.32 -2902.39,31024.90,178.30 -2854.09,31037.65,178.29 -2805.75,31050.25,178.27 -2757.38,31062.70,178.25 -2708.97,31075.00,178.24 -2660.52,31087.15,178.23 -2612.03,31099.15,178.22 -2563.50,31111.00,178.22 -2514.94,31122.69,178.21 -2466.35,31134.23,178.21 -2417.71,31145.62,178.20 -2369.04,31156.85,178.20 -2320.34,31167.93,178.21 -2271.60,31178.84,178.23 -2222.82,31189.61,178.26 -2174.01,31200.21,178.30 -2125.17,31210.65,178.34 -2076.29,31220.94,178.40 -2027.38,31231.06,178.46 -1978.44,31241.03,178.54 -1929.46,31250.83,178.62 -1880.45,31260.47,178.72 -1831.42,31269.95,178.82 -1782.34,31279.26,178.93 -1733.24,31288.41,179.05 -1684.11,31297.40,179.18 -1634.95,31306.22,179.32 -1585.76,31314.87,179.47 -1536.54,31323.36,179.62 -1487.29,31331.68,179.79 -1438.02,31339.83,179.96 -1388.71,31347.81,180.14 -1339.38,31355.63,180.33 -1290.03,31363.28,180.53 -1240.65,31370.76,180.74 -1191.24,31378.07,180.95 -1141.81,31385.20,181.18 -1092.35,31392.17,181.41 -1042.87,31398.97,181.64 -993.37,31405.60,181.89 -943.84,31412.05,182.14 -894.29,31418.33,182.40 -844.73,31424.44,182.67 -795.13,31430.38,182.95 -745.52,31436.15,183.23">
        <param key="road_class" value="highway"/>
    </edge>
    <edge id="hwA7" from="a7" to="a8" numLanes="2" speed="36.111" priority="10" shape="-4201.66,30658.22,179.38 -4248.87,30641.65,179.44 -4296.05,30624.95,179.50 -4343.18,30608.13,179.56 -4390.27,30591.19,179.63 -4437.31,30574.12,179.69 -4484.30,30556.93,179.75 -4531.26,30539.62,179.82 -4578.16,30522.18,179.89 -4625.02,30504.63,179.95 -4671.84,30486.95,180.02 -4718.61,30469.16,180.09 -4765.33,30451.24,180.16 -4812.01,30433.20,180.23 -4858.64,30415.05,180.30">
        <param key="road_class" value="highway"/>
    </edge>
    <edge id="hwB7" from="b8" to="b7" numLanes="2" speed="36.111" priority="10" shape="-4846.99,30385.24,180.30 -4800.44,30403.37,180.23 -4753.84,30421.38,180.16 -4707.19,30439.26,180.09 -4660.50,30457.03,180.02 -4613.76,30474.68,179.95 -4566.98,30492.20,179.89 -4520.15,30509.61,179.82 -4473.27,30526.89,179.75 -4426.35,30544.05,179.69 -4379.39,30561.09,179.63 -4332.38,30578.01,179.56 -4285.33,30594.80,179.50 -4238.24,30611.47,179.44 -4191.10,30628.01,179.38">
        <param key="road_class" value="highway"/>
    </edge>
    <edge id="hwA8" from="a8" to="a9" numLanes="2" speed="36.111" priority="10" shape="-4858.64,30415.05,180.30 -4906.40,30396.31,180.37 -4954.11,30377.45,180.45 -5001.76,30358.46,180.52 -5049.37,30339.35,180.60 -5096.93,30320.11,180.67 -5144.44,30300.75,180.75 -5191.90,30281.26,180.82 -5239.30,30261.64,180.90 -5286.66,30241.91,180.98 -5333.96,30222.04,181.05 -5381.21,30202.06,181.13 -5428.40,30181.94,181.21 -5475.54,30161.70,181.29 -5522.63,30141.34,181.36 -5569.66,30120.85,181.44 -5616.64,30100.23,181.52 -5663.56,30079.48,181.60 -5710.43,30058.61,181.67 -5757.24,30037.61,181.75 -5803.99,30016.48,181.83 -5850.68,29995.22,181.91 -5897.31,29973.83,181.98 -5943.88,29952.31,182.06 -5990.40,29930.65,182.14 -6036.85,29908.87,182.21 -6083.24,29886.95,182.29 -6129.56,29864.90,182.36 -6175.82,29842.71,182.44 -6222.02,29820.38,182.51 -6268.15,29797.92,182.58 -6314.21,29775.32,182.66 -6360.21,29752.58,182.73 -6406.13,29729.70,182.80 -6451.98,29706.68,182.87 -6497.77,29683.51,182.94">
        <param key="road_class" value="highway"/>
    </edge>
    <edge id="hwB8" from="b9" to="b8" numLanes="2" speed="36.111" priority="10" shape="-6483.28,29654.98,182.94 -6437.58,29678.10,182.87 -6391.82,29701.08,182.80 -6345.98,29723.92,182.73 -6300.07,29746.61,182.66 -6254.10,29769.17,182.58 -6208.05,29791.59,182.51 -6161.94,29813.88,182.44 -6115.77,29836.02,182.36 -6069.52,29858.04,182.29 -6023.22,29879.92,182.21 -5976.85,29901.66,182.14 -5930.42,29923.28,182.06 -5883.93,29944.76,181.98 -5837.38,29966.11,181.91 -5790.77,29987.34,181.83 -5744.10,30008.43,181.75 -5697.37,30029.40,181.67 -5650.58,30050.23,181.60 -5603.74,30070.94,181.52 -5556.84,30091.53,181.44 -5509.89,30111.99,181.36 -5462.88,30132.32,181.29 -5415.82,30152.52,181.21 -5368.70,30172.60,181.13 -5321.53,30192.56,181.05 -5274.30,30212.39,180.98 -5227.03,30232.09,180.90 -5179.70,30251.67,180.82 -5132.32,30271.13,180.75 -5084.89,30290.46,180.67 -5037.41,30309.67,180.60 -4989.88,30328.75,180.52 -4942.30,30347.70,180.45 -4894.67,30366.54,180.37 -4846.99,30385.24,180.30">
        <param key="road_class" value="highway"/>
    </edge>
    <edge id="hwA9" from="a9" to="a10" numLanes="3" speed="55.556" priority="10" shape="-6497.77,29683.51,182.94 -6542.41,29660.75,183.00 -6586.97,29637.85,183.07 -6631.47,29614.81,183.14 -6675.89,29591.63,183.20 -6720.24,29568.31,183.26 -6764.51,29544.84,183.32 -6808.70,29521.22,183.39 -6852.82,29497.46,183.45 -6896.86,29473.55,183.50 -6940.81,29449.49,183.56 -6984.69,29425.28,183.62 -7028.48,29400.91,183.67 -7072.18,29376.39,183.73 -7115.79,29351.71,183.78 -7159.32,29326.88,183.83 -7202.76,29301.88,183.88 -7246.10,29276.72,183.93 -7289.35,29251.40,183.98 -7332.51,29225.92,184.03 -7375.56,29200.27,184.07 -7418.52,29174.45,184.11 -7461.37,29148.46,184.15 -7504.12,29122.30,184.20 -7546.77,29095.97,184.23 -7589.31,29069.46,184.27 -7631.73,29042.77,184.31 -7674.05,29015.90,184.34 -7716.25,28988.86,184.37 -7758.34,28961.63,184.40 -7800.30,28934.22,184.43 -7842.15,28906.62,184.46 -7883.87,28878.84,184.49 -7925.47,28850.86,184.51 -7966.94,28822.70,184.53 -8008.28,28794.34,184.55 -8049.48,28765.78,184.57 -8090.55,28737.04,184.59 -8131.48,28708.09,184.60 -8172.27,28678.94,184.62 -8212.92,28649.59,184.63 -8253.42,28620.04,184.64 -8293.77,28590.29,184.65 -8333.98,28560.33,184.66 -8374.02,28530.16,184.66 -8413.91,28499.78,184.66 -8453.64,28469.20,184.66 -8493.21,28438.40,184.67 -8532.61,28407.39,184.67 -8571.85,28376.16,184.68 -8610.91,28344.72,184.70 -8649.80,28313.06,184.72 -8688.50,28281.18,184.75 -8727.03,28249.09,184.78">
        <param key="road_class" value="highway"/>
    </edge>
    <edge id="hwB9" from="b10" to="b9" numLanes="2" speed="55.556" priority="10" shape="-8706.48,28224.56,184.78 -8668.09,28256.54,184.75 -8629.52,28288.30,184.72 -8590.77,28319.85,184.70 -8551.85,28351.18,184.68 -8512.75,28382.30,184.67 -8473.49,28413.20,184.67 -8434.05,28443.89,184.66 -8394.46,28474.38,184.66 -8354.70,28504.65,184.66 -8314.79,28534.72,184.66 -8274.72,28564.58,184.65 -8234.49,28594.24,184.64 -8194.12,28623.70,184.63 -8153.61,28652.95,184.62 -8112.94,28682.01,184.60 -8072.14,28710.86,184.59 -8031.19,28739.52,184.57 -7990.11,28767.99,184.55 -7948.90,28796.27,184.53 -7907.55,28824.35,184.51 -7866.07,28852.24,184.49 -7824.47,28879.95,184.46 -7782.74,28907.47,184.43 -7740.90,28934.80,184.40 -7698.93,28961.95,184.37 -7656.84,28988.93,184.34 -7614.64,29015.72,184.31 -7572.32,29042.33,184.27 -7529.90,29068.77,184.23 -7487.37,29095.04,184.20 -7444.72,29121.13,184.15 -7401.98,29147.06,184.11 -7359.13,29172.81,184.07 -7316.18,29198.40,184.03 -7273.13,29223.82,183.98 -7229.99,29249.08,183.93 -7186.75,29274.17,183.88 -7143.41,29299.11,183.83 -7099.99,29323.89,183.78 -7056.47,29348.51,183.73 -7012.87,29372.97,183.67 -6969.18,29397.29,183.62 -6925.40,29421.45,183.56 -6881.54,29445.45,183.50 -6837.60,29469.31,183.45 -6793.58,29493.02,183.39 -6749.47,29516.59,183.32 -6705.30,29540.01,183.26 -6661.04,29563.28,183.20 -6616.71,29586.42,183.14 -6572.30,29609.41,183.07 -6527.82,29632.27,183.00 -6483.28,29654.98,182.94">
        <param key="road_class" value="highway"/>
    </edge>
    <edge id="hwA10" from="a10" to="a11" numLanes="3" speed="55.556" priority="10" shape="-8727.03,28249.09,184.78 -8765.38,28216.77,184.82 -8803.54,28184.24,184.86 -8841.51,28151.47,184.90 -8879.29,28118.49,184.95 -8916.87,28085.28,185.01 -8954.25,28051.85,185.07 -8991.43,28018.19,185.14 -9028.41,27984.31,185.21 -9065.18,27950.20,185.28 -9101.73,27915.86,185.36 -9138.08,27881.29,185.44 -9174.20,27846.50,185.53 -9210.10,27811.48,185.63 -9245.79,27776.22,185.72 -9281.24,27740.74,185.82 -9316.46,27705.03,185.93 -9351.46,27669.09,186.04 -9386.21,27632.92,186.16 -9420.73,27596.53,186.28 -9455.00,27559.90,186.40 -9489.03,27523.05,186.53 -9522.81,27485.96,186.66 -9556.35,27448.65,186.79 -9589.62,27411.12,186.93 -9622.65,27373.35,187.07 -9655.41,27335.36,187.22 -9687.91,27297.15,187.37 -9720.15,27258.71,187.52 -9752.11,27220.05,187.68 -9783.82,27181.17,187.84 -9815.24,27142.06,188.00 -9846.39,27102.74,188.17 -9877.27,27063.20,188.34 -9907.87,27023.44,188.51 -9938.18,26983.47,188.69 -9968.22,26943.28,188.86 -9997.96,26902.88,189.05 -10027.42,26862.28,189.23 -10056.59,26821.45,189.41 -10085.47,26780.43,189.60 -10114.05,26739.20,189.79 -10142.34,26697.77,189.99 -10170.33,26656.13,190.18 -10198.03,26614.30,190.38 -10225.42,26572.27,190.58 -10252.52,26530.04,190.78 -10279.31,26487.62,190.98 -10305.80,26445.02,191.18 -10331.98,26402.23,191.39 -10357.86,26359.25,191.59 -10383.44,26316.09,191.80 -10408.71,26272.74,192.01 -10433.67,26229.23,192.22">
        <param key="road_class" value="highway"/>
    </edge>
    <edge id="hwB10" from="b11" to="b10" numLanes="2" speed="55.556" priority="10" shape="-10405.85,26213.40,192.22 -10381.00,26256.73,192.01 -10355.85,26299.87,191.80 -10330.39,26342.84,191.59 -10304.63,26385.62,191.39 -10278.56,26428.22,191.18 -10252.19,26470.64,190.98 -10225.52,26512.86,190.78 -10198.55,26554.89,190.58 -10171.28,26596.73,190.38 -10143.72,26638.37,190.18 -10115.85,26679.82,189.99 -10087.69,26721.06,189.79 -10059.24,26762.10,189.60 -10030.49,26802.95,189.41 -10001.45,26843.58,189.23 -9972.13,26884.00,189.05 -9942.52,26924.22,188.86 -9912.62,26964.22,188.69 -9882.44,27004.02,188.51 -9851.98,27043.60,188.34 -9821.25,27082.96,188.17 -9790.23,27122.11,188.00 -9758.94,27161.03,187.84 -9727.38,27199.74,187.68 -9695.55,27238.24,187.52 -9663.46,27276.50,187.37 -9631.10,27314.55,187.22 -9598.48,27352.37,187.07 -9565.61,27389.97,186.93 -9532.47,27427.34,186.79 -9499.08,27464.49,186.66 -9465.45,27501.41,186.53 -9431.56,27538.11,186.40 -9397.43,27574.58,186.28 -9363.06,27610.83,186.16 -9328.45,27646.85,186.04 -9293.61,27682.63,185.93 -9258.53,27718.20,185.82 -9223.22,27753.53,185.72 -9187.69,27788.64,185.63 -9151.93,27823.52,185.53 -9115.95,27858.18,185.44 -9079.75,27892.60,185.36 -9043.34,27926.81,185.28 -9006.72,27960.78,185.21 -8969.89,27994.53,185.14 -8932.85,28028.06,185.07 -8895.61,28061.37,185.01 -8858.17,28094.45,184.95 -8820.53,28127.31,184.90 -8782.71,28159.94,184.86 -8744.69,28192.36,184.82 -8706.48,28224.56,184.78">
        <param key="road_class" value="highway"/>
    </edge>
    <edge id="hwA11" from="a11" to="a12" numLanes="3" speed="55.556" priority="10" shape="-10433.67,26229.23,192.22 -10458.29,26185.58,192.43 -10482.61,26141.77,192.64 -10506.62,26097.78,192.85 -10530.32,26053.63,193.06 -10553.72,26009.32,193.27 -10576.81,25964.84,193.48 -10599.59,25920.21,193.69 -10622.07,25875.42,193.91 -10644.23,25830.49,194.12 -10666.09,25785.40,194.33 -10687.65,25740.16,194.54 -10708.90,25694.79,194.75 -10729.85,25649.27,194.96 -10750.50,25603.61,195.17">
        <param key="road_class" value="highway"/>
    </edge>
    <edge id="hwB11" from="b12" to="b11" numLanes="2" speed="55.556" priority="10" shape="-10721.30,25590.53,195.17 -10700.74,25635.99,194.96 -10679.88,25681.31,194.75 -10658.72,25726.50,194.54 -10637.26,25771.53,194.33 -10615.49,25816.43,194.12 -10593.41,25861.17,193.91 -10571.04,25905.76,193.69 -10548.36,25950.20,193.48 -10525.37,25994.48,193.27 -10502.08,26038.59,193.06 -10478.48,26082.55,192.85 -10454.58,26126.34,192.64 -10430.37,26169.95,192.43 -10405.85,26213.40,192.22">
        <param key="road_class" value="highway"/>
    </edge>
    <edge id="hwA12" from="a12" to="a13" numLanes="3" speed="55.556" priority="10" shape="-10750.50,25603.61,195.17 -10771.17,25557.10,195.38 -10791.52,25510.44,195.60 -10811.57,25463.65,195.81 -10831.31,25416.74,196.01 -10850.75,25369.69,196.22 -10869.88,25322.52,196.43 -10888.71,25275.24,196.63 -10907.25,25227.83,196.84 -10925.48,25180.31,197.04 -10943.42,25132.69,197.24 -10961.07,25084.95,197.43 -10978.42,25037.11,197.63 -10995.49,24989.16,197.82 -11012.27,24941.12,198.01 -11028.78,24892.97,198.20 -11045.00,24844.74,198.39 -11060.94,24796.41,198.57 -11076.61,24748.00,198.75 -11092.02,24699.50,198.93 -11107.15,24650.92,199.10 -11122.02,24602.26,199.27 -11136.63,24553.52,199.44 -11150.99,24504.70,199.60 -11165.09,24455.82,199.76 -11178.95,24406.86,199.92 -11192.55,24357.84,200.08 -11205.92,24308.75,200.23 -11219.05,24259.60,200.37 -11231.95,24210.39,200.52 -11244.62,24161.12,200.66 -11257.06,24111.80,200.79 -11269.29,24062.42,200.92 -11281.29,24012.99,201.05 -11293.09,23963.52,201.17 -11304.68,23913.99,201.29 -11316.07,23864.42,201.41 -11327.26,23814.81,201.52 -11338.26,23765.15,201.62 -11349.07,23715.46,201.72 -11359.70,23665.72,201.82 -11370.15,23615.96,201.91 -11380.43,23566.16,202.00 -11390.54,23516.32,202.08 -11400.49,23466.45,202.16 -11410.28,23416.56,202.23 -11419.92,23366.64,202.30 -11429.42,23316.69,202.36 -11438.77,23266.71,202.42 -11447.99,23216.72,202.47 -11457.07,23166.70,202.52 -11466.04,23116.66,202.56 -11474.88,23066.60,202.60 -11483.61,23016.52,202.63 -11492.23,22966.43,202.66 -11500.75,22916.32,202.68 -11509.18,22866.19,202.70 -11517.51,22816.05,202.71 -11525.76,22765.90,202.72 -11533.92,22715.74,202.72">
        <param key="road_class" value="highway"/>
    </edge>
    <edge id="hwB12" from="b13" to="b12" numLanes="2" speed="55.556" priority="10" shape="-11502.34,22710.62,202.72 -11494.18,22760.74,202.72 -11485.94,22810.83,202.71 -11477.61,22860.92,202.70 -11469.20,22910.98,202.68 -11460.69,22961.03,202.66 -11452.08,23011.06,202.63 -11443.36,23061.07,202.60 -11434.53,23111.05,202.56 -11425.58,23161.02,202.52 -11416.51,23210.96,202.47 -11407.31,23260.87,202.42 -11397.97,23310.76,202.36 -11388.50,23360.61,202.30 -11378.87,23410.45,202.23 -11369.10,23460.24,202.16 -11359.17,23510.01,202.08 -11349.08,23559.74,202.00 -11338.82,23609.44,201.91 -11328.40,23659.09,201.82 -11317.79,23708.71,201.72 -11307.01,23758.29,201.62 -11296.03,23807.83,201.52 -11284.87,23857.32,201.41 -11273.51,23906.76,201.29 -11261.95,23956.16,201.17 -11250.18,24005.51,201.05 -11238.21,24054.80,200.92 -11226.02,24104.04,200.79 -11213.61,24153.23,200.66 -11200.98,24202.35,200.52 -11188.12,24251.42,200.37 -11175.03,24300.42,200.23 -11161.70,24349.36,200.08 -11148.13,24398.23,199.92 -11134.32,24447.03,199.76 -11120.27,24495.76,199.60 -11105.96,24544.41,199.44 -11091.40,24592.98,199.27 -11076.57,24641.49,199.10 -11061.49,24689.90,198.93 -11046.14,24738.23,198.75 -11030.53,24786.47,198.57 -11014.64,24834.63,198.39 -10998.47,24882.69,198.20 -10982.03,24930.65,198.01 -10965.31,24978.52,197.82 -10948.31,25026.28,197.63 -10931.02,25073.95,197.43 -10913.44,25121.50,197.24 -10895.57,25168.94,197.04 -10877.41,25216.28,196.84 -10858.95,25263.49,196.63 -10840.19,25310.59,196.43 -10821.14,25357.57,196.22 -10801.78,25404.42,196.01 -10782.12,25451.15,195.81 -10762.15,25497.74,195.60 -10741.88,25544.20,195.38 -10721.30,25590.53,195.17">
        <param key="road_class" value="highway"/>
    </edge>
    <edge id="hwA13" from="a13" to="a14" numLanes="3" speed="55.556" priority="10" shape="-11533.92,22715.74,202.72 -11542.02,22665.57,202.72 -11550.05,22615.39,202.70 -11558.01,22565.20,202.67 -11565.92,22515.01,202.63 -11573.78,22464.81,202.57 -11581.60,22414.60,202.51 -11589.38,22364.39,202.43 -11597.12,22314.18,202.34 -11604.84,22263.96,202.24 -11612.54,22213.75,202.13 -11620.22,22163.53,202.01 -11627.89,22113.31,201.87 -11635.56,22063.10,201.73 -11643.23,22012.88,201.57 -11650.90,21962.67,201.40 -11658.59,21912.47,201.22 -11666.30,21862.26,201.03 -11674.03,21812.07,200.83 -11681.79,21761.87,200.62 -11689.59,21711.69,200.40 -11697.42,21661.51,200.17 -11705.30,21611.35,199.92 -11713.22,21561.19,199.67 -11721.20,21511.04,199.41 -11729.24,21460.90,199.14 -11737.35,21410.78,198.85 -11745.52,21360.66,198.56 -11753.76,21310.56,198.26 -11762.08,21260.48,197.95 -11770.47,21210.40,197.63 -11778.96,21160.35,197.30 -11787.52,21110.31,196.97 -11796.18,21060.28,196.62 -11804.94,21010.28,196.27 -11813.79,20960.29,195.90 -11822.74,20910.32,195.54 -11831.79,20860.37,195.16 -11840.95,20810.44,194.77 -11850.22,20760.53,194.38 -11859.59,20710.64,193.98 -11869.08,20660.77,193.58 -11878.68,20610.93,193.16 -11888.39,20561.10,192.75 -11898.21,20511.30,192.32 -11908.15,20461.53,191.89 -11918.21,20411.77,191.45 -11928.38,20362.04,191.01 -11938.67,20312.33,190.57 -11949.08,20262.65,190.12 -11959.60,20212.99,189.66 -11970.23,20163.36,189.20 -11980.98,20113.75,188.74 -11991.84,20064.16,188.27 -12002.82,20014.60,187.80 -12013.90,19965.06,187.32 -12025.09,19915.55,186.84 -12036.38,19866.06,186.36 -12047.78,19816.59,185.88 -12059.27,19767.14,185.40">
        <param key="road_class" value="highway"/>
    </edge>
    <edge id="hwB13" from="b14" to="b13" numLanes="2" speed="55.556" priority="10" shape="-12028.11,19759.86,185.40 -12016.60,19809.37,185.88 -12005.19,19858.91,186.36 -11993.88,19908.46,186.84 -11982.68,19958.04,187.32 -11971.58,20007.65,187.80 -11960.59,20057.28,188.27 -11949.72,20106.94,188.74 -11938.95,20156.62,189.20 -11928.30,20206.33,189.66 -11917.76,20256.06,190.12 -11907.34,20305.81,190.57 -11897.04,20355.59,191.01 -11886.85,20405.39,191.45 -11876.78,20455.22,191.89 -11866.82,20505.07,192.32 -11856.98,20554.95,192.75 -11847.26,20604.84,193.16 -11837.65,20654.76,193.58 -11828.15,20704.70,193.98 -11818.76,20754.65,194.38 -11809.48,20804.63,194.77 -11800.31,20854.63,195.16 -11791.25,20904.64,195.54 -11782.29,20954.68,195.90 -11773.42,21004.73,196.27 -11764.66,21054.80,196.62 -11755.99,21104.88,196.97 -11747.41,21154.98,197.30 -11738.92,21205.08,197.63 -11730.51,21255.21,197.95 -11722.19,21305.34,198.26 -11713.94,21355.49,198.56 -11705.76,21405.65,198.85 -11697.65,21455.82,199.14 -11689.60,21505.99,199.41 -11681.62,21556.18,199.67 -11673.69,21606.37,199.92 -11665.80,21656.57,200.17 -11657.97,21706.77,200.40 -11650.17,21756.98,200.62 -11642.41,21807.19,200.83 -11634.67,21857.40,201.03 -11626.96,21907.62,201.22 -11619.27,21957.83,201.40 -11611.59,22008.05,201.57 -11603.93,22058.27,201.73 -11596.26,22108.48,201.87 -11588.59,22158.69,202.01 -11580.91,22208.90,202.13 -11573.21,22259.11,202.24 -11565.50,22309.31,202.34 -11557.75,22359.51,202.43 -11549.98,22409.69,202.51 -11542.17,22459.87,202.57 -11534.31,22510.04,202.63 -11526.41,22560.21,202.67 -11518.45,22610.36,202.70 -11510.43,22660.50,202.72 -11502.34,22710.62,202.72">
        <param key="road_class" value="highway"/>
    </edge>
    <edge id="hwA14" from="a14" to="a15" numLanes="2" speed="36.111" priority="10" shape="-12059.27,19767.14,185.40 -12070.75,19718.23,184.91 -12082.31,19669.34,184.43 -12093.97,19620.48,183.95 -12105.71,19571.63,183.46 -12117.53,19522.79,182.97 -12129.43,19473.98,182.49 -12141.41,19425.19,182.00 -12153.46,19376.41,181.51 -12165.57,19327.64,181.03 -12177.75,19278.89,180.54 -12189.98,19230.15,180.05 -12202.27,19181.43,179.57 -12214.60,19132.71,179.09 -12226.98,19084.00,178.61 -12239.40,19035.31,178.13 -12251.85,18986.62,177.65 -12264.33,18937.93,177.18 -12276.84,18889.25,176.70 -12289.36,18840.57,176.24 -12301.89,18791.89,175.77 -12314.43,18743.21,175.31 -12326.98,18694.54,174.85">
        <param key="road_class" value="highway"/>
    </edge>
    <edge id="hwB14" from="b15" to="b14" numLanes="2" speed="36.111" priority="10" shape="-12295.99,18686.55,174.85 -12283.45,18735.23,175.31 -12270.90,18783.91,175.77 -12258.37,18832.59,176.24 -12245.85,18881.28,176.70 -12233.34,18929.98,177.18 -12220.85,18978.68,177.65 -12208.40,19027.39,178.13 -12195.97,19076.11,178.61 -12183.59,19124.84,179.09 -12171.24,19173.59,179.57 -12158.95,19222.34,180.05 -12146.71,19271.12,180.54 -12134.52,19319.91,181.03 -12122.40,19368.71,181.51 -12110.34,19417.54,182.00 -12098.35,19466.38,182.49 -12086.44,19515.24,182.97 -12074.60,19564.12,183.46 -12062.85,19613.02,183.95 -12051.18,19661.95,184.43 -12039.60,19710.90,184.91 -12028.11,19759.86,185.40">
        <param key="road_class" value="highway"/>
    </edge>
    <edge id="hwA15" from="a15" to="a16" numLanes="2" speed="36.111" priority="10" shape="-12326.98,18694.54,174.85 -12339.45,18646.11,174.40 -12351.91,18597.69,173.95 -12364.35,18549.25,173.51 -12376.78,18500.81,173.07 -12389.18,18452.37,172.64 -12401.54,18403.91,172.21 -12413.87,18355.44,171.79 -12426.16,18306.95,171.37 -12438.39,18258.46,170.96 -12450.57,18209.94,170.55 -12462.69,18161.41,170.16 -12474.74,18112.86,169.76 -12486.72,18064.29,169.38 -12498.61,18015.70,169.00">
        <param key="road_class" value="highway"/>
    </edge>
    <edge id="hwB15" from="b16" to="b15" numLanes="2" speed="36.111" priority="10" shape="-12467.53,18008.11,169.00 -12455.64,18056.65,169.38 -12443.67,18105.17,169.76 -12431.64,18153.68,170.16 -12419.53,18202.17,170.55 -12407.36,18250.64,170.96 -12395.13,18299.11,171.37 -12382.86,18347.56,171.79 -12370.54,18396.01,172.21 -12358.17,18444.44,172.64 -12345.78,18492.87,173.07 -12333.36,18541.30,173.51 -12320.92,18589.72,173.95 -12308.46,18638.14,174.40 -12295.99,18686.55,174.85">
        <param key="road_class" value="highway"/>
    </edge>
    <edge id="hwA16" from="a16" to="a17" numLanes="2" speed="36.111" priority="10" shape="-12498.61,18015.70,169.00 -12510.43,17967.08,168.63 -12522.15,17918.45,168.27 -12533.78,17869.78,167.91 -12545.31,17821.09,167.56 -12556.73,17772.38,167.22 -12568.03,17723.63,166.89 -12579.22,17674.86,166.57 -12590.28,17626.06,166.26 -12601.21,17577.22,165.95 -12612.01,17528.36,165.65 -12622.66,17479.46,165.36 -12633.17,17430.52,165.09 -12643.52,17381.55,164.82 -12653.72,17332.55,164.56 -12663.76,17283.51,164.31 -12673.62,17234.44,164.07 -12683.31,17185.33,163.84 -12692.82,17136.18,163.62 -12702.15,17087.00,163.41 -12711.29,17037.78,163.21 -12720.24,16988.52,163.02 -12728.98,16939.22,162.84 -12737.52,16889.89,162.67 -12745.85,16840.52,162.51 -12753.97,16791.11,162.37 -12761.86,16741.66,162.23 -12769.54,16692.18,162.11 -12776.98,16642.66,161.99 -12784.20,16593.11,161.89 -12791.17,16543.52,161.80 -12797.91,16493.90,161.72 -12804.39,16444.24,161.65 -12810.63,16394.55,161.59 -12816.61,16344.82,161.55 -12822.34,16295.07,161.51 -12827.80,16245.28,161.49 -12833.00,16195.47,161.48 -12837.93,16145.62,161.48 -12842.58,16095.75,161.48 -12846.96,16045.85,161.50 -12851.06,15995.93,161.52 -12854.87,15945.98,161.55 -12858.39,15896.02,161.59 -12861.63,15846.03,161.63 -12864.57,15796.02,161.69 -12867.22,15746.00,161.75 -12869.57,15695.95,161.82 -12871.61,15645.90,161.89 -12873.36,15595.83,161.98 -12874.79,15545.76,162.07 -12875.92,15495.67,162.17 -12876.73,15445.57,162.27 -12877.24,15395.48,162.39 -12877.42,15345.38,162.51 -12877.29,15295.28,162.63 -12876.85,15245.18,162.77 -12876.08,15195.08,162.91 -12874.99,15144.99,163.06 -12873.57,15094.90,163.21 -12871.84,15044.83,163.38 -12869.77,14994.77,163.55 -12867.38,14944.72,163.72 -12864.67,14894.69,163.90 -12861.62,14844.68,164.09 -12858.25,14794.69,164.29 -12854.55,14744.72,164.49 -12850.52,14694.78,164.69 -12846.16,14644.86,164.91 -12841.48,14594.97,165.13 -12836.46,14545.12,165.35 -12831.11,14495.30,165.58">
        <param key="road_class" value="highway"/>
    </edge>
    <edge id="hwB16" from="b17" to="b16" numLanes="2" speed="36.111" priority="10" shape="-12799.31,14498.82,165.58 -12804.63,14548.43,165.35 -12809.63,14598.08,165.13 -12814.29,14647.75,164.91 -12818.63,14697.46,164.69 -12822.65,14747.19,164.49 -12826.33,14796.95,164.29 -12829.69,14846.73,164.09 -12832.72,14896.53,163.90 -12835.43,14946.35,163.72 -12837.80,14996.19,163.55 -12839.86,15046.04,163.38 -12841.59,15095.91,163.21 -12843.00,15145.79,163.06 -12844.08,15195.67,162.91 -12844.85,15245.56,162.77 -12845.29,15295.46,162.63 -12845.42,15345.36,162.51 -12845.24,15395.26,162.39 -12844.74,15445.16,162.27 -12843.92,15495.05,162.17 -12842.80,15544.93,162.07 -12841.37,15594.82,161.98 -12839.64,15644.69,161.89 -12837.60,15694.55,161.82 -12835.26,15744.40,161.75 -12832.62,15794.23,161.69 -12829.69,15844.05,161.63 -12826.47,15893.86,161.59 -12822.95,15943.64,161.55 -12819.16,15993.41,161.52 -12815.07,16043.15,161.50 -12810.71,16092.87,161.48 -12806.07,16142.56,161.48 -12801.16,16192.23,161.48 -12795.99,16241.88,161.49 -12790.54,16291.50,161.51 -12784.83,16341.08,161.55 -12778.87,16390.64,161.59 -12772.65,16440.17,161.65 -12766.19,16489.67,161.72 -12759.47,16539.14,161.80 -12752.52,16588.58,161.89 -12745.33,16637.98,161.99 -12737.90,16687.35,162.11 -12730.25,16736.69,162.23 -12722.38,16785.99,162.37 -12714.29,16835.26,162.51 -12705.98,16884.49,162.67 -12697.46,16933.70,162.84 -12688.74,16982.86,163.02 -12679.82,17031.99,163.21 -12670.70,17081.09,163.41 -12661.40,17130.16,163.62 -12651.91,17179.19,163.84 -12642.24,17228.19,164.07 -12632.39,17277.15,164.31 -12622.38,17326.08,164.56 -12612.21,17374.98,164.82 -12601.87,17423.85,165.09 -12591.39,17472.69,165.36 -12580.75,17521.50,165.65 -12569.98,17570.27,165.95 -12559.06,17619.02,166.26 -12548.02,17667.75,166.57 -12536.85,17716.44,166.89 -12525.56,17765.11,167.22 -12514.16,17813.76,167.56 -12502.65,17862.38,167.91 -12491.04,17910.98,168.27 -12479.33,17959.56,168.63 -12467.53,18008.11,169.00">
        <param key="road_class" value="highway"/>
    </edge>
    <edge id="hwA17" from="a17" to="a18" numLanes="2" speed="36.111" priority="10" shape="-12831.11,14495.30,165.58 -12825.44,14445.52,165.82 -12819.44,14395.77,166.06 -12813.11,14346.07,166.30 -12806.45,14296.41,166.55 -12799.47,14246.80,166.81 -12792.16,14197.22,167.07 -12784.53,14147.70,167.34 -12776.58,14098.24,167.61 -12768.31,14048.82,167.88 -12759.71,13999.46,168.16 -12750.80,13950.16,168.44 -12741.57,13900.91,168.73 -12732.02,13851.73,169.02 -12722.17,13802.61,169.31 -12712.00,13753.55,169.61 -12701.52,13704.55,169.91 -12690.73,13655.63,170.22 -12679.64,13606.77,170.52 -12668.25,13557.99,170.83 -12656.55,13509.27,171.14 -12644.56,13460.63,171.46 -12632.27,13412.06,171.77 -12619.69,13363.57,172.09 -12606.82,13315.16,172.41 -12593.66,13266.82,172.73 -12580.21,13218.57,173.06 -12566.49,13170.39,173.38 -12552.48,13122.30,173.71 -12538.20,13074.29,174.04 -12523.64,13026.35,174.36 -12508.82,12978.51,174.69 -12493.73,12930.75,175.02 -12478.37,12883.07,175.35 -12462.76,12835.48,175.68 -12446.88,12787.98,176.01 -12430.75,12740.56,176.34 -12414.37,12693.23,176.67 -12397.75,12645.99,177.00 -12380.87,12598.83,177.32 -12363.76,12551.76,177.65 -12346.41,12504.79,177.97 -12328.82,12457.90,178.30 -12311.01,12411.10,178.62 -12292.96,12364.38,178.94 -12274.69,12317.75,179.26 -12256.20,12271.22,179.57 -12237.49,12224.77,179.89 -12218.57,12178.41,180.20 -12199.44,12132.14,180.51 -12180.09,12085.95,180.81 -12160.55,12039.86,181.12 -12140.80,11993.85,181.42 -12120.85,11947.92,181.71 -12100.71,11902.08,182.01 -12080.38,11856.33,182.30 -12059.86,11810.66,182.58 -12039.16,11765.08,182.87 -12018.27,11719.58,183.14 -11997.20,11674.17,183.42 -11975.96,11628.84,183.69 -11954.55,11583.59,183.95 -11932.97,11538.42,184.21 -11911.21,11493.33,184.47 -11889.30,11448.33,184.72 -11867.23,11403.40,184.96 -11844.99,11358.55,185.20 -11822.61,11313.78,185.44 -11800.07,11269.09,185.67 -11777.38,11224.47,185.89 -11754.54,11179.94,186.11 -11731.56,11135.47,186.32">
        <param key="road_class" value="highway"/>
    </edge>
    <edge id="hwB17" from="b18" to="b17" numLanes="2" speed="36.111" priority="10" shape="-11703.16,11150.21,186.32 -11726.09,11194.58,186.11 -11748.88,11239.03,185.89 -11771.52,11283.55,185.67 -11794.01,11328.14,185.44 -11816.35,11372.81,185.20 -11838.53,11417.56,184.96 -11860.56,11462.39,184.72 -11882.42,11507.29,184.47 -11904.12,11552.27,184.21 -11925.65,11597.33,183.95 -11947.01,11642.47,183.69 -11968.20,11687.69,183.42 -11989.21,11732.99,183.14 -12010.05,11778.37,182.87 -12030.70,11823.84,182.58 -12051.17,11869.39,182.30 -12071.44,11915.02,182.01 -12091.53,11960.73,181.71 -12111.42,12006.53,181.42 -12131.11,12052.41,181.12 -12150.61,12098.38,180.81 -12169.89,12144.43,180.51 -12188.97,12190.57,180.20 -12207.84,12236.79,179.89 -12226.49,12283.11,179.57 -12244.93,12329.50,179.26 -12263.14,12375.98,178.94 -12281.13,12422.55,178.62 -12298.89,12469.21,178.30 -12316.42,12515.95,177.97 -12333.72,12562.78,177.65 -12350.77,12609.69,177.32 -12367.59,12656.69,177.00 -12384.16,12703.77,176.67 -12400.49,12750.95,176.34 -12416.56,12798.20,176.01 -12432.38,12845.54,175.68 -12447.94,12892.96,175.35 -12463.24,12940.47,175.02 -12478.28,12988.07,174.69 -12493.05,13035.74,174.36 -12507.55,13083.49,174.04 -12521.78,13131.33,173.71 -12535.74,13179.25,173.38 -12549.41,13227.25,173.06 -12562.81,13275.32,172.73 -12575.91,13323.47,172.41 -12588.74,13371.70,172.09 -12601.27,13420.01,171.77 -12613.51,13468.39,171.46 -12625.46,13516.84,171.14 -12637.11,13565.36,170.83 -12648.46,13613.95,170.52 -12659.50,13662.62,170.22 -12670.25,13711.35,169.91 -12680.68,13760.14,169.61 -12690.81,13809.00,169.31 -12700.63,13857.92,169.02 -12710.14,13906.91,168.73 -12719.33,13955.95,168.44 -12728.20,14005.05,168.16 -12736.76,14054.21,167.88 -12745.00,14103.42,167.61 -12752.92,14152.68,167.34 -12760.52,14202.00,167.07 -12767.80,14251.36,166.81 -12774.75,14300.76,166.55 -12781.38,14350.22,166.30 -12787.68,14399.71,166.06 -12793.66,14449.25,165.82 -12799.31,14498.82,165.58">
        <param key="road_class" value="highway"/>
    </edge>
    <edge id="hwA18" from="a18" to="a19" numLanes="2" speed="36.111" priority="10" shape="-11731.56,11135.47,186.32 -11708.44,11091.08,186.53 -11685.18,11046.77,186.73 -11661.78,11002.52,186.92 -11638.25,10958.35,187.11 -11614.58,10914.25,187.29 -11590.79,10870.23,187.46 -11566.87,10826.27,187.63 -11542.82,10782.38,187.79 -11518.65,10738.56,187.95 -11494.36,10694.80,188.10 -11469.95,10651.12,188.24 -11445.42,10607.50,188.37 -11420.78,10563.94,188.50 -11396.02,10520.46,188.62">
        <param key="road_class" value="highway"/>
    </edge>
    <edge id="hwB18" from="b19" to="b18" numLanes="2" speed="36.111" priority="10" shape="-11368.23,10536.32,188.62 -11392.95,10579.74,188.50 -11417.55,10623.22,188.37 -11442.03,10666.76,188.24 -11466.40,10710.37,188.10 -11490.65,10754.05,187.95 -11514.78,10797.79,187.79 -11538.78,10841.60,187.63 -11562.66,10885.48,187.46 -11586.41,10929.43,187.29 -11610.03,10973.44,187.11 -11633.51,11017.53,186.92 -11656.87,11061.68,186.73 -11680.08,11105.91,186.53 -11703.16,11150.21,186.32">
        <param key="road_class" value="highway"/>
    </edge>
    <edge id="hwA19" from="a19" to="a20" numLanes="2" speed="36.111" priority="10" shape="-11396.02,10520.46,188.62 -11369.28,10473.78,188.74 -11342.41,10427.17,188.85 -11315.42,10380.64,188.95 -11288.31,10334.18,189.05 -11261.07,10287.80,189.13 -11233.71,10241.48,189.21 -11206.24,10195.24,189.28 -11178.65,10149.06,189.34">
        <param key="road_class" value="highway"/>
    </edge>
    <edge id="hwB19" from="b20" to="b19" numLanes="2" speed="36.111" priority="10" shape="-11151.20,10165.51,189.34 -11178.75,10211.62,189.28 -11206.18,10257.79,189.21 -11233.50,10304.04,189.13 -11260.69,10350.35,189.05 -11287.76,10396.74,188.95 -11314.71,10443.19,188.85 -11341.53,10489.72,188.74 -11368.23,10536.32,188.62">
        <param key="road_class" value="highway"/>
    </edge>
    <edge id="hwA20" from="a20" to="a21" numLanes="2" speed="33.333" priority="10" shape="-11178.65,10149.06,189.34 -11152.80,10106.05,189.39 -11126.86,10063.10,189.43 -11100.82,10020.21,189.46 -11074.68,9977.37,189.48 -11048.44,9934.60,189.50 -11022.11,9891.88,189.51 -10995.68,9849.23,189.51 -10969.16,9806.63,189.51 -10942.54,9764.09,189.51 -10915.84,9721.62,189.51 -10889.04,9679.19,189.52 -10862.14,9636.83,189.52 -10835.16,9594.53,189.52 -10808.08,9552.28,189.53 -10780.91,9510.10,189.53 -10753.65,9467.97,189.54 -10726.30,9425.90,189.55 -10698.86,9383.89,189.55 -10671.33,9341.94,189.56 -10643.70,9300.05,189.57 -10615.99,9258.22,189.58 -10588.18,9216.46,189.59 -10560.28,9174.75,189.60 -10532.29,9133.10,189.61 -10504.21,9091.52,189.62 -10476.04,9050.00,189.64 -10447.77,9008.54,189.65 -10419.41,8967.14,189.66 -10390.95,8925.81,189.68 -10362.40,8884.55,189.69 -10333.76,8843.35,189.71 -10305.01,8802.21,189.72 -10276.18,8761.15,189.74 -10247.24,8720.15,189.76 -10218.21,8679.22,189.77 -10189.08,8638.36,189.79 -10159.84,8597.57,189.81 -10130.51,8556.85,189.83 -10101.08,8516.21,189.85 -10071.54,8475.64,189.87 -10041.90,8435.14,189.89 -10012.16,8394.72,189.91 -9982.31,8354.38,189.93 -9952.36,8314.11,189.95 -9922.30,8273.92,189.98 -9892.13,8233.82,190.00 -9861.86,8193.79,190.02 -9831.47,8153.85,190.05 -9800.97,8113.99,190.07 -9770.36,8074.22,190.09 -9739.64,8034.53,190.12 -9708.80,7994.94,190.14 -9677.85,7955.43,190.17 -9646.78,7916.01,190.20 -9615.59,7876.68,190.22 -9584.29,7837.45,190.25 -9552.86,7798.31,190.27 -9521.32,7759.27,190.30 -9489.65,7720.33,190.33 -9457.86,7681.49,190.36 -9425.95,7642.74,190.38 -9393.91,7604.10,190.41 -9361.75,7565.56,190.44 -9329.46,7527.13,190.47 -9297.05,7488.81,190.49 -9264.50,7450.59,190.52 -9231.83,7412.48,190.55 -9199.02,7374.49,190.58 -9166.09,7336.60,190.61 -9133.02,7298.83,190.64">
        <param key="road_class" value="highway"/>
    </edge>
    <edge id="hwB20" from="b21" to="b20" numLanes="2" speed="33.333" priority="10" shape="-9108.98,7319.96,190.64 -9141.97,7357.64,190.61 -9174.84,7395.44,190.58 -9207.57,7433.35,190.55 -9240.17,7471.38,190.52 -9272.65,7509.51,190.49 -9305.00,7547.76,190.47 -9337.22,7586.11,190.44 -9369.31,7624.57,190.41 -9401.28,7663.13,190.38 -9433.13,7701.79,190.36 -9464.86,7740.56,190.33 -9496.46,7779.42,190.30 -9527.94,7818.39,190.27 -9559.30,7857.45,190.25 -9590.55,7896.61,190.22 -9621.67,7935.86,190.20 -9652.68,7975.20,190.17 -9683.58,8014.63,190.14 -9714.36,8054.16,190.12 -9745.03,8093.77,190.09 -9775.58,8133.47,190.07 -9806.03,8173.26,190.05 -9836.36,8213.13,190.02 -9866.59,8253.09,190.00 -9896.70,8293.13,189.98 -9926.71,8333.24,189.95 -9956.61,8373.44,189.93 -9986.41,8413.72,189.91 -10016.11,8454.07,189.89 -10045.70,8494.50,189.87 -10075.18,8535.01,189.85 -10104.57,8575.59,189.83 -10133.86,8616.24,189.81 -10163.04,8656.97,189.79 -10192.13,8697.76,189.77 -10221.12,8738.63,189.76 -10250.01,8779.57,189.74 -10278.80,8820.57,189.72 -10307.50,8861.64,189.71 -10336.11,8902.78,189.69 -10364.61,8943.99,189.68 -10393.03,8985.26,189.66 -10421.35,9026.60,189.65 -10449.58,9067.99,189.64 -10477.71,9109.46,189.62 -10505.75,9150.98,189.61 -10533.71,9192.57,189.60 -10561.56,9234.22,189.59 -10589.33,9275.93,189.58 -10617.01,9317.70,189.57 -10644.59,9359.53,189.56 -10672.09,9401.42,189.55 -10699.49,9443.37,189.55 -10726.80,9485.38,189.54 -10754.03,9527.45,189.53 -10781.16,9569.58,189.53 -10808.20,9611.77,189.52 -10835.14,9654.01,189.52 -10862.00,9696.31,189.52 -10888.76,9738.68,189.51 -10915.43,9781.10,189.51 -10942.01,9823.58,189.51 -10968.50,9866.11,189.51 -10994.89,9908.71,189.51 -11021.18,9951.36,189.50 -11047.38,9994.07,189.48 -11073.48,10036.84,189.46 -11099.49,10079.67,189.43 -11125.39,10122.56,189.39 -11151.20,10165.51,189.34">
        <param key="road_class" value="highway"/>
    </edge>
    <edge id="hwA21" from="a21" to="a22" numLanes="2" speed="33.333" priority="10" shape="-9133.02,7298.83,190.64 -9099.82,7261.18,190.67 -9066.49,7223.65,190.69 -9033.02,7186.23,190.72 -8999.42,7148.94,190.75 -8965.68,7111.76,190.78 -8931.80,7074.71,190.81 -8897.79,7037.79,190.84 -8863.64,7000.99,190.87 -8829.35,6964.32,190.90 -8794.92,6927.78,190.92 -8760.35,6891.37,190.95 -8725.65,6855.10,190.98 -8690.80,6818.96,191.01 -8655.81,6782.95,191.04 -8620.68,6747.09,191.07 -8585.41,6711.36,191.09 -8549.99,6675.77,191.12 -8514.43,6640.32,191.15 -8478.73,6605.02,191.17 -8442.89,6569.86,191.20 -8406.90,6534.85,191.23 -8370.78,6499.98,191.25 -8334.50,6465.27,191.28 -8298.09,6430.70,191.31 -8261.53,6396.29,191.33 -8224.83,6362.03,191.36 -8187.98,6327.92,191.38 -8150.99,6293.96,191.40 -8113.86,6260.17,191.43 -8076.58,6226.53,191.45 -8039.16,6193.05,191.48 -8001.60,6159.73,191.50 -7963.89,6126.57,191.52 -7926.04,6093.57,191.54 -7888.06,6060.74,191.56 -7849.92,6028.07,191.58 -7811.65,5995.56,191.60 -7773.24,5963.23,191.62 -7734.69,5931.06,191.64 -7695.99,5899.05,191.66 -7657.16,5867.22,191.68 -7618.19,5835.56,191.70 -7579.08,5804.07,191.72 -7539.83,5772.75,191.73 -7500.44,5741.60,191.75 -7460.92,5710.63,191.77 -7421.26,5679.83,191.78 -7381.47,5649.20,191.80 -7341.54,5618.75,191.81 -7301.48,5588.48,191.82 -7261.29,5558.38,191.84 -7220.96,5528.46,191.85 -7180.50,5498.72,191.86 -7139.92,5469.16,191.87 -7099.20,5439.77,191.88 -7058.35,5410.57,191.89 -7017.38,5381.54,191.90 -6976.28,5352.70,191.91 -6935.05,5324.03,191.92 -6893.70,5295.55,191.92 -6852.23,5267.24,191.93 -6810.63,5239.12,191.93 -6768.91,5211.18,191.94 -6727.06,5183.42,191.94 -6685.10,5155.84,191.95 -6643.02,5128.45,191.95 -6600.82,5101.24,191.95 -6558.51,5074.21,191.95 -6516.08,5047.36,191.96 -6473.53,5020.69,191.96">
        <param key="road_class" value="highway"/>
    </edge>
    <edge id="hwB21" from="b22" to="b21" numLanes="2" speed="33.333" priority="10" shape="-6456.60,5047.84,191.96 -6499.02,5074.44,191.96 -6541.34,5101.21,191.95 -6583.54,5128.17,191.95 -6625.62,5155.30,191.95 -6667.59,5182.62,191.95 -6709.43,5210.12,191.94 -6751.16,5237.81,191.94 -6792.76,5265.67,191.93 -6834.25,5293.71,191.93 -6875.61,5321.94,191.92 -6916.84,5350.34,191.92 -6957.95,5378.93,191.91 -6998.94,5407.69,191.90 -7039.80,5436.64,191.89 -7080.53,5465.76,191.88 -7121.13,5495.06,191.87 -7161.61,5524.55,191.86 -7201.95,5554.20,191.85 -7242.17,5584.04,191.84 -7282.24,5614.05,191.82 -7322.19,5644.24,191.81 -7362.01,5674.61,191.80 -7401.69,5705.14,191.78 -7441.24,5735.86,191.77 -7480.65,5766.74,191.75 -7519.92,5797.80,191.73 -7559.06,5829.04,191.72 -7598.06,5860.44,191.70 -7636.93,5892.01,191.68 -7675.65,5923.76,191.66 -7714.24,5955.67,191.64 -7752.68,5987.75,191.62 -7790.99,6020.00,191.60 -7829.16,6052.41,191.58 -7867.18,6084.99,191.56 -7905.07,6117.74,191.54 -7942.81,6150.64,191.52 -7980.41,6183.71,191.50 -8017.87,6216.94,191.48 -8055.19,6250.33,191.45 -8092.37,6283.88,191.43 -8129.40,6317.58,191.40 -8166.29,6351.44,191.38 -8203.04,6385.46,191.36 -8239.64,6419.63,191.33 -8276.11,6453.96,191.31 -8312.42,6488.43,191.28 -8348.60,6523.06,191.25 -8384.64,6557.83,191.23 -8420.53,6592.75,191.20 -8456.28,6627.82,191.17 -8491.89,6663.03,191.15 -8527.35,6698.39,191.12 -8562.68,6733.88,191.09 -8597.86,6769.52,191.07 -8632.90,6805.30,191.04 -8667.80,6841.21,191.01 -8702.57,6877.27,190.98 -8737.19,6913.45,190.95 -8771.67,6949.77,190.92 -8806.02,6986.22,190.90 -8840.22,7022.80,190.87 -8874.29,7059.51,190.84 -8908.22,7096.35,190.81 -8942.02,7133.31,190.78 -8975.68,7170.40,190.75 -9009.21,7207.61,190.72 -9042.60,7244.94,190.69 -9075.86,7282.39,190.67 -9108.98,7319.96,190.64">
        <param key="road_class" value="highway"/>
    </edge>
    <edge id="hwA22" from="a22" to="a23" numLanes="2" speed="33.333" priority="10" shape="-6473.53,5020.69,191.96 -6430.99,4994.29,191.94 -6388.34,4968.06,191.90 -6345.58,4942.01,191.84 -6302.71,4916.15,191.75 -6259.73,4890.47,191.63 -6216.65,4864.97,191.48 -6173.45,4839.65,191.31 -6130.15,4814.51,191.12 -6086.75,4789.56,190.89 -6043.24,4764.78,190.65">
        <param key="road_class" value="highway"/>
    </edge>
    <edge id="hwB22" from="b23" to="b22" numLanes="2" speed="33.333" priority="10" shape="-6027.47,4792.62,190.65 -6070.86,4817.33,190.89 -6114.15,4842.22,191.12 -6157.33,4867.29,191.31 -6200.40,4892.54,191.48 -6243.38,4917.98,191.63 -6286.24,4943.59,191.75 -6329.00,4969.38,191.84 -6371.64,4995.35,191.90 -6414.17,5021.51,191.94 -6456.60,5047.84,191.96">
        <param key="road_class" value="highway"/>
    </edge>
    <edge id="town_start_out" from="b0" to="town_start_b" numLanes="1" speed="22.222" priority="5" shape="10407.65,27658.06,191.96 10637.81,26682.59,191.96">
        <param key="road_class" value="suburban"/>
    </edge>
    <edge id="town_start_loop" from="town_start_b" to="town_start_a" numLanes="1" speed="13.889" priority="5" shape="10637.81,26682.59,191.96 11407.28,27321.27,191.96">
        <param key="road_class" value="urban"/>
    </edge>
    <edge id="town_start_in" from="town_start_a" to="a0" numLanes="1" speed="22.222" priority="5" shape="11407.28,27321.27,191.96 10430.48,27680.48,191.96">
        <param key="road_class" value="suburban"/>
    </edge>
    <edge id="town_end_in" from="a23" to="town_end_a" numLanes="1" speed="22.222" priority="5" shape="-6043.24,4764.78,190.65 -5451.39,3912.28,190.65">
        <param key="road_class" value="suburban"/>
    </edge>
    <edge id="town_end_loop" from="town_end_a" to="town_end_b" numLanes="1" speed="13.889" priority="5" shape="-5451.39,3912.28,190.65 -5022.32,4815.55,190.65">
        <param key="road_class" value="urban"/>
    </edge>
    <edge id="town_end_out" from="town_end_b" to="b23" numLanes="1" speed="22.222" priority="5" shape="-5022.32,4815.55,190.65 -6027.47,4792.62,190.65">
        <param key="road_class" value="suburban"/>
    </edge>
    <edge id="to_entry" from="r20" to="ic_entry" numLanes="1" speed="19.444" priority="4" shape="10694.14,27378.90,191.96 10660.33,27415.74,191.96 10626.36,27452.43,191.96 10592.22,27488.96,191.96 10557.92,27525.33,191.96 10523.45,27561.55,191.96 10488.81,27597.61,191.96">
        <param key="road_class" value="suburban"/>
    </edge>
    <edge id="from_entry" from="ic_entry" to="r20" numLanes="1" speed="19.444" priority="4" shape="10488.81,27597.61,191.96 10523.45,27561.55,191.96 10557.92,27525.33,191.96 10592.22,27488.96,191.96 10626.36,27452.43,191.96 10660.33,27415.74,191.96 10694.14,27378.90,191.96">
        <param key="road_class" value="suburban"/>
    </edge>
    <edge id="ramp_on_entry" from="ic_entry" to="a1" numLanes="1" speed="22.222" priority="6" shape="10488.81,27597.61,191.96 10471.48,27615.63,191.96 10454.21,27633.71,191.96 10437.00,27651.84,191.96 10419.83,27670.02,191.96 10402.70,27688.25,191.96 10385.61,27706.52,191.96 10368.55,27724.81,191.96 10351.51,27743.13,191.96 10334.47,27761.47,191.96 10317.43,27779.80,191.96 10300.37,27798.12,191.96 10283.28,27816.42,191.96 10266.15,27834.69,191.96 10248.97,27852.90,191.96 10231.72,27871.06,191.96 10214.39,27889.14,191.96 10196.98,27907.13,191.96 10179.46,27925.03,191.96 10161.84,27942.83,191.96 10144.11,27960.50,191.96 10126.26,27978.06,191.96 10108.28,27995.48,191.96 10090.18,28012.77,191.96 10071.94,28029.92,191.96">
        <param key="road_class" value="highway"/>
    </edge>
    <edge id="ramp_off_b_entry" from="b1" to="ic_entry" numLanes="1" speed="22.222" priority="6" shape="10050.10,28006.53,191.96 10068.38,27989.52,191.96 10086.72,27972.58,191.96 10105.11,27955.69,191.96 10123.55,27938.85,191.96 10142.04,27922.06,191.96 10160.57,27905.31,191.96 10179.13,27888.58,191.96 10197.72,27871.88,191.96 10216.31,27855.18,191.96 10234.91,27838.48,191.96 10253.50,27821.76,191.96 10272.06,27805.01,191.96 10290.59,27788.22,191.96 10309.08,27771.38,191.96 10327.50,27754.47,191.96 10345.85,27737.48,191.96 10364.12,27720.40,191.96 10382.29,27703.22,191.96 10400.35,27685.93,191.96 10418.30,27668.52,191.96 10436.13,27650.99,191.96 10453.82,27633.33,191.96 10471.39,27615.54,191.96 10488.81,27597.61,191.96">
        <param key="road_class" value="highway"/>
    </edge>
    <edge id="ramp_off0" from="a4" to="ic0" numLanes="1" speed="22.222" priority="6" shape="3487.27,31319.43,211.41 3463.36,31327.75,211.34 3440.76,31343.34,211.27 3419.34,31365.65,211.19 3398.90,31393.79,211.11 3379.20,31426.58,211.03 3359.97,31462.61,210.95 3340.90,31500.28,210.87 3321.70,31537.92,210.78 3302.08,31573.88,210.69 3281.82,31606.54,210.60 3260.68,31634.48,210.50 3238.44,31656.52,210.41 3215.02,31671.75,210.31 3190.39,31679.60,210.21">
        <param key="road_class" value="highway"/>
    </edge>
    <edge id="ramp_on0" from="ic0" to="a5" numLanes="1" speed="22.222" priority="6" shape="3190.39,31679.60,210.21 3164.56,31679.88,210.11 3137.59,31672.76,210.01 3109.55,31658.82,209.90 3080.67,31638.94,209.79 3051.16,31614.30,209.68 3021.28,31586.32,209.57 2991.24,31556.60,209.46 2961.30,31526.83,209.34 2931.72,31498.67,209.22 2902.72,31473.73,209.10 2874.48,31453.43,208.98 2847.14,31438.98,208.86 2820.78,31431.28,208.73 2795.47,31430.89,208.61">
        <param key="road_class" value="highway"/>
    </edge>
    <edge id="icroad0_out" from="ic0" to="icroad0_1" numLanes="1" speed="19.444" priority="2" shape="3190.39,31679.60,210.21 3870.38,33062.62,225.55">
        <param key="road_class" value="suburban"/>
    </edge>
    <edge id="icroad0_far" from="icroad0_1" to="icroad0_2" numLanes="1" speed="19.444" priority="2" shape="3870.38,33062.62,225.55 2979.60,33206.15,225.55">
        <param key="road_class" value="suburban"/>
    </edge>
    <edge id="icroad0_back" from="icroad0_2" to="ic0" numLanes="1" speed="19.444" priority="2" shape="2979.60,33206.15,225.55 3190.39,31679.60,210.21">
        <param key="road_class" value="suburban"/>
    </edge>
    <edge id="ramp_off1" from="a7" to="ic1" numLanes="1" speed="22.222" priority="6" shape="-4201.66,30658.22,179.38 -4226.53,30653.55,179.41 -4253.88,30655.85,179.44 -4283.53,30664.58,179.47 -4315.22,30678.88,179.50 -4348.55,30697.60,179.53 -4383.05,30719.38,179.56 -4418.19,30742.70,179.59 -4453.42,30765.95,179.63 -4488.14,30787.55,179.66 -4521.78,30805.98,179.69 -4553.83,30819.90,179.72 -4583.91,30828.17,179.75 -4611.65,30829.94,179.79 -4636.81,30824.71,179.82">
        <param key="road_class" value="highway"/>
    </edge>
    <edge id="ramp_on1" from="ic1" to="a8" numLanes="1" speed="22.222" priority="6" shape="-4636.81,30824.71,179.82 -4659.29,30812.30,179.85 -4679.16,30792.90,179.89 -4696.61,30767.05,179.92 -4711.90,30735.60,179.95 -4725.42,30699.71,179.99 -4737.69,30660.72,180.02 -4749.28,30620.13,180.05 -4760.78,30579.55,180.09 -4772.79,30540.56,180.12 -4785.89,30504.65,180.16 -4800.63,30473.17,180.19 -4817.45,30447.24,180.23 -4836.71,30427.69,180.26 -4858.64,30415.05,180.30">
        <param key="road_class" value="highway"/>
    </edge>
    <edge id="icroad1_out" from="ic1" to="icroad1_1" numLanes="1" speed="19.444" priority="2" shape="-4636.81,30824.71,179.82 -4738.39,32360.37,192.59">
        <param key="road_class" value="suburban"/>
    </edge>
    <edge id="icroad1_far" from="icroad1_1" to="icroad1_2" numLanes="1" speed="19.444" priority="2" shape="-4738.39,32360.37,192.59 -5558.87,32056.71,192.59">
        <param key="road_class" value="suburban"/>
    </edge>
    <edge id="icroad1_back" from="icroad1_2" to="ic1" numLanes="1" speed="19.444" priority="2" shape="-5558.87,32056.71,192.59 -4636.81,30824.71,179.82">
        <param key="road_class" value="suburban"/>
    </edge>
    <edge id="ramp_off2" from="a11" to="ic2" numLanes="1" speed="22.222" priority="6" shape="-10433.67,26229.23,192.22 -10449.34,26209.30,192.32 -10471.42,26192.94,192.43 -10499.48,26179.79,192.53 -10532.75,26169.36,192.64 -10570.17,26161.04,192.74 -10610.55,26154.04,192.85 -10652.44,26147.61,192.95 -10694.34,26140.98,193.06 -10734.80,26133.25,193.16 -10772.36,26123.75,193.27 -10805.66,26111.92,193.38 -10833.72,26097.09,193.48 -10855.63,26078.98,193.59 -10870.82,26057.52,193.69">
        <param key="road_class" value="highway"/>
    </edge>
    <edge id="ramp_on2" from="ic2" to="a12" numLanes="1" speed="22.222" priority="6" shape="-10870.82,26057.52,193.69 -10879.17,26032.48,193.80 -10880.78,26004.10,193.91 -10876.07,25972.81,194.01 -10865.91,25938.91,194.12 -10851.33,25903.02,194.22 -10833.57,25865.92,194.33 -10814.12,25828.20,194.44 -10794.51,25790.63,194.54 -10776.24,25754.00,194.65 -10760.81,25718.89,194.75 -10749.54,25685.91,194.86 -10743.55,25655.52,194.96 -10743.69,25628.03,195.07 -10750.50,25603.61,195.17">
        <param key="road_class" value="highway"/>
    </edge>
    <edge id="icroad2_out" from="ic2" to="icroad2_1" numLanes="1" speed="19.444" priority="2" shape="-10870.82,26057.52,193.69 -11953.16,27165.66,208.25">
        <param key="road_class" value="suburban"/>
    </edge>
    <edge id="icroad2_far" from="icroad2_1" to="icroad2_2" numLanes="1" speed="19.444" priority="2" shape="-11953.16,27165.66,208.25 -12403.47,26276.99,208.25">
        <param key="road_class" value="suburban"/>
    </edge>
    <edge id="icroad2_back" from="icroad2_2" to="ic2" numLanes="1" speed="19.444" priority="2" shape="-12403.47,26276.99,208.25 -10870.82,26057.52,193.69">
        <param key="road_class" value="suburban"/>
    </edge>
    <edge id="ramp_off3" from="a15" to="ic3" numLanes="1" speed="22.222" priority="6" shape="-12326.98,18694.54,174.85 -12336.90,18671.28,174.62 -12354.02,18649.87,174.40 -12377.79,18630.17,174.17 -12407.33,18611.94,173.95 -12441.48,18594.89,173.73 -12478.82,18578.64,173.51 -12517.80,18562.80,173.29 -12556.79,18546.94,173.07 -12594.13,18530.63,172.85 -12628.26,18513.47,172.64 -12657.79,18495.11,172.42 -12681.55,18475.25,172.21 -12698.64,18453.66,172.00 -12708.53,18430.24,171.79">
        <param key="road_class" value="highway"/>
    </edge>
    <edge id="ramp_on3" from="ic3" to="a16" numLanes="1" speed="22.222" priority="6" shape="-12708.53,18430.24,171.79 -12711.01,18404.92,171.58 -12706.29,18377.78,171.37 -12694.89,18348.96,171.16 -12677.70,18318.69,170.96 -12655.88,18287.27,170.76 -12630.83,18255.07,170.55 -12604.11,18222.50,170.35 -12577.36,18189.96,170.16 -12552.24,18157.86,169.96 -12530.29,18126.60,169.76 -12512.93,18096.52,169.57 -12501.33,18067.88,169.38 -12496.38,18040.90,169.19 -12498.61,18015.70,169.00">
        <param key="road_class" value="highway"/>
    </edge>
    <edge id="icroad3_out" from="ic3" to="icroad3_1" numLanes="1" speed="19.444" priority="2" shape="-12708.53,18430.24,171.79 -14042.08,19188.08,162.92">
        <param key="road_class" value="suburban"/>
    </edge>
    <edge id="icroad3_far" from="icroad3_1" to="icroad3_2" numLanes="1" speed="19.444" priority="2" shape="-14042.08,19188.08,162.92 -14244.35,18386.82,162.92">
        <param key="road_class" value="suburban"/>
    </edge>
    <edge id="icroad3_back" from="icroad3_2" to="ic3" numLanes="1" speed="19.444" priority="2" shape="-14244.35,18386.82,162.92 -12708.53,18430.24,171.79">
        <param key="road_class" value="suburban"/>
    </edge>
    <edge id="ramp_off4" from="a18" to="ic4" numLanes="1" speed="22.222" priority="6" shape="-11731.56,11135.47,186.32 -11723.40,11111.51,186.43 -11721.78,11084.11,186.53 -11726.19,11053.50,186.63 -11735.81,11020.09,186.73 -11749.56,10984.41,186.83 -11766.16,10947.11,186.92 -11784.17,10908.95,187.02 -11802.11,10870.72,187.11 -11818.47,10833.23,187.20 -11831.85,10797.25,187.29 -11840.97,10763.47,187.38 -11844.80,10732.49,187.46 -11842.53,10704.76,187.55 -11833.69,10680.58,187.63">
        <param key="road_class" value="highway"/>
    </edge>
    <edge id="ramp_on4" from="ic4" to="a19" numLanes="1" speed="22.222" priority="6" shape="-11833.69,10680.58,187.63 -11818.12,10660.07,187.71 -11796.03,10643.17,187.79 -11767.90,10629.64,187.87 -11734.56,10619.06,187.95 -11697.06,10610.87,188.02 -11656.69,10604.38,188.10 -11614.86,10598.81,188.17 -11573.03,10593.33,188.24 -11532.70,10587.13,188.30 -11495.27,10579.38,188.37 -11461.97,10569.38,188.43 -11433.87,10556.51,188.50 -11411.72,10540.31,188.56 -11396.02,10520.46,188.62">
        <param key="road_class" value="highway"/>
    </edge>
    <edge id="icroad4_out" from="ic4" to="icroad4_1" numLanes="1" speed="19.444" priority="2" shape="-11833.69,10680.58,187.63 -13340.68,10363.34,184.24">
        <param key="road_class" value="suburban"/>
    </edge>
    <edge id="icroad4_far" from="icroad4_1" to="icroad4_2" numLanes="1" speed="19.444" priority="2" shape="-13340.68,10363.34,184.24 -12918.06,9588.36,184.24">
        <param key="road_class" value="suburban"/>
    </edge>
    <edge id="icroad4_back" from="icroad4_2" to="ic4" numLanes="1" speed="19.444" priority="2" shape="-12918.06,9588.36,184.24 -11833.69,10680.58,187.63">
        <param key="road_class" value="suburban"/>
    </edge>
    <edge id="ramp_off_exit" from="a22" to="ic_exit" numLanes="1" speed="22.222" priority="6" shape="-6473.53,5020.69,191.96 -6452.24,5007.52,191.95 -6430.85,4994.52,191.94 -6409.36,4981.67,191.93 -6387.78,4968.97,191.90 -6366.12,4956.43,191.87 -6344.37,4944.02,191.84 -6322.55,4931.74,191.79 -6300.65,4919.58,191.75 -6278.70,4907.53,191.69 -6256.70,4895.57,191.63 -6234.66,4883.68,191.56 -6212.59,4871.86,191.48 -6190.49,4860.09,191.40 -6168.38,4848.35,191.31 -6146.26,4836.63,191.22 -6124.15,4824.90,191.12 -6102.05,4813.17,191.01 -6079.97,4801.41,190.89 -6057.91,4789.61,190.77 -6035.88,4777.77,190.65 -6013.89,4765.87,190.51 -5991.94,4753.90,190.37 -5970.03,4741.86,190.23 -5948.15,4729.76,190.07">
        <param key="road_class" value="highway"/>
    </edge>
    <edge id="ramp_on_b_exit" from="ic_exit" to="b22" numLanes="1" speed="22.222" priority="6" shape="-5948.15,4729.76,190.07 -5969.96,4741.98,190.23 -5991.67,4754.38,190.37 -6013.29,4766.93,190.51 -6034.83,4779.63,190.65 -6056.28,4792.49,190.77 -6077.64,4805.48,190.89 -6098.93,4818.60,191.01 -6120.15,4831.83,191.12 -6141.30,4845.17,191.22 -6162.40,4858.59,191.31 -6183.45,4872.09,191.40 -6204.47,4885.65,191.48 -6225.45,4899.25,191.56 -6246.41,4912.88,191.63 -6267.36,4926.52,191.69 -6288.30,4940.16,191.75 -6309.25,4953.78,191.79 -6330.21,4967.38,191.84 -6351.19,4980.93,191.87 -6372.20,4994.44,191.90 -6393.24,5007.89,191.93 -6414.32,5021.28,191.94 -6435.43,5034.60,191.95 -6456.60,5047.84,191.96">
        <param key="road_class" value="highway"/>
    </edge>
    <edge id="home0" from="ic_exit" to="h1" numLanes="1" speed="19.444" priority="4" shape="-5948.15,4729.76,190.07 -5904.61,4705.17,189.75 -5861.38,4680.01,189.40 -5818.41,4654.33,189.03 -5775.67,4628.21,188.63 -5733.07,4601.75,188.21 -5690.54,4575.10,187.76 -5648.00,4548.41,187.29 -5605.36,4521.84,186.80 -5562.53,4495.57,186.29 -5519.43,4469.76,185.75 -5476.00,4444.57,185.19 -5432.16,4420.13,184.61 -5387.88,4396.56,184.00 -5343.12,4373.94,183.38 -5297.87,4352.32,182.74 -5252.15,4331.72,182.07 -5205.96,4312.11,181.39 -5159.37,4293.42,180.69 -5112.41,4275.58,179.96 -5065.15,4258.45,179.22 -5017.67,4241.88,178.47 -4970.05,4225.72,177.69 -4922.37,4209.79,176.90 -4874.70,4193.91,176.09 -4827.12,4177.91,175.27 -4779.70,4161.64,174.43 -4732.48,4144.95,173.58 -4685.50,4127.74,172.72 -4638.80,4109.93,171.84 -4592.37,4091.47,170.95 -4546.20,4072.37,170.04 -4500.29,4052.65,169.13 -4454.59,4032.38,168.20 -4409.04,4011.67,167.27 -4363.60,3990.64,166.32 -4318.20,3969.45,165.37">
        <param key="road_class" value="suburban"/>
    </edge>
    <edge id="home0_r" from="h1" to="ic_exit" numLanes="1" speed="19.444" priority="4" shape="-4318.20,3969.45,165.37 -4363.60,3990.64,166.32 -4409.04,4011.67,167.27 -4454.59,4032.38,168.20 -4500.29,4052.65,169.13 -4546.20,4072.37,170.04 -4592.37,4091.47,170.95 -4638.80,4109.93,171.84 -4685.50,4127.74,172.72 -4732.48,4144.95,173.58 -4779.70,4161.64,174.43 -4827.12,4177.91,175.27 -4874.70,4193.91,176.09 -4922.37,4209.79,176.90 -4970.05,4225.72,177.69 -5017.67,4241.88,178.47 -5065.15,4258.45,179.22 -5112.41,4275.58,179.96 -5159.37,4293.42,180.69 -5205.96,4312.11,181.39 -5252.15,4331.72,182.07 -5297.87,4352.32,182.74 -5343.12,4373.94,183.38 -5387.88,4396.56,184.00 -5432.16,4420.13,184.61 -5476.00,4444.57,185.19 -5519.43,4469.76,185.75 -5562.53,4495.57,186.29 -5605.36,4521.84,186.80 -5648.00,4548.41,187.29 -5690.54,4575.10,187.76 -5733.07,4601.75,188.21 -5775.67,4628.21,188.63 -5818.41,4654.33,189.03 -5861.38,4680.01,189.40 -5904.61,4705.17,189.75 -5948.15,4729.76,190.07">
        <param key="road_class" value="suburban"/>
    </edge>
    <edge id="home1" from="h1" to="h2" numLanes="1" speed="19.444" priority="4" shape="-4318.20,3969.45,165.37 -4271.68,3951.10,164.41 -4225.40,3932.13,163.44 -4179.33,3912.57,162.46 -4133.42,3892.53,161.48 -4087.62,3872.11,160.49 -4041.88,3851.47,159.50 -3996.13,3830.77,158.50 -3950.31,3810.18,157.50 -3904.36,3789.89,156.50 -3858.21,3770.07,155.49 -3811.82,3750.90,154.49 -3765.14,3732.50,153.48 -3718.14,3715.00,152.47 -3670.81,3698.48,151.46 -3623.13,3683.00,150.46 -3575.12,3668.58,149.46 -3526.78,3655.17,148.46 -3478.16,3642.71,147.46 -3429.29,3631.12,146.47 -3380.22,3620.25,145.48 -3331.01,3609.96,144.50 -3281.71,3600.06,143.52 -3232.38,3590.39,142.55 -3183.07,3580.74,141.59 -3133.84,3570.95,140.63 -3084.73,3560.85,139.69 -3035.77,3550.30,138.75 -2986.99,3539.19,137.83 -2938.40,3527.43,136.91 -2890.01,3514.99,136.01 -2841.81,3501.85,135.12 -2793.77,3488.06,134.24 -2745.88,3473.69,133.37 -2698.10,3458.84,132.52 -2650.39,3443.66,131.68 -2602.70,3428.30,130.86">
        <param key="road_class" value="suburban"/>
    </edge>
    <edge id="home1_r" from="h2" to="h1" numLanes="1" speed="19.444" priority="4" shape="-2602.70,3428.30,130.86 -2650.39,3443.66,131.68 -2698.10,3458.84,132.52 -2745.88,3473.69,133.37 -2793.77,3488.06,134.24 -2841.81,3501.85,135.12 -2890.01,3514.99,136.01 -2938.40,3527.43,136.91 -2986.99,3539.19,137.83 -3035.77,3550.30,138.75 -3084.73,3560.85,139.69 -3133.84,3570.95,140.63 -3183.07,3580.74,141.59 -3232.38,3590.39,142.55 -3281.71,3600.06,143.52 -3331.01,3609.96,144.50 -3380.22,3620.25,145.48 -3429.29,3631.12,146.47 -3478.16,3642.71,147.46 -3526.78,3655.17,148.46 -3575.12,3668.58,149.46 -3623.13,3683.00,150.46 -3670.81,3698.48,151.46 -3718.14,3715.00,152.47 -3765.14,3732.50,153.48 -3811.82,3750.90,154.49 -3858.21,3770.07,155.49 -3904.36,3789.89,156.50 -3950.31,3810.18,157.50 -3996.13,3830.77,158.50 -4041.88,3851.47,159.50 -4087.62,3872.11,160.49 -4133.42,3892.53,161.48 -4179.33,3912.57,162.46 -4225.40,3932.13,163.44 -4271.68,3951.10,164.41 -4318.20,3969.45,165.37">
        <param key="road_class" value="suburban"/>
    </edge>
    <edge id="home2" from="h2" to="ring_end" numLanes="1" speed="13.889" priority="4" shape="-2602.70,3428.30,130.86 -2554.15,3416.32,130.05 -2505.57,3404.51,129.26 -2456.94,3392.86,128.49 -2408.28,3381.38,127.73 -2359.58,3370.06,126.99 -2310.84,3358.91,126.27 -2262.06,3347.93,125.57 -2213.24,3337.11,124.88 -2164.39,3326.46,124.22 -2115.50,3315.98,123.57 -2066.58,3305.66,122.95 -2017.62,3295.51,122.35 -1968.62,3285.53,121.77 -1919.60,3275.72,121.21 -1870.54,3266.07,120.67 -1821.44,3256.59,120.16 -1772.32,3247.28,119.66 -1723.16,3238.14,119.19 -1673.97,3229.16,118.75 -1624.75,3220.36,118.33 -1575.50,3211.72,117.93 -1526.23,3203.26,117.56 -1476.92,3194.96,117.21 -1427.58,3186.83,116.88 -1378.22,3178.88,116.58 -1328.83,3171.09,116.31 -1279.42,3163.47,116.06 -1229.97,3156.03,115.84 -1180.51,3148.75,115.64 -1131.01,3141.65,115.47 -1081.50,3134.72,115.33 -1031.95,3127.96,115.21 -982.39,3121.37,115.12 -932.80,3114.95,115.05 -883.20,3108.71,115.01 -833.57,3102.64,115.00">
        <param key="road_class" value="suburban"/>
    </edge>
    <edge id="home2_r" from="ring_end" to="h2" numLanes="1" speed="13.889" priority="4" shape="-833.57,3102.64,115.00 -883.20,3108.71,115.01 -932.80,3114.95,115.05 -982.39,3121.37,115.12 -1031.95,3127.96,115.21 -1081.50,3134.72,115.33 -1131.01,3141.65,115.47 -1180.51,3148.75,115.64 -1229.97,3156.03,115.84 -1279.42,3163.47,116.06 -1328.83,3171.09,116.31 -1378.22,3178.88,116.58 -1427.58,3186.83,116.88 -1476.92,3194.96,117.21 -1526.23,3203.26,117.56 -1575.50,3211.72,117.93 -1624.75,3220.36,118.33 -1673.97,3229.16,118.75 -1723.16,3238.14,119.19 -1772.32,3247.28,119.66 -1821.44,3256.59,120.16 -1870.54,3266.07,120.67 -1919.60,3275.72,121.21 -1968.62,3285.53,121.77 -2017.62,3295.51,122.35 -2066.58,3305.66,122.95 -2115.50,3315.98,123.57 -2164.39,3326.46,124.22 -2213.24,3337.11,124.88 -2262.06,3347.93,125.57 -2310.84,3358.91,126.27 -2359.58,3370.06,126.99 -2408.28,3381.38,127.73 -2456.94,3392.86,128.49 -2505.57,3404.51,129.26 -2554.15,3416.32,130.05 -2602.70,3428.30,130.86">
        <param key="road_class" value="suburban"/>
    </edge>
    <edge id="entry_road" from="ring_end" to="city_entry" numLanes="1" speed="13.889" priority="4" shape="-833.57,3102.64,115.00 -200.00,-200.00,114.00">
        <param key="road_class" value="suburban"/>
    </edge>
    <edge id="entry_road_r" from="city_entry" to="ring_end" numLanes="1" speed="13.889" priority="4" shape="-200.00,-200.00,114.00 -833.57,3102.64,115.00">
        <param key="road_class" value="suburban"/>
    </edge>
    <edge id="entry_link" from="city_entry" to="g0_0" numLanes="1" speed="13.889" priority="3" shape="-200.00,-200.00,114.00 0.00,0.00,115.00">
        <param key="road_class" value="urban"/>
    </edge>
    <edge id="entry_link_r" from="g0_0" to="city_entry" numLanes="1" speed="13.889" priority="3" shape="0.00,0.00,115.00 -200.00,-200.00,114.00">
        <param key="road_class" value="urban"/>
    </edge>
</edges>
