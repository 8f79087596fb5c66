<?xml version="1.0" encoding="UTF-8"?>
<!-- Vehicle types. The ego: EIDM (the SUMO maintainers' recommendation for realistic
     acceleration profiles; Salles et al. 2020, "Extending the Intelligent Driver Model in SUMO")
     with a human's imperfection: estimation errors of the own speed (sigmaerror), the gap
     (sigmagap) and the leader's speed (sigmaleader) as Wiener processes that persist 3 s
     (driving, tPersDrive) and 10 s (estimation, tPersEstimate), reaction time 0.5 s (treaction;
     EIDM models it inside the model, so the action step stays the simulation step). Calibrated
     on rwd_loop to the RDE dynamics windows: with these errors and the [ego] defaults the
     steady share (|a| < 0.05 m/s2 at 1 Hz) is 18-23 % on seeds 0-3, from 76 % without errors.
     Its desired speed and acceleration are set by the run from [ego] of scenario.toml. Background: Krauss family with driver imperfection;
     KraussPS trucks and buses feel the slope (accel 1.2, sigma 0.2 so they do not crawl on 8 %
     climbs). -->
<additional>
    <vType id="ego" vClass="passenger" carFollowModel="EIDM" length="4.45" width="1.77"
           accel="2.0" decel="3.5" emergencyDecel="9.0" maxSpeed="41.7" speedFactor="1.0"
           speedDev="0" tau="1.1" minGap="2.0" sigma="0" sigmaerror="0.2" sigmagap="0.1"
           sigmaleader="0.02" tPersDrive="3" tPersEstimate="10" treaction="0.5"
           lcAssertive="1.3" lcSpeedGain="2.0"
           lcKeepRight="0.5" color="1,0,0"/>
    <vTypeDistribution id="background">
        <vType id="car" vClass="passenger" carFollowModel="Krauss" accel="2.6" decel="4.5"
               sigma="0.5" tau="1.0" length="4.5" maxSpeed="50" speedFactor="normc(1.0,0.1,0.7,1.3)"
               probability="0.55"/>
        <vType id="car_brisk" vClass="passenger" carFollowModel="Krauss" accel="3.2" decel="5.0"
               sigma="0.3" tau="0.8" length="4.3" maxSpeed="58" speedFactor="normc(1.1,0.08,0.9,1.3)"
               lcSpeedGain="2.0" probability="0.15"/>
        <vType id="car_calm" vClass="passenger" carFollowModel="Krauss" accel="1.8" decel="4.0"
               sigma="0.6" tau="1.4" length="4.7" maxSpeed="45" speedFactor="normc(0.92,0.06,0.75,1.1)"
               probability="0.12"/>
        <vType id="van" vClass="delivery" carFollowModel="Krauss" accel="2.0" decel="4.0" sigma="0.5"
               tau="1.2" length="6.0" maxSpeed="44" speedFactor="normc(0.95,0.07,0.8,1.1)"
               probability="0.08"/>
        <vType id="truck" vClass="truck" carFollowModel="KraussPS" accel="1.2" decel="3.5" sigma="0.2"
               tau="1.5" length="16.5" maxSpeed="25" speedFactor="normc(1.0,0.03,0.9,1.05)"
               probability="0.07"/>
        <vType id="bus" vClass="bus" carFollowModel="KraussPS" accel="1.2" decel="3.5" sigma="0.2"
               tau="1.5" length="12.0" maxSpeed="27" speedFactor="normc(0.95,0.03,0.85,1.0)"
               probability="0.03"/>
    </vTypeDistribution>
</additional>
