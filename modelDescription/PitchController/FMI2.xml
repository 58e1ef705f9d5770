<?xml version="1.0" encoding="UTF-8"?>
<fmiModelDescription
  fmiVersion="2.0"
  modelName="PitchController"
  guid="{9779fe3d-74a1-d655-65c1-48aedf1f7a31}"
  description="Pitch-moment controller for the aeroelastic wing: linear state feedback or feedback linearisation of the cubic pitch spring, with a saturated first-order actuator"
  author="AeroelasticWing contributors"
  version="0.1.0"
  copyright="AeroelasticWing contributors"
  license="MIT OR Apache-2.0"
  generationTool="fmi-tandem 0.1.0"
  variableNamingConvention="flat"
  numberOfEventIndicators="0">
  <CoSimulation
    modelIdentifier="PitchController"
    canHandleVariableCommunicationStepSize="true"
    canInterpolateInputs="false"
    maxOutputDerivativeOrder="0"
    canGetAndSetFMUstate="true"
    canSerializeFMUstate="true"
    providesDirectionalDerivative="false"/>
  <UnitDefinitions>
    <Unit name="m">
      <BaseUnit m="1"/>
    </Unit>
    <Unit name="m/s">
      <BaseUnit m="1" s="-1"/>
    </Unit>
    <Unit name="rad">
      <BaseUnit rad="1"/>
      <DisplayUnit name="deg" factor="57.29577951308232"/>
    </Unit>
    <Unit name="rad/s">
      <BaseUnit s="-1" rad="1"/>
      <DisplayUnit name="deg/s" factor="57.29577951308232"/>
    </Unit>
    <Unit name="N">
      <BaseUnit kg="1" m="1" s="-2"/>
    </Unit>
    <Unit name="N.m">
      <BaseUnit kg="1" m="2" s="-2"/>
    </Unit>
    <Unit name="s">
      <BaseUnit s="1"/>
    </Unit>
    <Unit name="1/s">
      <BaseUnit s="-1"/>
    </Unit>
    <Unit name="kg.m2">
      <BaseUnit kg="1" m="2"/>
    </Unit>
    <Unit name="N.m/rad">
      <BaseUnit kg="1" m="2" s="-2" rad="-1"/>
    </Unit>
    <Unit name="N.m.s/rad">
      <BaseUnit kg="1" m="2" s="-1" rad="-1"/>
    </Unit>
    <Unit name="N.m/rad3">
      <BaseUnit kg="1" m="2" s="-2" rad="-3"/>
    </Unit>
    <Unit name="1/rad2">
      <BaseUnit rad="-2"/>
    </Unit>
  </UnitDefinitions>
  <TypeDefinitions>
    <SimpleType name="ControlLaw" description="Control law of the pitch moment">
      <Enumeration>
        <Item name="linear" value="1" description="linear state feedback u = -(K_a alpha + K_ad alpha_dot + K_y y + K_yd y_dot)"/>
        <Item name="feedback_linearisation" value="2" description="u = K_alpha_wing zeta_wing alpha^3 (cancels the cubic pitch spring) plus the linear law"/>
        <Item name="none" value="3" description="no moment, u = 0 (for a loop closed through the flap alone)"/>
      </Enumeration>
    </SimpleType>
    <SimpleType name="FlapLaw" description="Control law of the flap command beta_cmd">
      <Enumeration>
        <Item name="none" value="1" description="no flap command, beta_cmd = 0"/>
        <Item name="state_feedback" value="2" description="beta_cmd = -(Kb_y y + Kb_alpha alpha + Kb_ydot y_dot + Kb_alphadot alpha_dot + Kb_beta beta + Kb_betadot beta_dot), LQR gains"/>
        <Item name="feedback_linearisation" value="3" description="beta_cmd = u / M_beta, u the feedback-linearisation moment law made by the flap"/>
        <Item name="scheduled" value="4" description="the state feedback with gains interpolated in V_inf from the table flap_schedule"/>
        <Item name="adaptive" value="5" description="feedback linearisation through the flap with the pitch spring estimated online (K_alpha_hat, zeta_hat)"/>
      </Enumeration>
    </SimpleType>
  </TypeDefinitions>
  <LogCategories>
    <Category name="logEvents" description="Life-cycle events: entering and leaving initialization, termination, reset, FMU state save and restore"/>
    <Category name="logStatusWarning" description="Warnings: nothing (the controller has no warnings)"/>
    <Category name="logStatusDiscard" description="Steps not taken (Discard): the instance stays at the last successful time, and the reason says whether retrying can help"/>
    <Category name="logStatusError" description="Errors: illegal calls, bad values, invalid parameters, failed steps"/>
    <Category name="logAll" description="Every message"/>
  </LogCategories>
  <DefaultExperiment startTime="0" stopTime="10" stepSize="0.001"/>
  <ModelVariables>
    <!-- index 1 -->
    <ScalarVariable name="alpha" valueReference="0" description="Measured pitch angle, positive nose-up (the wing's alpha)" causality="input" variability="continuous">
      <Real unit="rad" displayUnit="deg" start="0"/>
    </ScalarVariable>
    <!-- index 2 -->
    <ScalarVariable name="alpha_dot" valueReference="1" description="Measured pitch rate (the wing's alpha_dot)" causality="input" variability="continuous">
      <Real unit="rad/s" displayUnit="deg/s" start="0"/>
    </ScalarVariable>
    <!-- index 3 -->
    <ScalarVariable name="y" valueReference="2" description="Measured plunge, positive down (the wing's y)" causality="input" variability="continuous">
      <Real unit="m" start="0"/>
    </ScalarVariable>
    <!-- index 4 -->
    <ScalarVariable name="y_dot" valueReference="3" description="Measured plunge rate (the wing's y_dot)" causality="input" variability="continuous">
      <Real unit="m/s" start="0"/>
    </ScalarVariable>
    <!-- index 5 -->
    <ScalarVariable name="M_cmd" valueReference="4" description="Actuator moment about the elastic axis, nose-up: connect to the wing's M_ext" causality="output" variability="continuous" initial="calculated">
      <Real unit="N.m"/>
    </ScalarVariable>
    <!-- index 6 -->
    <ScalarVariable name="M_demand" valueReference="5" description="The law's command from the current inputs before saturation and lag; 0 while off" causality="output" variability="continuous" initial="calculated">
      <Real unit="N.m"/>
    </ScalarVariable>
    <!-- index 7 -->
    <ScalarVariable name="law" valueReference="6" description="Control law: linear = 1, feedback_linearisation = 2" causality="parameter" variability="fixed" initial="exact">
      <Enumeration declaredType="ControlLaw" start="1"/>
    </ScalarVariable>
    <!-- index 8 -->
    <ScalarVariable name="K_a" valueReference="7" description="Pitch gain: moment per rad of alpha (&gt; 0 stiffens)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.m/rad" start="1"/>
    </ScalarVariable>
    <!-- index 9 -->
    <ScalarVariable name="K_ad" valueReference="8" description="Pitch-rate gain: moment per rad/s of alpha_dot (&gt; 0 damps)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.m.s/rad" start="0.1"/>
    </ScalarVariable>
    <!-- index 10 -->
    <ScalarVariable name="K_y" valueReference="9" description="Plunge gain: moment per m of y (N.m/m)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N" start="20"/>
    </ScalarVariable>
    <!-- index 11 -->
    <ScalarVariable name="K_yd" valueReference="10" description="Plunge-rate gain: moment per m/s of y_dot, in N.s (= N.m.s/m)" causality="parameter" variability="fixed" initial="exact">
      <Real start="1"/>
    </ScalarVariable>
    <!-- index 12 -->
    <ScalarVariable name="K_alpha_wing" valueReference="11" description="The wing's linear pitch stiffness K_alpha, for the cancellation of its cubic term, &gt;= 0" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.m/rad" start="2.57" min="0"/>
    </ScalarVariable>
    <!-- index 13 -->
    <ScalarVariable name="zeta_wing" valueReference="12" description="The wing's cubic pitch hardening zeta, for the cancellation of K_alpha zeta alpha^3, &gt;= 0" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1/rad2" start="50" min="0"/>
    </ScalarVariable>
    <!-- index 14 -->
    <ScalarVariable name="enabled" valueReference="13" description="Whether the controller acts at all; false: M_cmd stays 0" causality="parameter" variability="fixed" initial="exact">
      <Boolean start="true"/>
    </ScalarVariable>
    <!-- index 15 -->
    <ScalarVariable name="t_on" valueReference="14" description="Time from the start of the run at which the controller switches on" causality="parameter" variability="fixed" initial="exact">
      <Real unit="s" start="0"/>
    </ScalarVariable>
    <!-- index 16 -->
    <ScalarVariable name="M_max" valueReference="15" description="Actuator saturation: the command is clipped to [-M_max, M_max], &gt; 0" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.m" start="0.5" min="0"/>
    </ScalarVariable>
    <!-- index 17 -->
    <ScalarVariable name="tau_actuator" valueReference="16" description="Time constant of the actuator's first-order lag, &gt;= 0 (0: no lag)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="s" start="0.01" min="0"/>
    </ScalarVariable>
    <!-- index 18 -->
    <ScalarVariable name="h_controller" valueReference="17" description="The controller's internal step: a communication step H is cut into ceil(H / h_controller) equal steps, &gt; 0" causality="parameter" variability="fixed" initial="exact">
      <Real unit="s" start="0.001" min="0"/>
    </ScalarVariable>
    <!-- index 19 -->
    <ScalarVariable name="beta" valueReference="18" description="Measured flap deflection, trailing edge down (the wing's beta)" causality="input" variability="continuous">
      <Real unit="rad" displayUnit="deg" start="0"/>
    </ScalarVariable>
    <!-- index 20 -->
    <ScalarVariable name="beta_dot" valueReference="19" description="Measured flap rate (the wing's beta_dot)" causality="input" variability="continuous">
      <Real unit="rad/s" displayUnit="deg/s" start="0"/>
    </ScalarVariable>
    <!-- index 21 -->
    <ScalarVariable name="beta_cmd" valueReference="20" description="Flap command, trailing edge down: connect to the wing's beta_cmd (the flap law's command from the inputs at the start of the last step, clipped to beta_cmd_max)" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad" displayUnit="deg"/>
    </ScalarVariable>
    <!-- index 22 -->
    <ScalarVariable name="flap_law" valueReference="21" description="Flap law: none = 1, state_feedback = 2, feedback_linearisation = 3, scheduled = 4, adaptive = 5" causality="parameter" variability="fixed" initial="exact">
      <Enumeration declaredType="FlapLaw" start="1"/>
    </ScalarVariable>
    <!-- index 23 -->
    <ScalarVariable name="Kb_y" valueReference="22" description="Flap gain on plunge: rad of beta_cmd per m of y, in rad/m" causality="parameter" variability="fixed" initial="exact">
      <Real start="-17.89"/>
    </ScalarVariable>
    <!-- index 24 -->
    <ScalarVariable name="Kb_alpha" valueReference="23" description="Flap gain on pitch: rad of beta_cmd per rad of alpha" causality="parameter" variability="fixed" initial="exact">
      <Real start="-2.293"/>
    </ScalarVariable>
    <!-- index 25 -->
    <ScalarVariable name="Kb_ydot" valueReference="24" description="Flap gain on plunge rate: rad of beta_cmd per m/s of y_dot, in rad.s/m" causality="parameter" variability="fixed" initial="exact">
      <Real start="-0.4133"/>
    </ScalarVariable>
    <!-- index 26 -->
    <ScalarVariable name="Kb_alphadot" valueReference="25" description="Flap gain on pitch rate: rad of beta_cmd per rad/s of alpha_dot" causality="parameter" variability="fixed" initial="exact">
      <Real unit="s" start="-0.2442"/>
    </ScalarVariable>
    <!-- index 27 -->
    <ScalarVariable name="Kb_beta" valueReference="26" description="Flap gain on the flap: rad of beta_cmd per rad of beta" causality="parameter" variability="fixed" initial="exact">
      <Real start="0.2048"/>
    </ScalarVariable>
    <!-- index 28 -->
    <ScalarVariable name="Kb_betadot" valueReference="27" description="Flap gain on the flap rate: rad of beta_cmd per rad/s of beta_dot" causality="parameter" variability="fixed" initial="exact">
      <Real unit="s" start="0.002336"/>
    </ScalarVariable>
    <!-- index 29 -->
    <ScalarVariable name="M_beta" valueReference="28" description="The flap's steady pitching moment per rad at the design speed, s rho V^2 b^2 (2 a T10 - T4) (&lt; 0: trailing edge down pitches nose-down), for the flap's feedback linearisation; not 0" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.m/rad" start="-2.0739"/>
    </ScalarVariable>
    <!-- index 30 -->
    <ScalarVariable name="beta_cmd_max" valueReference="29" description="The flap command is clipped to [-beta_cmd_max, beta_cmd_max], &gt; 0" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" displayUnit="deg" start="0.2618" min="0"/>
    </ScalarVariable>
    <!-- index 31 -->
    <ScalarVariable name="V_inf" valueReference="30" description="Airspeed, &gt;= 0 (the tunnel's V_inf): the scheduled flap law interpolates its gains in it; the other laws ignore it" causality="input" variability="continuous">
      <Real unit="m/s" start="0" min="0" max="1000"/>
    </ScalarVariable>
    <!-- index 32 -->
    <ScalarVariable name="flap_schedule" valueReference="31" description="Gain table of flap_law = scheduled, read at initialization: a file name, relative names in the FMU's resources folder, absolute paths as they are; empty: the default table flap_schedule.csv in the resources folder" causality="parameter" variability="fixed" initial="exact">
      <String start=""/>
    </ScalarVariable>
    <!-- index 33 -->
    <ScalarVariable name="K_alpha_hat" valueReference="32" description="The pitch stiffness the flap law assumes: the adaptive law's estimate of K_alpha; K_alpha_wing with the other laws" causality="output" variability="continuous" initial="calculated">
      <Real unit="N.m/rad"/>
    </ScalarVariable>
    <!-- index 34 -->
    <ScalarVariable name="zeta_hat" valueReference="33" description="The pitch hardening the flap law assumes: the adaptive law's estimate of zeta; zeta_wing with the other laws" causality="output" variability="continuous" initial="calculated">
      <Real unit="1/rad2"/>
    </ScalarVariable>
    <!-- index 35 -->
    <ScalarVariable name="I_nominal" valueReference="34" description="The wing's pitch inertia I_e as the adaptive law assumes it (its identification's model of the wing), &gt; 0" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg.m2" start="0.0174" min="0"/>
    </ScalarVariable>
    <!-- index 36 -->
    <ScalarVariable name="lambda_adaptive" valueReference="35" description="The adaptive law's tracking error s = alpha_dot + lambda_adaptive alpha, &gt;= 0" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1/s" start="4" min="0"/>
    </ScalarVariable>
    <!-- index 37 -->
    <ScalarVariable name="gamma_K" valueReference="36" description="Tracking-term adaptation rate of K_alpha_hat, K_hat' = -gamma_K alpha s / I_nominal, &gt;= 0 (0: identification alone)" causality="parameter" variability="fixed" initial="exact">
      <Real start="0" min="0"/>
    </ScalarVariable>
    <!-- index 38 -->
    <ScalarVariable name="gamma_Kzeta" valueReference="37" description="Tracking-term adaptation rate of the cubic stiffness, (K zeta)_hat' = -gamma_Kzeta alpha^3 s / I_nominal, &gt;= 0" causality="parameter" variability="fixed" initial="exact">
      <Real start="0" min="0"/>
    </ScalarVariable>
    <!-- index 39 -->
    <ScalarVariable name="K_alpha_min" valueReference="38" description="Lower bound of the estimate of K_alpha, &gt; 0" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.m/rad" start="1" min="0"/>
    </ScalarVariable>
    <!-- index 40 -->
    <ScalarVariable name="K_alpha_max" valueReference="39" description="Upper bound of the estimate of K_alpha" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.m/rad" start="6" min="0"/>
    </ScalarVariable>
    <!-- index 41 -->
    <ScalarVariable name="K_zeta_min" valueReference="40" description="Lower bound of the estimate of the cubic stiffness K_alpha zeta, &gt;= 0" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.m/rad3" start="0" min="0"/>
    </ScalarVariable>
    <!-- index 42 -->
    <ScalarVariable name="K_zeta_max" valueReference="41" description="Upper bound of the estimate of the cubic stiffness K_alpha zeta" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.m/rad3" start="600" min="0"/>
    </ScalarVariable>
    <!-- index 43 -->
    <ScalarVariable name="T_identification" valueReference="42" description="Forgetting time of the adaptive law's least-squares identification of the pitch spring, &gt;= 0 (0: no identification)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="s" start="20" min="0"/>
    </ScalarVariable>
    <!-- index 44 -->
    <ScalarVariable name="freeze_when_clipped" valueReference="43" description="Whether the adaptive law's tracking term stops while the flap command is clipped" causality="parameter" variability="fixed" initial="exact">
      <Boolean start="true"/>
    </ScalarVariable>
    <!-- index 45 -->
    <ScalarVariable name="beta_probe" valueReference="44" description="Amplitude of the adaptive law's probing signal, a sum of sinusoids at 1.3, 2.9 and 4.7 Hz added to beta_cmd while on, which excites the wing for the identification, &gt;= 0 (0: none)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" displayUnit="deg" start="0" min="0"/>
    </ScalarVariable>
    <!-- index 46 -->
    <ScalarVariable name="encoder_resolution" valueReference="45" description="Resolution of the pitch and flap encoders: alpha and beta are read rounded to a multiple of it, &gt;= 0 (0: exact)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" displayUnit="deg" start="0" min="0"/>
    </ScalarVariable>
    <!-- index 47 -->
    <ScalarVariable name="rate_noise" valueReference="46" description="Standard deviation of the white noise on the measured alpha_dot and beta_dot, &gt;= 0 (0: none)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad/s" start="0" min="0"/>
    </ScalarVariable>
    <!-- index 48 -->
    <ScalarVariable name="plunge_rate_noise" valueReference="47" description="Standard deviation of the white noise on the measured y_dot, &gt;= 0 (0: none)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m/s" start="0" min="0"/>
    </ScalarVariable>
    <!-- index 49 -->
    <ScalarVariable name="noise_seed" valueReference="48" description="Seed of the sensor noise, an integer from 0 to 2^53 - 1" causality="parameter" variability="fixed" initial="exact">
      <Real start="0" min="0" max="9007199254740991"/>
    </ScalarVariable>
  </ModelVariables>
  <ModelStructure>
    <Outputs>
      <Unknown index="5" dependencies=""/>
      <Unknown index="6" dependencies="1 2 3 4 19 20"/>
      <Unknown index="21" dependencies=""/>
      <Unknown index="33" dependencies=""/>
      <Unknown index="34" dependencies=""/>
    </Outputs>
    <InitialUnknowns>
      <Unknown index="5" dependencies=""/>
      <Unknown index="6"/>
      <Unknown index="21" dependencies=""/>
      <Unknown index="33" dependencies=""/>
      <Unknown index="34" dependencies=""/>
    </InitialUnknowns>
  </ModelStructure>
</fmiModelDescription>
