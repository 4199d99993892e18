<root BTCPP_format="4">
  <BehaviorTree ID="Main">
    <Timeout msec="{budget}">
      <Sleep msec="ten"/>
    </Timeout>
  </BehaviorTree>
</root>
