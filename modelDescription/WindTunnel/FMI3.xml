<?xml version="1.0" encoding="UTF-8"?>
<fmiModelDescription
  fmiVersion="3.0"
  modelName="WindTunnel"
  instantiationToken="{da57014c-4383-31c5-7c3e-b949f0690b48}"
  description="Wind-tunnel test section: a speed setpoint schedule (constant, ramp, steps, up-and-down ramp) through a first-order fan lag"
  author="AeroelasticWing contributors"
  version="0.1.0"
  copyright="AeroelasticWing contributors"
  license="MIT OR Apache-2.0"
  generationTool="fmi-tandem 0.1.0"
  variableNamingConvention="flat">
  <CoSimulation
    modelIdentifier="WindTunnel"
    canHandleVariableCommunicationStepSize="true"
    maxOutputDerivativeOrder="0"
    canGetAndSetFMUState="true"
    canSerializeFMUState="true"
    providesDirectionalDerivatives="false"
    providesAdjointDerivatives="false"
    providesPerElementDependencies="false"
    hasEventMode="false"
    providesIntermediateUpdate="false"
    mightReturnEarlyFromDoStep="false"
    canReturnEarlyAfterIntermediateUpdate="false"
    providesEvaluateDiscreteStates="false"/>
  <UnitDefinitions>
    <Unit name="m/s">
      <BaseUnit m="1" s="-1"/>
    </Unit>
    <Unit name="s">
      <BaseUnit s="1"/>
    </Unit>
  </UnitDefinitions>
  <TypeDefinitions>
    <Float64Type name="s" unit="s"/>
    <Float64Type name="m/s" unit="m/s"/>
    <EnumerationType name="Schedule" description="Shape of the test-section speed setpoint">
      <Item name="constant" value="1" description="V0 throughout"/>
      <Item name="ramp" value="2" description="V0 until t_start, linear to V1 at t_end, then V1"/>
      <Item name="steps" value="3" description="V0 until t_start, then steps of step_height towards V1 every step_period, the last clipped to V1"/>
      <Item name="up_and_down" value="4" description="V0 until t_start, linear to V1 at t_end, V1 for t_hold, back to V0 at the same rate, then V0 (V1 &lt; V0: down first)"/>
    </EnumerationType>
  </TypeDefinitions>
  <LogCategories>
    <Category name="logEvents" description="Life-cycle events: entering and leaving initialization, termination, reset, FMU state save and restore"/>
    <Category name="logStatusWarning" description="Warnings: nothing (the tunnel has no warnings)"/>
    <Category name="logStatusDiscard" description="Steps not taken (Discard): the instance stays at the last successful time, and the reason says whether retrying can help"/>
    <Category name="logStatusError" description="Errors: illegal calls, bad values, invalid parameters, failed steps"/>
    <Category name="logAll" description="Every message"/>
  </LogCategories>
  <DefaultExperiment startTime="0" stopTime="10" stepSize="0.01"/>
  <ModelVariables>
    <Float64 name="time" valueReference="65535" description="Simulation time" causality="independent" variability="continuous" declaredType="s"/>
    <Float64 name="V_inf" valueReference="0" description="Test-section speed, the setpoint through the fan lag: connect to the wing's V_inf" causality="output" variability="continuous" initial="calculated" declaredType="m/s"/>
    <Float64 name="V_setpoint" valueReference="1" description="The schedule's setpoint now (at a step, the new level)" causality="output" variability="continuous" initial="calculated" declaredType="m/s"/>
    <Enumeration name="schedule" valueReference="2" description="Setpoint schedule: constant = 1, ramp = 2, steps = 3, up_and_down = 4" causality="parameter" variability="fixed" initial="exact" declaredType="Schedule" start="1"/>
    <Float64 name="V0" valueReference="3" description="Setpoint at the start, &gt;= 0" causality="parameter" variability="fixed" initial="exact" declaredType="m/s" start="15" min="0"/>
    <Float64 name="V1" valueReference="4" description="Setpoint the ramps and steps go to, &gt;= 0" causality="parameter" variability="fixed" initial="exact" declaredType="m/s" start="18" min="0"/>
    <Float64 name="t_start" valueReference="5" description="Start of the ramp or time of the first step (from the start of the run)" causality="parameter" variability="fixed" initial="exact" declaredType="s" start="10"/>
    <Float64 name="t_end" valueReference="6" description="End of the (first) ramp, when the setpoint reaches V1; &gt; t_start" causality="parameter" variability="fixed" initial="exact" declaredType="s" start="110"/>
    <Float64 name="t_hold" valueReference="7" description="Time the up-and-down ramp stays at V1, &gt;= 0" causality="parameter" variability="fixed" initial="exact" declaredType="s" start="0" min="0"/>
    <Float64 name="step_height" valueReference="8" description="Height of one step, &gt; 0" causality="parameter" variability="fixed" initial="exact" declaredType="m/s" start="1" min="0"/>
    <Float64 name="step_period" valueReference="9" description="Time between steps, &gt; 0" causality="parameter" variability="fixed" initial="exact" declaredType="s" start="10" min="0"/>
    <Float64 name="tau_fan" valueReference="10" description="Time constant of the fan's first-order lag, &gt;= 0 (0: V_inf is the setpoint)" causality="parameter" variability="fixed" initial="exact" declaredType="s" start="2" min="0"/>
  </ModelVariables>
  <ModelStructure>
    <Output valueReference="0" dependencies=""/>
    <Output valueReference="1" dependencies=""/>
    <InitialUnknown valueReference="0"/>
    <InitialUnknown valueReference="1"/>
  </ModelStructure>
</fmiModelDescription>
